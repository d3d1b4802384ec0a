#include "gridnav/sim/episode.hpp"

#include "gridnav/sim/sensor.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace gridnav::sim {
namespace {

// The least free distance over a step from pose a with command u for dt, certified: between
// sub-times with gaps g0, g1 the gap cannot dip below (g0 + g1 - speed * span) / 2 (speed bounds
// how fast the robot and the movers close in). Intervals that do not prove a positive gap are
// halved, at most 64 times a step.
double swept_gap(const World& w, Pose2D a, control::Twist2D u, double t0, double dt, const Footprint& r,
                 double speed, double cap) {
  struct Probe {
    double s, g;
  };
  auto probe = [&](double s) {
    const Pose2D p = control::arc_pose(a, u, s);
    return Probe{s, w.gap(p, r, t0 + s, cap)};
  };
  const Probe start = probe(0.0), end = probe(dt);
  double least = std::min(start.g, end.g);
  std::vector<std::pair<Probe, Probe>> todo{{start, end}};
  for (int budget = 64; !todo.empty() && least > 0.0 && budget > 0; --budget) {
    const auto [p0, p1] = todo.back();
    todo.pop_back();
    if ((p0.g + p1.g - speed * (p1.s - p0.s)) / 2.0 > 0.0) continue;
    const Probe m = probe(0.5 * (p0.s + p1.s));
    least = std::min(least, m.g);
    todo.emplace_back(p0, m);
    todo.emplace_back(m, p1);
  }
  return least;
}

// The first contact within a step from pose a with command u (whose least gap is <= 0): when
// (to 1/256 of the step), with what, and whether the robot's own motion closed the gap.
Contact describe_contact(const World& w, Pose2D a, control::Twist2D u, double t0, double dt,
                         const Footprint& r) {
  const double cap = 10.0;
  double s = dt;
  for (int k = 0; k <= 256; ++k) {
    const Pose2D p = control::arc_pose(a, u, dt * k / 256.0);
    if (w.gap(p, r, t0 + dt * k / 256.0, cap) <= 0.0) {
      s = dt * k / 256.0;
      break;
    }
  }
  const Pose2D p = control::arc_pose(a, u, s);
  const double t = t0 + s;
  Contact c;
  c.t = t;
  c.robot_speed = std::abs(u.v);
  // What is nearest at the contact: the map or one of the movers.
  auto gap_to = [&](int mover, Point2D q) {
    const Pose2D at{q.x, q.y, p.yaw};
    return mover < 0 ? w.static_gap(at, r, cap) : mover_gap(w.movers[size_t(mover)], at, r, t);
  };
  double least = gap_to(-1, {p.x, p.y});
  for (int m = 0; m < int(w.movers.size()); ++m) {
    const double g = gap_to(m, {p.x, p.y});
    if (g < least) {
      least = g;
      c.mover = m;
    }
  }
  // The robot's velocity against the direction to the obstacle (minus the gap's gradient).
  const double h = 1e-4;
  const double gx = (gap_to(c.mover, {p.x + h, p.y}) - gap_to(c.mover, {p.x - h, p.y})) / (2 * h);
  const double gy = (gap_to(c.mover, {p.x, p.y + h}) - gap_to(c.mover, {p.x, p.y - h})) / (2 * h);
  const double closing = -(u.v * std::cos(p.yaw) * gx + u.v * std::sin(p.yaw) * gy);
  c.robot_moving_towards = std::abs(u.v) > 0.01 && closing > 0.0;
  return c;
}

// The control cycle's mean, max, p50, p95 and p99 (nearest rank) from out.cycle_us.
void summarize_cycles(EpisodeResult& out) {
  const std::vector<double>& cycle_us = out.cycle_us;
  if (cycle_us.empty()) return;
  double sum = 0.0;
  for (const double c : cycle_us) sum += c;
  out.mean_cycle_us = sum / double(cycle_us.size());
  out.max_cycle_us = *std::max_element(cycle_us.begin(), cycle_us.end());
  std::vector<double> sorted = cycle_us;
  for (const auto& [q, value] : {std::pair{0.5, &out.p50_cycle_us}, std::pair{0.95, &out.p95_cycle_us},
                                 std::pair{0.99, &out.p99_cycle_us}}) {
    const size_t k = size_t(std::ceil(q * double(sorted.size()))) - 1;
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(k), sorted.end());
    *value = sorted[k];
  }
}

