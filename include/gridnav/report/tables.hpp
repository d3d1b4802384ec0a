#pragma once
// The report's tables as text: CSV (RFC 4180 quoting) and Markdown.
#include <string>
#include <vector>

namespace gridnav::report {

/// One CSV line: fields holding a comma, a quote or a line break are quoted, quotes doubled.
std::string csv_line(const std::vector<std::string>& fields);

/// A CSV table kept in memory and written whole by save() (write_file_atomic: a section that
/// fails leaves no half table, and the old file stays until the new one is complete).
class CsvTable {
 public:
  CsvTable(std::string path, const std::vector<std::string>& header);
  void row(const std::vector<std::string>& fields) { text_ += csv_line(fields); }
  const std::string& text() const { return text_; }
  /// Throws std::runtime_error naming the file when it cannot be written.
  void save() const;

 private:
  std::string path_;
  std::string text_;
};

/// A Markdown table (a header line, the rule, one line per row) followed by a blank line.
std::string markdown_table(const std::vector<std::string>& header,
                           const std::vector<std::vector<std::string>>& rows);

}  // namespace gridnav::report
