#pragma once
// Small text helpers shared by the readers (internal header).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace gridnav::io::detail {

/// The whole file; throws ParseError when it cannot be opened or is larger than max_bytes.
std::string read_file(const std::string& path, uint64_t max_bytes = uint64_t(1) << 31);

/// The lines of a text, each without its "\n" or "\r\n".
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}
  bool next(std::string_view& line);
  int64_t number() const { return number_; }  // 1-based number of the line last returned
  std::string_view rest() const { return text_.substr(pos_); }

 private:
  std::string_view text_;
  size_t pos_ = 0;
  int64_t number_ = 0;
};

std::string_view trim(std::string_view s);
std::vector<std::string_view> split_whitespace(std::string_view s);
/// Whole-string integer / finite double; false on anything else.
bool parse_int(std::string_view s, int64_t& out);
bool parse_double(std::string_view s, double& out);
/// s, shortened and with unprintable bytes escaped, for quoting in an error message.
std::string quote(std::string_view s, size_t max_chars = 40);
/// The directory part of a path ("" for a bare name) and the base name.
std::string dirname(const std::string& path);
std::string basename(std::string_view path);

}  // namespace gridnav::io::detail
