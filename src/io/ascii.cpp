#include "gridnav/io/ascii.hpp"

#include <vector>

#include "gridnav/core/atomic_file.hpp"
#include "gridnav/io/error.hpp"
#include "text.hpp"

namespace gridnav::io {

MapData parse_ascii_map(std::string_view text, const std::string& name) {
  detail::Lines lines(text);
  std::string_view line;
  std::vector<std::string_view> rows;
  std::vector<int64_t> numbers;
  while (lines.next(line)) {
    if (!line.empty() && line.front() == ';') continue;
    if (detail::trim(line).empty()) {
      if (!rows.empty()) break;  // the grid ends at its first blank line
      continue;
    }
    rows.push_back(line);
    numbers.push_back(lines.number());
    if (int64_t(rows.size()) > Grid::kMaxSide) {
      throw ParseError(name, lines.number(), "more than " + std::to_string(Grid::kMaxSide) + " rows");
    }
  }
  while (lines.next(line)) {
    if (!detail::trim(line).empty() && line.front() != ';') {
      throw ParseError(name, lines.number(),
                       "expected the end of the grid after a blank line, got " + detail::quote(line));
    }
  }
  if (rows.empty()) throw ParseError(name, 0, "no grid rows ('#' and '.') in the file");
  const size_t width = rows.front().size();
  if (width > size_t(Grid::kMaxSide)) {
    throw ParseError(name, numbers.front(), "row is wider than " + std::to_string(Grid::kMaxSide) + " cells");
  }
  const auto height = int32_t(rows.size());
  if (int64_t(width) * height > Grid::kMaxCells) {
    throw ParseError(name, 0,
                     "grid of " + std::to_string(width) + " x " + std::to_string(height) +
                         " cells is above the " + std::to_string(Grid::kMaxCells) + "-cell limit");
  }
  if (width == 0) throw ParseError(name, numbers.front(), "empty row");
  MapData map;
  map.format = MapFormat::Ascii;
  map.source = name;
  map.grid = Grid(int32_t(width), height);
  for (size_t r = 0; r < rows.size(); ++r) {
    if (rows[r].size() != width) {
      throw ParseError(name, numbers[r],
                       "row has " + std::to_string(rows[r].size()) + " cells, expected " +
                           std::to_string(width) + " like the first row");
    }
    const auto y = int32_t(height - 1 - int32_t(r));
    for (size_t x = 0; x < width; ++x) {
      const char c = rows[r][x];
      const Cell cell{int32_t(x), y};
      if (c == '#') {
        map.grid.set_blocked(cell, true);
      } else if (c == 'S' || c == 'G') {
        auto& marker = c == 'S' ? map.start : map.goal;
        if (marker) {
          throw ParseError(name, numbers[r], std::string("a second '") + c + "' marker");
        }
        marker = cell;
      } else if (c != '.') {
        throw ParseError(name, numbers[r],
                         "unknown cell " + detail::quote(std::string_view(&c, 1)) + " at column " +
                             std::to_string(x + 1) + " (expected '#', '.', 'S' or 'G')");
      }
    }
  }
  return map;
}

MapData read_ascii_map(const std::string& path) { return parse_ascii_map(detail::read_file(path), path); }

std::string format_ascii_grid(const Grid& grid) {
  std::string out;
  out.reserve(size_t(grid.width() + 1) * size_t(grid.height()));
  for (int32_t y = grid.height() - 1; y >= 0; --y) {
    for (int32_t x = 0; x < grid.width(); ++x) out += grid.blocked(x, y) ? '#' : '.';
    out += '\n';
  }
  return out;
}

void write_ascii_map(const std::string& path, const Grid& grid) {
  write_file_atomic(path, format_ascii_grid(grid));
}

}  // namespace gridnav::io
