#pragma once
// One DWA rollout: a constant (v, omega) from the current pose over the horizon, checked against
// the static map and the predicted movers at the times the robot would be there; optionally
// continued by braking to a stop and standing, against the movers (a stop in a mover's way is no
// refuge).
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include "gridnav/control/diff_drive.hpp"
#include "gridnav/control/moving_obstacle.hpp"
#include "gridnav/core/footprint.hpp"

namespace gridnav::control {

/// Why a rollout may not be driven.
enum class RolloutVerdict : uint8_t {
  Admissible,
  CollisionStatic,  // it touches the map (or its edge) within the horizon
  CollisionMover,   // a predicted mover touches it within the horizon
  Braking,          // too fast to stop within its least free distance (Va)
  MoverAfterStop,   // braking to a stop at its end, a predicted mover would run into it
};
/// "admissible", "collision_static", "collision_mover", "braking", "mover_after_stop".
const char* to_string(RolloutVerdict v);

struct Rollout {
  Twist2D command;
  Pose2D end;  // after the horizon (where the loop stopped, when it collided)
  double least_gap = std::numeric_limits<double>::infinity();     // [m] static and movers
  double least_static = std::numeric_limits<double>::infinity();  // [m] static only
  double least_frozen = std::numeric_limits<double>::infinity();  // [m] to the movers where they are now
  /// [s] from now, the first time a predicted mover touches the robot: along the rollout, then
  /// braking to a stop and standing until the stand horizon; +inf: none.
  double mover_contact = std::numeric_limits<double>::infinity();
  /// [m] the least gap to the predicted movers along the rollout and the continuation that meets
  /// them later (the better way on): how narrowly it escapes them.
  double least_escape = std::numeric_limits<double>::infinity();
  RolloutVerdict verdict = RolloutVerdict::Admissible;
  /// An escape manoeuvre that came to a stop within its steps, clear of the map all the way.
  bool stops = false;
};

struct RolloutSetup {
  Pose2D start;
  Twist2D velocity;           // the robot's now (escape manoeuvres start from it)
  double dt = 0.1;            // [s]
  int steps = 30;             // the horizon is steps * dt
  double robot_radius = 0.3;  // [m]
  double start_gap = 0.0;     // [m] free distance at the start (for the bound between poses)
  double start_static = 0.0;  // [m] the same to the map alone
  double mover_speed = 0.0;   // [m/s] the fastest predicted mover
  const std::vector<MovingObstacle>* movers = nullptr;
  /// Optional: the movers' centres at steps k = 0..centre_steps (time k * dt), movers->size() a
  /// step (mover m of step k at k * size + m): the same values as centre_at(k * dt), computed once
  /// a cycle instead of once a rollout (DwaPlanner::plan).
  const Point2D* centres = nullptr;
  int centre_steps = -1;
  /// Optional, with centres (cull_movers): at step k only the movers nearby[near_begin[k] ..
  /// near_begin[k + 1]) are measured, the others being farther than exact_gap (within the
  /// horizon) or exact_after (the stand steps after it, whose gaps decide only the contact).
  const uint32_t* near_begin = nullptr;
  const uint16_t* nearby = nullptr;
  /// [m] with nearby: a least gap below exact_gap - (travel in a step) is exact; above it, at
  /// least that (the movers left out are farther). least_escape: the same below exact_after.
  double exact_gap = std::numeric_limits<double>::infinity();
  double exact_after = std::numeric_limits<double>::infinity();
  /// false: only the contact time matters after the horizon (not least_escape, the evasion's
  /// order), so a stop that meets no mover spares the drive on.
  bool escape_gaps = true;
  bool frozen_movers = false;  // also the least gap to the movers held where they are now
  int stand_steps = 0;         // after the horizon: steps of braking, then standing (movers only)
  double brake = 1.0;          // [m/s^2] deceleration while braking (DwaPlanner: the robot's accel)
  /// A polygon robot (nullptr or a disc: the disc of robot_radius): the movers' gaps are the
  /// polygon's at each pose, and the bound between poses counts its corners' turning.
  const Footprint* footprint = nullptr;
  /// [m/s per rad/s] how fast the outline's farthest point moves as the robot turns (0 for a disc).
  double turn_reach() const { return footprint ? footprint->turn_reach() : 0.0; }
};

/// Free distance [m] of the robot of setup s at (x, y, yaw) to mover o centred at c.
inline double mover_gap_at(const RolloutSetup& s, const MovingObstacle& o, Point2D c, double x, double y,
                           double yaw) {
  if (!s.footprint || s.footprint->is_disc()) return shape_gap(o, c, {x, y}, s.robot_radius);
  return o.box ? footprint_box_gap(*s.footprint, {x, y, yaw}, c, o.half_extent)
               : footprint_disc_gap(*s.footprint, {x, y, yaw}, c, o.radius);
}

/// Free distance [m] of the robot of setup s at (x, y, yaw) to the predicted movers at time t.
inline double movers_gap(const RolloutSetup& s, double x, double y, double yaw, double t) {
  double g = std::numeric_limits<double>::infinity();
  if (!s.movers) return g;
  for (const MovingObstacle& o : *s.movers) g = std::min(g, mover_gap_at(s, o, o.centre_at(t), x, y, yaw));
  return g;
}

namespace detail {

/// The least gap to the movers (indices `ids`, or all n when null) centred at c[m].
inline double least_mover_gap(const RolloutSetup& s, double x, double y, double yaw, const Point2D* c,
                              const uint16_t* ids, size_t n) {
  double g = std::numeric_limits<double>::infinity();
  const bool disc = !s.footprint || s.footprint->is_disc();
  for (size_t i = 0; i < n; ++i) {
    const size_t m = ids ? ids[i] : i;
    const MovingObstacle& o = (*s.movers)[m];
    if (disc && !o.box && std::isfinite(g)) {
      // A disc no nearer than the least gap so far: no square root (the rollouts' hot loop).
      const double dx = x - c[m].x, dy = y - c[m].y, within = g + o.radius + s.robot_radius;
      if (within > 0.0 && dx * dx + dy * dy > within * within * (1.0 + 1e-12)) continue;
    }
    g = std::min(g, mover_gap_at(s, o, c[m], x, y, yaw));
  }
  return g;
}

}  // namespace detail

/// The same at step k (time k * dt), from the setup's table of centres where it has one (and
/// its movers near enough at step k, where it has those).
inline double movers_gap_step(const RolloutSetup& s, double x, double y, double yaw, int k) {
  if (!s.centres || k < 0 || k > s.centre_steps) return movers_gap(s, x, y, yaw, k * s.dt);
  const Point2D* c = s.centres + size_t(k) * s.movers->size();
  if (!s.nearby) return detail::least_mover_gap(s, x, y, yaw, c, nullptr, s.movers->size());
  const uint32_t b = s.near_begin[k], e = s.near_begin[k + 1];
  return detail::least_mover_gap(s, x, y, yaw, c, s.nearby + b, e - b);
}

/// The gap at step k's pose to the movers held where they are now (mover_braking).
inline double frozen_gap_step(const RolloutSetup& s, double x, double y, double yaw, int k) {
  if (!s.centres || k < 0 || k > s.centre_steps) return movers_gap(s, x, y, yaw, 0.0);
  if (!s.nearby) return detail::least_mover_gap(s, x, y, yaw, s.centres, nullptr, s.movers->size());
  const uint32_t b = s.near_begin[k], e = s.near_begin[k + 1];
  return detail::least_mover_gap(s, x, y, yaw, s.centres, s.nearby + b, e - b);
}

/// The lists of cull_movers.
struct NearbyMovers {
  std::vector<uint32_t> begin;
  std::vector<uint16_t> ids;
};

/// Points setup s (with its table of centres) at the movers that can come within `exact` [m] of
/// a robot leaving s.start at no more than `speed` [m/s], step by step (where they will be, and
/// with frozen_movers where they are now), and within `after` in the stand steps; the rollouts
/// measure only those. A mover is farther than its centre's distance less its reach and the
/// robot's outline.
inline void cull_movers(RolloutSetup& s, double speed, double exact, double after, NearbyMovers& near) {
  near.begin.clear();
  near.ids.clear();
  s.nearby = nullptr;
  s.near_begin = nullptr;
  s.exact_gap = s.exact_after = std::numeric_limits<double>::infinity();
  const size_t n = s.movers ? s.movers->size() : 0;
  if (!s.centres || n == 0 || n > 65535) return;
  const double outline =
      s.footprint && !s.footprint->is_disc() ? s.footprint->circumscribed_radius() : s.robot_radius;
  auto within_of = [&](Point2D c, const MovingObstacle& o, double within) {  // no square root
    const double dx = c.x - s.start.x, dy = c.y - s.start.y, r = within + o.reach() + outline;
    return r >= 0.0 && dx * dx + dy * dy <= r * r;
  };
  near.begin.reserve(size_t(s.centre_steps) + 2);
  for (int k = 0; k <= s.centre_steps; ++k) {
    near.begin.push_back(uint32_t(near.ids.size()));
    const bool horizon = k <= s.steps;
    const double within = (horizon ? exact : after) + speed * k * s.dt;
    const Point2D* c = s.centres + size_t(k) * n;
    for (size_t m = 0; m < n; ++m) {
      const MovingObstacle& o = (*s.movers)[m];
      const bool frozen = horizon && s.frozen_movers && within_of(s.centres[m], o, within);
      const bool close = within_of(c[m], o, within) || frozen;
      if (close) near.ids.push_back(uint16_t(m));
    }
  }
  near.begin.push_back(uint32_t(near.ids.size()));
  s.near_begin = near.begin.data();
  s.nearby = near.ids.data();
  s.exact_gap = exact;
  s.exact_after = after;
}

/// Fills `centres` with the movers' centres at steps 0..steps of setup s and points s at it.
inline void tabulate_centres(RolloutSetup& s, int steps, std::vector<Point2D>& centres) {
  centres.clear();
  s.centres = nullptr;
  s.centre_steps = -1;
  if (!s.movers || s.movers->empty()) return;
  centres.reserve(size_t(steps + 1) * s.movers->size());
  for (int k = 0; k <= steps; ++k) {
    for (const MovingObstacle& o : *s.movers) centres.push_back(o.centre_at(k * s.dt));
  }
  s.centres = centres.data();
  s.centre_steps = steps;
}

/// The SPEC's discrete model along one constant command: each step turns the heading by
/// omega dt, then moves v dt along it. The heading's cosine and sine are rotated by the step's
/// angle (one sin/cos a rollout, not a step); roll_out and nearest_approach step with it.
class ArcStepper {
 public:
  ArcStepper(Pose2D start, Twist2D u, double dt)
      : c_step_(std::cos(u.omega * dt)),
        s_step_(std::sin(u.omega * dt)),
        c_(std::cos(start.yaw)),
        s_(std::sin(start.yaw)),
        v_dt_(u.v * dt),
        x(start.x),
        y(start.y) {}
  void step() {
    const double c2 = c_ * c_step_ - s_ * s_step_;
    s_ = s_ * c_step_ + c_ * s_step_;
    c_ = c2;
    x += v_dt_ * c_;
    y += v_dt_ * s_;
  }

