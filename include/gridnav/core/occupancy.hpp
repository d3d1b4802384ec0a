#pragma once
// A nav_msgs/OccupancyGrid-like map: -1 unknown, 0 free .. 100 occupied.
#include <cstdint>
#include <vector>

#include "gridnav/core/grid.hpp"
#include "gridnav/core/types.hpp"

namespace gridnav {

/// Row-major, row 0 at the bottom (y up), as nav_msgs/OccupancyGrid.
struct OccupancyGrid {
  int32_t width = 0;
  int32_t height = 0;
  double resolution = 1.0;  // [m / cell]
  Pose2D origin;            // pose of cell (0, 0)'s lower-left corner [m, rad]
  std::vector<int8_t> data;

  int8_t at(int32_t x, int32_t y) const { return data[size_t(y) * size_t(width) + size_t(x)]; }
};

/// The binary planning grid: a cell is blocked when its value is >= occupied_at, or unknown
/// (-1) and unknown_is_blocked.
Grid to_grid(const OccupancyGrid& map, int occupied_at = 65, bool unknown_is_blocked = true);

/// The unknown (-1) cells alone, blocked.
Grid unknown_cells(const OccupancyGrid& map);

}  // namespace gridnav