// One cycle of the trace: the pose reached, the command, the movers (true and tracked), and with
// record_search an even subset of the cycle's DWA samples and the chosen one.
TraceStep trace_step(const World& world, const NavigatorParams& params, double t, Pose2D pose, double gap,
                     NavigatorStep& s, bool record_search) {
  TraceStep step;
  step.t = t;
  step.pose = pose;
  step.command = s.command;
  step.wheels = control::to_wheels(s.command, params.dwa.robot.wheel_base);
  step.subgoal = s.subgoal;
  step.gap = gap;
  step.replanned = s.replanned;
  step.replan_reason = to_string(s.replan_reason);
  step.revealed = std::move(s.revealed);
  for (const Mover& m : world.movers) step.movers.push_back(m.position(t));
  step.tracked = std::move(s.movers);
  step.evasive = s.evasive;
  step.holding = s.holding;
  if (record_search) {
    const control::DwaResult& d = s.dwa;
    const size_t n = d.samples.size(), stride = std::max<size_t>(1, (n + kRolloutsKept - 1) / kRolloutsKept);
    for (size_t i = 0; i < n; ++i) {
      const bool chosen = int(i) == d.best;
      if (i % stride != 0 && !chosen) continue;
      step.rollouts.push_back({d.samples[i], d.admissible[i] != 0, chosen});
    }
  }
  return step;
}

}  // namespace

void check_episode(const EpisodeSpec& spec, const NavigatorParams& params) {
  if (!(spec.time_limit > 0.0) || !std::isfinite(spec.time_limit)) {
    throw std::invalid_argument("time_limit must be a finite number > 0 [s]");
  }
  if (!(spec.d_safe >= 0.0) || !std::isfinite(spec.d_safe)) {
    throw std::invalid_argument("d_safe must be a finite number >= 0 [m]");
  }
  const double cycles = std::ceil(spec.time_limit / params.dwa.dt);
  if (cycles > kMaxEpisodeCycles) {
    throw std::invalid_argument("time_limit " + number_text(spec.time_limit) + " s at dt " +
                                number_text(params.dwa.dt) + " s is " + number_text(cycles) +
                                " control cycles; at most " + number_text(kMaxEpisodeCycles));
  }
}

namespace {

// The start must be a pose the robot fits at: bad input, not a collision (a suite would count it
// as one).
void check_start(const World& world, Pose2D pose, const Footprint& r, double cap) {
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.yaw) ||
      world.static_gap(pose, r, cap) <= 0.0) {
    throw std::invalid_argument("the start (" + number_text(pose.x) + ", " + number_text(pose.y) +
                                ") is inside an obstacle or off the map for the robot (" + r.describe() +
                                ")");
  }
}

// The trace's record of a plan: when, why, whether one was found, and what the navigator planned.
void record_plan(const EpisodeSpec& spec, const Navigator& nav, double t, const std::string& reason,
                 bool found, EpisodeResult& out) {
  if (!spec.record_trace) return;
  PlanRecord p;
  p.t = t;
  p.reason = reason;
  p.found = found;
  if (found) {
    p.jump_points = nav.jump_points();
    p.expanded = nav.expanded();
    for (const smooth::PathSample& s : nav.reference()) p.reference.push_back({s.pose.x, s.pose.y});
  }
  out.plans.push_back(std::move(p));
}

