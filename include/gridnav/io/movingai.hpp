#pragma once
// Moving AI benchmark maps (.map) and scenarios (.scen) (Sturtevant 2012).
#include <string>
#include <string_view>
#include <vector>

#include "gridnav/io/map.hpp"

namespace gridnav::io {

/// Parses a Moving AI .map text: "type", "height", "width", "map" and the rows; '.', 'G', 'S'
/// are passable, '@', 'O', 'T', 'W' blocked; CRLF accepted. Row 0 of the file becomes y = H - 1.
/// `name` is used in errors.
Grid parse_movingai_map(std::string_view text, const std::string& name);
MapData read_movingai_map(const std::string& path);

/// One query of a .scen file, in the file's coordinates (x right, y down from the top row).
struct ScenQuery {
  int64_t bucket = 0;
  std::string map;  // the map column as written; use its base name
  int32_t map_width = 0;
  int32_t map_height = 0;
  Cell start;  // file coordinates
  Cell goal;   // file coordinates
  double optimal = 0.0;
  int64_t line = 0;  // line number in the file
};

/// Parses a .scen text: a "version" line, then 9 columns a line.
std::vector<ScenQuery> parse_scen(std::string_view text, const std::string& name);
std::vector<ScenQuery> read_scen(const std::string& path);

/// A Moving AI (x, y) (y down) as a grid cell (y up) of a map `height` rows high.
inline Cell from_movingai(Cell file_xy, int32_t height) { return {file_xy.x, height - 1 - file_xy.y}; }
inline Cell to_movingai(Cell cell, int32_t height) { return {cell.x, height - 1 - cell.y}; }

}  // namespace gridnav::io
