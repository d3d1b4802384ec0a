#pragma once
// The error every reader throws for a bad file.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace gridnav::io {

/// A file that cannot be read as the format it claims: what() is "FILE:LINE: MESSAGE" (without
/// LINE when the problem is not on one line), and the parts are kept apart for callers.
class ParseError : public std::runtime_error {
 public:
  ParseError(std::string file, int64_t line, const std::string& message);
  const std::string& file() const { return file_; }
  int64_t line() const { return line_; }  // 1-based; 0 when not about one line
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int64_t line_;
  std::string message_;
};

}  // namespace gridnav::io
