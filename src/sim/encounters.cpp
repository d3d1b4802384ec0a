#include "gridnav/sim/encounters.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gridnav::sim {

std::vector<Encounter> mover_encounters(const std::vector<control::MovingObstacle>& outlines,
                                        const std::vector<TraceStep>& trace, double robot_radius,
                                        double distance) {
  if (!(distance > 0.0 && std::isfinite(distance))) {
    throw std::invalid_argument("the encounter distance must be a positive number [m]");
  }
  for (const TraceStep& s : trace) {
    if (s.movers.size() != outlines.size()) {
      throw std::invalid_argument("a trace step at t = " + std::to_string(s.t) + " has " +
                                  std::to_string(s.movers.size()) + " movers, the world " +
                                  std::to_string(outlines.size()));
    }
  }
  std::vector<Encounter> out;
  for (size_t k = 0; k < outlines.size(); ++k) {
    bool inside = false;
    Encounter e;
    for (size_t i = 0; i < trace.size(); ++i) {
      const TraceStep& s = trace[i];
      const double d = control::shape_gap(outlines[k], s.movers[k], {s.pose.x, s.pose.y}, robot_radius);
      const double v = s.command.v, w = std::abs(s.command.omega);
      if (d < distance && !inside) {
        inside = true;
        e = Encounter{};
        e.mover = int(k);
        e.t_begin = s.t;
        e.min_distance = d;
        e.v_before = i > 0 ? trace[i - 1].command.v : v;
        e.v_min = v;
        e.omega_peak = w;
      }
      if (inside) {
        e.t_end = s.t;
        e.min_distance = std::min(e.min_distance, d);
        e.v_min = std::min(e.v_min, v);
        e.omega_peak = std::max(e.omega_peak, w);
      }
      if (inside && (d >= distance || i + 1 == trace.size())) {
        inside = false;
        e.slowed = e.v_min < 0.8 * e.v_before;
        e.steered = e.omega_peak > 0.2;
        out.push_back(e);
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const Encounter& a, const Encounter& b) {
    return a.t_begin != b.t_begin ? a.t_begin < b.t_begin : a.mover < b.mover;
  });
  return out;
}

std::vector<Encounter> mover_encounters(const World& world, const EpisodeResult& episode, double robot_radius,
                                        double distance) {
  std::vector<control::MovingObstacle> outlines;
  for (const Mover& m : world.movers)
    outlines.push_back(control::MovingObstacle::outline(m.radius, m.box, m.half_extent));
  return mover_encounters(outlines, episode.trace, robot_radius, distance);
}

}  // namespace gridnav::sim
