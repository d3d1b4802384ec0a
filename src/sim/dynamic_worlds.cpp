#include "gridnav/sim/dynamic_worlds.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "gridnav/core/footprint.hpp"

namespace gridnav::sim {
namespace {

constexpr double kWidth = 20.0, kHeight = 10.0, kResolution = 0.2;
constexpr Point2D kStart{1.0, 5.0}, kGoal{19.0, 5.0};
constexpr double kKeepOut = 1.5;  // [m] between any route and the start or the goal

class Draw {
 public:
  explicit Draw(uint64_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * double(rng_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 rng_;  // its sequence is fixed by the standard
};

double route_length(const Mover& m) {
  double len = 0.0;
  const size_t n = m.waypoints.size();
  for (size_t i = 0; i + 1 < n; ++i)
    len += std::hypot(m.waypoints[i + 1].x - m.waypoints[i].x, m.waypoints[i + 1].y - m.waypoints[i].y);
  if (m.loop)
    len += std::hypot(m.waypoints[0].x - m.waypoints[n - 1].x, m.waypoints[0].y - m.waypoints[n - 1].y);
  return len;
}

}  // namespace

const std::vector<DynamicLevel>& dynamic_levels() {
  static const std::vector<DynamicLevel> levels{
      {"easy", 5, 0.2, 0.5}, {"medium", 10, 0.3, 0.8}, {"hard", 15, 0.5, 1.0}};
  return levels;
}

DynamicCase make_dynamic_case(const DynamicLevel& level, uint64_t seed) {
  DynamicCase c;
  World& w = c.world;
  w.resolution = kResolution;
  w.truth = Grid{int32_t(std::lround(kWidth / kResolution)), int32_t(std::lround(kHeight / kResolution))};
  w.known = w.truth;
  w.cell_shape = CellShape::Square;
  Draw d(seed);
  while (int(w.movers.size()) < level.movers) {
    Mover m;
    m.box = d.uniform(0.0, 1.0) < 0.3;
    const double size = d.uniform(0.2, 0.4);
    m.radius = size;
    m.half_extent = {size, d.uniform(0.2, 0.4)};
    const double margin = 0.5;  // keep the whole body on the floor
    auto point = [&] { return Point2D{d.uniform(2.5, kWidth - 2.5), d.uniform(margin, kHeight - margin)}; };
    m.loop = d.uniform(0.0, 1.0) < 0.3;
    const int n = m.loop ? 3 : 2;
    for (int i = 0; i < n; ++i) m.waypoints.push_back(point());
    const double len = route_length(m);
    if (len < 3.0 || (!m.loop && len > 10.0)) continue;  // redraw
    bool clear = true;
    for (int i = 0; i < n && clear; ++i) {
      const Point2D a = m.waypoints[size_t(i)], b = m.waypoints[size_t((i + 1) % n)];
      if (!m.loop && i == 1) break;
      clear =
          point_segment_distance(kStart, a, b) >= kKeepOut && point_segment_distance(kGoal, a, b) >= kKeepOut;
    }
    if (!clear) continue;
    m.speed = d.uniform(level.speed_min, level.speed_max);
    m.phase = d.uniform(0.0, m.loop ? len : 2.0 * len);
    w.movers.push_back(std::move(m));
  }
  c.spec.start = {kStart.x, kStart.y, 0.0};
  c.spec.goal = kGoal;
  c.spec.time_limit = 60.0;
  c.spec.d_safe = 0.3;
  c.spec.record_trace = false;
  return c;
}

void randomize_phases(World& world, uint64_t seed) {
  Draw d(seed);
  for (Mover& m : world.movers) {
    const double walk = m.loop ? route_length(m) : 2.0 * route_length(m);
    m.phase = d.uniform(0.0, walk);
  }
}

}  // namespace gridnav::sim
