#include "gridnav/sim/encounters.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gridnav::sim {
namespace {

// The step of `alone` nearest to p (the place the run without movers passed closest).
const TraceStep& nearest_step(const std::vector<TraceStep>& alone, Point2D p) {
  size_t best = 0;
  double best_d = INFINITY;
  for (size_t i = 0; i < alone.size(); ++i) {
    const double d = std::hypot(alone[i].pose.x - p.x, alone[i].pose.y - p.y);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return alone[best];
}

constexpr double kSlower = 0.8;            // slowed: below this share of the speed it is compared with
constexpr double kOmegaDifference = 0.05;  // [rad/s] steered: omega differing by more than this
constexpr double kMoving = 0.05;           // [m/s] the run without movers was moving there

// Attributes e against the run without movers over its steps [first, last] of trace.
void attribute(Encounter& e, const std::vector<TraceStep>& trace, size_t first, size_t last,
               const std::vector<TraceStep>& alone) {
  e.attributed = true;
  e.slowed = e.steered = false;
  double least_share = INFINITY;
  for (size_t i = first; i <= last; ++i) {
    const TraceStep& s = trace[i];
    const TraceStep& there = nearest_step(alone, {s.pose.x, s.pose.y});
    const double v0 = there.command.v, dw = std::abs(s.command.omega - there.command.omega);
    e.omega_difference = std::max(e.omega_difference, dw);
    if (v0 > kMoving && s.command.v / v0 < least_share) {
      least_share = s.command.v / v0;
      e.v_alone = v0;
    }
  }
  e.slowed = least_share < kSlower;
  e.steered = e.omega_difference > kOmegaDifference;
}

}  // namespace

double angular_chatter(const std::vector<TraceStep>& trace) {
  if (trace.size() < 3) return 0.0;
  int changes = 0, last_sign = 0;
  for (size_t i = 1; i < trace.size(); ++i) {
    const double dw = trace[i].command.omega - trace[i - 1].command.omega;
    const int sign = dw > 1e-9 ? 1 : dw < -1e-9 ? -1 : 0;
    if (sign == 0) continue;
    changes += last_sign != 0 && sign != last_sign;
    last_sign = sign;
  }
  const double span = trace.back().t - trace.front().t;
  return span > 0.0 ? double(changes) / span : 0.0;
}

std::vector<Encounter> mover_encounters(const std::vector<control::MovingObstacle>& outlines,
                                        const std::vector<TraceStep>& trace, double robot_radius,
                                        double distance, const std::vector<TraceStep>* alone) {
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
    size_t first = 0;
    for (size_t i = 0; i < trace.size(); ++i) {
      const TraceStep& s = trace[i];
      const double d = control::shape_gap(outlines[k], s.movers[k], {s.pose.x, s.pose.y}, robot_radius);
      const double v = s.command.v, w = std::abs(s.command.omega);
      if (d < distance && !inside) {
        inside = true;
        e = Encounter{};
        e.mover = int(k);
        e.t_begin = s.t;
        first = i;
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
        e.slowed = e.v_min < kSlower * e.v_before;
        e.steered = e.omega_peak > 0.2;
        if (alone && !alone->empty()) attribute(e, trace, first, i, *alone);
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
                                        double distance, const std::vector<TraceStep>* alone) {
  std::vector<control::MovingObstacle> outlines;
  for (const Mover& m : world.movers)
    outlines.push_back(control::MovingObstacle::outline(m.radius, m.box, m.half_extent));
  return mover_encounters(outlines, episode.trace, robot_radius, distance, alone);
}

}  // namespace gridnav::sim
