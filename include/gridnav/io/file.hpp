#pragma once
// Reading an input file as every reader of this library does.
#include <cstdint>
#include <string>

namespace gridnav::io {

/// The whole file. Only a regular file is read (a pipe, a device or a directory is refused at
/// once), and its size is checked against max_bytes before anything is read. Throws ParseError
/// naming the file ("cannot open: No such file or directory", "is not a regular file (a pipe or
/// a device)", "file is larger than N bytes").
std::string read_text_file(const std::string& path, uint64_t max_bytes);

}  // namespace gridnav::io