// The simulated robot: drives a cycle's command for dt, measuring the gap it sweeps past (to the
// static world and the movers where they are meanwhile) and what the episode counts.
struct RobotMotion {
  RobotMotion(const World& w, const EpisodeSpec& s, const NavigatorParams& p)
      : world(w), spec(s), params(p), robot(p.dwa.robot.outline()), pose(s.start) {
    for (const Mover& m : w.movers) mover_speed = std::max(mover_speed, m.speed);
  }
  const World& world;
  const EpisodeSpec& spec;
  const NavigatorParams& params;
  Footprint robot;
  double mover_speed = 0.0;  // [m/s] the fastest mover's
  double cap = 10.0;         // [m] gaps are measured up to this
  Pose2D pose;
  control::Twist2D velocity;
  double t = 0.0;

  /// Drives s.command for one cycle; false when the robot touched an obstacle on the way.
  bool drive(NavigatorStep& s, EpisodeResult& out) {
    const double dt = params.dwa.dt;
    const double speed = std::abs(s.command.v) + std::abs(s.command.omega) * robot.turn_reach() + mover_speed;
    const double g = swept_gap(world, pose, s.command, t, dt, robot, speed, cap);
    const Pose2D before = pose;
    pose = control::arc_pose(pose, s.command, dt);
    out.path_length += std::abs(s.command.v) * dt;
    out.min_clearance = std::min(out.min_clearance, g);
    if (g < spec.d_safe) out.time_below_safe += dt;
    velocity = s.command;
    t += dt;
    ++out.steps;
    if (spec.record_trace) out.trace.push_back(trace_step(world, params, t, pose, g, s, spec.record_search));
    if (g > 0.0) return true;
    out.collision = true;
    out.contacts.push_back(describe_contact(world, before, s.command, t - dt, dt, robot));
    return false;
  }
};

}  // namespace

EpisodeResult run_episode(const World& world, const EpisodeSpec& spec, const NavigatorParams& params,
                          const std::function<void()>& interrupt_check) {
  world.validate();
  check_episode(spec, params);
  EpisodeResult out;
  Navigator nav(world, params);
  Sensor sensor(world, params.sensor(spec.sensor_noise, spec.seed));
  nav.record_search(spec.record_trace && spec.record_search);
  RobotMotion robot(world, spec, params);
  check_start(world, robot.pose, robot.robot, robot.cap);
  out.min_clearance = world.gap(robot.pose, robot.robot, 0.0, robot.cap);
  if (out.min_clearance <= 0.0) {
    out.collision = true;  // a mover is there at t = 0
    return out;
  }
  const bool started = nav.start(robot.pose, spec.goal);
  record_plan(spec, nav, 0.0, "start", started, out);
  if (!started) {
    out.no_path = true;
    return out;
  }
  while (true) {
    if (interrupt_check) interrupt_check();
    const Pose2D& pose = robot.pose;
    if (std::hypot(spec.goal.x - pose.x, spec.goal.y - pose.y) <= params.goal_tolerance) {
      out.success = true;
      break;
    }
    if (robot.t >= spec.time_limit - 1e-9) {
      out.timeout = true;
      break;
    }
    const auto c0 = std::chrono::steady_clock::now();
    NavigatorStep s = nav.step(sensor.observe({pose.x, pose.y}, robot.t), pose, robot.velocity);
    out.cycle_us.push_back(
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - c0).count());
    if (s.replanned) record_plan(spec, nav, robot.t, to_string(s.replan_reason), !s.no_path, out);
    if (s.no_path) {
      // No path on the map the robot knows, where unknown cells count as free: sensing only adds
      // obstacles, so there is none in the world either. Stop here, not at the time limit.
      out.no_path = true;
      break;
    }
    if (!robot.drive(s, out)) break;
  }
  out.time_s = robot.t;
  out.replans = nav.replans();
  // Ran out of time with no path to the goal on the map the robot knows.
  out.no_path = out.no_path || (!out.success && !out.collision && !nav.has_path());
  summarize_cycles(out);
  return out;
}

}  // namespace gridnav::sim
