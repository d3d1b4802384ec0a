#include "gridnav/report/tables.hpp"

#include "gridnav/core/atomic_file.hpp"

namespace gridnav::report {

std::string csv_line(const std::vector<std::string>& fields) {
  std::string out;
  for (size_t i = 0; i < fields.size(); ++i) {
    const std::string& f = fields[i];
    if (i > 0) out += ',';
    if (f.find_first_of(",\"\n\r") == std::string::npos) {
      out += f;
      continue;
    }
    out += '"';
    for (const char c : f) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    out += '"';
  }
  return out + '\n';
}

CsvTable::CsvTable(std::string path, const std::vector<std::string>& header) : path_(std::move(path)) {
  row(header);
}

void CsvTable::save() const { write_file_atomic(path_, text_); }

std::string markdown_table(const std::vector<std::string>& header,
                           const std::vector<std::vector<std::string>>& rows) {
  auto line = [](const std::vector<std::string>& cells) {
    std::string s = "|";
    for (const std::string& c : cells) s += " " + c + " |";
    return s + "\n";
  };
  std::string s = line(header);
  s += "|";
  for (size_t i = 0; i < header.size(); ++i) s += " --- |";
  s += "\n";
  for (const auto& r : rows) s += line(r);
  return s + "\n";
}

}  // namespace gridnav::report
