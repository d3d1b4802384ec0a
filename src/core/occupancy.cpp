#include "gridnav/core/occupancy.hpp"

namespace gridnav {

Grid to_grid(const OccupancyGrid& map, int occupied_at, bool unknown_is_blocked) {
  Grid grid(map.width, map.height);
  for (int32_t y = 0; y < map.height; ++y) {
    for (int32_t x = 0; x < map.width; ++x) {
      const int v = map.at(x, y);
      if (v < 0 ? unknown_is_blocked : v >= occupied_at) grid.set_blocked(x, y, true);
    }
  }
  return grid;
}

Grid unknown_cells(const OccupancyGrid& map) { return to_grid(map, 101, true); }  // no value reaches 101

}  // namespace gridnav