 private:
  double c_step_, s_step_, c_, s_, v_dt_;

 public:
  double x, y;  // [m] the position after the steps so far
};

/// [m] how near the rollout of command u from `start` comes to p within `steps` steps of dt (the
/// discrete model of roll_out).
inline double nearest_approach(Pose2D start, Twist2D u, double dt, int steps, Point2D p) {
  ArcStepper arc(start, u, dt);
  double best = std::hypot(p.x - arc.x, p.y - arc.y);
  for (int k = 1; k <= steps; ++k) {
    arc.step();
    best = std::min(best, std::hypot(p.x - arc.x, p.y - arc.y));
  }
  return best;
}

/// The static gap callable at a pose: one taking a Pose2D gets it, one taking a Point2D the
/// position (a disc's gap does not turn).
template <class StaticGap>
double static_gap_at(const StaticGap& static_gap, double x, double y, double yaw) {
  if constexpr (std::is_invocable_v<const StaticGap&, Pose2D>) {
    return static_gap(Pose2D{x, y, yaw});
  } else {
    return static_gap(Point2D{x, y});
  }
}

/// Rolls one command out with the SPEC's discrete model (step_pose; cos and sin advance by a
/// fixed rotation each step). static_gap(Point2D) is the robot's free distance to the map.
/// Between two poses the free distance cannot dip below (g_prev + g - travel) / 2 (it is
/// 1-Lipschitz in the robot's position and the movers'): the least gap counts that too, so no
/// corner hides between samples. The rollout stops at its first collision. With `poses`, the
/// horizon's poses are appended there.
template <class StaticGap>
Rollout roll_out(const RolloutSetup& s, Twist2D u, const StaticGap& static_gap,
                 std::vector<Pose2D>* poses = nullptr);

/// [s] from now, when a mover touches the robot that goes on from `from` (at the horizon) with
/// speed v and turn rate w, decelerating at `brake` (the curvature kept); +inf: not within the
/// stand steps. Static obstacles end a continuation that does not brake (a contact at once).
/// `least` takes the least mover gap on the way.
template <class StaticGap, class MoversGap>
double continue_after(const RolloutSetup& s, Pose2D from, double v, double w, double previous, double brake,
                      const StaticGap& static_gap, const MoversGap& movers_gap, double& least) {
  const double dt = s.dt;
  double c = std::cos(from.yaw), sn = std::sin(from.yaw), x = from.x, y = from.y;
  double speed = std::abs(v), turn = w;
  const bool polygon = s.footprint && !s.footprint->is_disc();  // only a polygon's gaps turn
  for (int j = 1; j <= s.stand_steps; ++j) {
    const int k = s.steps + j;
    const double t = k * dt;
    const double slower = std::max(0.0, speed - brake * dt);
    if (speed > 0.0) turn *= slower / speed;
    speed = slower;
    if (turn != 0.0) {
      const double ct = std::cos(turn * dt), st = std::sin(turn * dt);
      const double c2 = c * ct - sn * st;
      sn = sn * ct + c * st;
      c = c2;
    }
    const double sv = v < 0.0 ? -speed : speed;
    x += sv * dt * c;
    y += sv * dt * sn;
    const double yaw = polygon ? std::atan2(sn, c) : from.yaw;
    if (brake <= 0.0 && static_gap_at(static_gap, x, y, yaw) <= 0.0) {
      least = -std::numeric_limits<double>::infinity();
      return (s.steps + 1) * dt;
    }
    const double g = movers_gap(x, y, yaw, k);
    least = std::min(least, g);
    const double travel = (speed + std::abs(turn) * s.turn_reach() + s.mover_speed) * dt;
    if (g <= 0.0 || (previous + g - travel) / 2.0 <= 0.0) return t;
    previous = g;
  }
  return std::numeric_limits<double>::infinity();
}

template <class StaticGap>
Rollout roll_out(const RolloutSetup& s, Twist2D u, const StaticGap& static_gap, std::vector<Pose2D>* poses) {
  Rollout r;
  r.command = u;
  const double v = u.v, w = u.omega, dt = s.dt;
  ArcStepper arc(s.start, u, dt);
  double previous = s.start_gap, previous_static = s.start_static;
  // From the first step on: the start is every rollout's, so it tells none apart.
  double least_mover = std::numeric_limits<double>::infinity();
  auto movers_gap = [&](double px, double py, double yaw, int step) {
    return control::movers_gap_step(s, px, py, yaw, step);
  };
  const double turning = std::abs(w) * s.turn_reach();  // [m/s] of the outline's corners
  const double travel = (std::abs(v) + turning + s.mover_speed) * dt;
  int k = 1;
  for (; k <= s.steps; ++k) {
    arc.step();
    const double x = arc.x, y = arc.y;
    const double yaw = s.start.yaw + w * dt * k;
    if (poses) poses->push_back({x, y, yaw});
    const double gs = static_gap_at(static_gap, x, y, yaw);
    const double gm = movers_gap(x, y, yaw, k);
    least_mover = std::min(least_mover, gm);
    if (s.frozen_movers) r.least_frozen = std::min(r.least_frozen, control::frozen_gap_step(s, x, y, yaw, k));
    const double g = std::min(gs, gm);
    r.least_static =
        std::min({r.least_static, gs, (previous_static + gs - (std::abs(v) + turning) * dt) / 2.0});
    r.least_gap = std::min({r.least_gap, g, (previous + g - travel) / 2.0});
    previous = g;
    previous_static = gs;
    if (r.least_gap <= 0.0) {
      const bool mover = r.least_static > 0.0;
      r.verdict = mover ? RolloutVerdict::CollisionMover : RolloutVerdict::CollisionStatic;
      if (mover) {
        r.mover_contact = k * dt;
        r.least_escape = least_mover;  // how narrowly it meets them (the evasion's tie-break)
      }
      break;
    }
  }
  r.end = {arc.x, arc.y, s.start.yaw + w * dt * std::min(k, s.steps)};
  if (r.verdict != RolloutVerdict::Admissible || !s.movers || s.movers->empty() || s.stand_steps <= 0)
    return r;
  // After the horizon the robot has two ways on: brake to a stop on the same arc and stand, or
  // drive on straight at its speed. The rollout's contact time is that of the better one (a
  // robot chased down a corridor must not stop; one crossing before a mover must not go on).
  double stop_least = least_mover, go_least = least_mover;
  const double stop = continue_after(s, r.end, v, w, previous, s.brake, static_gap, movers_gap, stop_least);
  if (!s.escape_gaps && std::isinf(stop)) {
    r.mover_contact = stop;
    r.least_escape = stop_least;
    return r;
  }
  const double go = continue_after(s, r.end, v, 0.0, previous, 0.0, static_gap, movers_gap, go_least);
  r.mover_contact = std::max(stop, go);
  const bool by_stop = stop > go || (stop == go && stop_least >= go_least);
  r.least_escape = by_stop ? stop_least : go_least;
  return r;
}

}  // namespace gridnav::control
