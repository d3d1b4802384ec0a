#pragma once
// A plain ASCII grid: '#' blocked, '.' free, 'S' / 'G' free cells marking a start and a goal.
// Rows top to bottom as drawn; lines starting with ';' are comments.
#include <string>
#include <string_view>

#include "gridnav/io/map.hpp"

namespace gridnav::io {

MapData parse_ascii_map(std::string_view text, const std::string& name);
MapData read_ascii_map(const std::string& path);
/// The grid as '#' and '.' rows, top row first, each ending in '\n'.
std::string format_ascii_grid(const Grid& grid);
void write_ascii_map(const std::string& path, const Grid& grid);

}  // namespace gridnav::io
