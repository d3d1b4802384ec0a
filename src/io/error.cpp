#include "gridnav/io/error.hpp"

namespace gridnav::io {
namespace {
std::string format(const std::string& file, int64_t line, const std::string& message) {
  return line > 0 ? file + ":" + std::to_string(line) + ": " + message : file + ": " + message;
}
}  // namespace

ParseError::ParseError(std::string file, int64_t line, const std::string& message)
    : std::runtime_error(format(file, line, message)),
      file_(std::move(file)),
      line_(line),
      message_(message) {}

}  // namespace gridnav::io
