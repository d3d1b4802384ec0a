#pragma once
// Reading a trace's JSON back (internal header of report): its errors as ours, and the
// encounters of a read trace.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "gridnav/core/footprint.hpp"
#include "gridnav/core/types.hpp"
#include "gridnav/sim/encounters.hpp"

namespace gridnav::report::detail {

/// The JSON of a trace; std::invalid_argument "not a trace (JSON): ..." for a syntax error.
inline nlohmann::json parse_trace(const std::string& text) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("not a trace (JSON): ") + e.what());
  }
}

/// Runs `body` turning the JSON library's errors (a missing field, a wrong type) into ours.
template <class Body>
auto reading_trace(Body&& body) {
  try {
    return body();
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("not a gridnav trace: ") + e.what());
  }
}

/// The cells [x0, x1) x [y0, y1) shown of a grid (all of it, or a crop).
struct CellView {
  int32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

/// The occupied area (`--crop`, and the replay page's first view): the free cells' bounding box
/// with the cells `keep` (start, goal, path, ...), one cell of margin, within the grid [0, w) x
/// [0, h); the whole grid when no cell is free.
template <class Free>
CellView occupied_view(int32_t w, int32_t h, const Free& free, const std::vector<Cell>& keep) {
  CellView v{w, h, 0, 0};
  auto take = [&](int32_t x, int32_t y) {
    v.x0 = std::min(v.x0, x);
    v.y0 = std::min(v.y0, y);
    v.x1 = std::max(v.x1, x + 1);
    v.y1 = std::max(v.y1, y + 1);
  };
  for (int32_t y = 0; y < h; ++y) {
    for (int32_t x = 0; x < w; ++x) {
      if (free(x, y)) take(x, y);
    }
  }
  if (v.x1 <= v.x0 || v.y1 <= v.y0) return {0, 0, w, h};
  for (const Cell& c : keep) {
    if (c.x >= 0 && c.y >= 0 && c.x < w && c.y < h) take(c.x, c.y);
  }
  return {std::max(0, v.x0 - 1), std::max(0, v.y0 - 1), std::min(w, v.x1 + 1), std::min(h, v.y1 + 1)};
}

/// A read trace's occupied area: the cells that are neither known nor unknown obstacles, with
/// the robot's poses and the start and goal. std::invalid_argument for a world larger than a grid
/// can be (before anything is allocated).
CellView trace_view(const nlohmann::json& t);

/// The robot's outline of a read trace: its `robot_footprint` polygon (robot frame), or the disc
/// of robot_radius() (RobotParams' default when the trace has neither). std::invalid_argument "not a gridnav
/// trace: robot_footprint: ..." for a polygon Footprint::polygon refuses.
Footprint robot_outline(const nlohmann::json& t);
/// [m] the trace's robot_radius: a traced robot's disc (the pictures, the encounters); a trace
/// without one is of a robot of RobotParams' default radius. Throws std::invalid_argument for one
/// that is not a finite number > 0.
double robot_radius(const nlohmann::json& t);

/// sim::mover_encounters on a read trace (its world's movers, its steps).
std::vector<sim::Encounter> encounters_of(const nlohmann::json& t, double distance);

}  // namespace gridnav::report::detail
