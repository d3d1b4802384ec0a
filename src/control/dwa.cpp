#include "gridnav/control/dwa.hpp"

#include "gridnav/control/critics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace gridnav::control {
namespace {

// Scales each admissible entry of raw into out by the chosen normalization.
// sigma of a term: out = (raw - offset) / scale over the admissible rollouts, with the scale
// (and offset) taken from `basis` (the term itself, or a term in the same unit).
void normalize(const std::vector<double>& raw, const std::vector<double>& basis,
               const std::vector<uint8_t>& ok, Normalization n, std::vector<double>& out) {
  out.assign(raw.size(), 0.0);
  double sum = 0.0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (size_t i = 0; i < basis.size(); ++i) {
    if (!ok[i]) continue;
    sum += std::abs(basis[i]);  // |.|: a term with both signs (reversing speeds) cannot sum to ~0
    lo = std::min(lo, basis[i]);
    hi = std::max(hi, basis[i]);
  }
  const bool self = &raw == &basis;
  for (size_t i = 0; i < raw.size(); ++i) {
    if (!ok[i]) continue;
    switch (n) {
      case Normalization::None:
        out[i] = raw[i];
        break;
      case Normalization::Sum:
        out[i] = sum != 0.0 ? raw[i] / sum : 0.0;
        break;
      case Normalization::MinMax:
        out[i] = hi > lo ? (raw[i] - (self ? lo : 0.0)) / (hi - lo) : 0.0;
        break;
    }
  }
}

// A score already in [0, 1] against the number of admissible rollouts: under Sum it weighs as
// much as a term whose rollouts all score alike; MinMax and None keep it.
void normalize_by_count(const std::vector<double>& raw, const std::vector<uint8_t>& ok, int count,
                        Normalization n, std::vector<double>& out) {
  out.assign(raw.size(), 0.0);
  for (size_t i = 0; i < raw.size(); ++i) {
    if (ok[i]) out[i] = n == Normalization::Sum && count > 0 ? raw[i] / count : raw[i];
  }
}

}  // namespace

DwaParams DwaParams::classic() {
  // Algorithm 1 hands every evaluation the sub-goal (SPEC 5); the heading to the final goal is
  // the ablation classic-goal.
  DwaParams p;
  p.subgoal_heading = true;
  return p;
}

DwaParams DwaParams::classic_for(const DwaParams& other) {
  DwaParams p = classic();
  p.robot = other.robot;
  p.dt = other.dt;
  p.predict_time = other.predict_time;
  return p;
}

DwaParams DwaParams::improved() {
  DwaParams p;
  p.subgoal_heading = true;
  p.safety_penalty = true;
  p.penalty_to_path = true;
  p.dynamic_velocity_weight = true;
  p.safe_stop = true;
  p.mover_time_critic = true;
  p.evasion = true;
  p.mover_braking = true;
  p.evasion_manoeuvres = true;
  p.evasion_off_course = true;
  p.contingency = true;
  p.evasion_way_out = true;
  p.contingency_longest = true;
  p.goal_arrival = true;
  return p;
}

DwaParams DwaParams::paper() {
  DwaParams p = improved();
  p.robot.v_max = 0.3;
  p.robot.omega_max = 0.3;
  // [ours] A robot that turns at 0.3 rad/s needs 5 s to turn 90 degrees off a mover's line: a
  // shorter horizon cannot tell turning away from backing along it (chosen on the phase draws of
  // seeds 1-4: collisions 110 -> 22 of 1,200; held out: seed 11, README).
  p.predict_time = 5.0;
  // [ours] Waiting beside a mover's track: the dashes that brake and stand (chosen on the phase
  // draws of seeds 1-4: 4 hits -> 0 of 1,200, the robot caught in the 1 m between a track and a
  // wall; held out: seeds 9-12, README). Not in improved: on bench dynamic's fast robot among
  // crowds it drove into more movers (hard, seeds 3-8: 3 -> 7 of 600 worlds).
  p.evasion_sidestep = true;
  return p;
}

DwaPlanner::DwaPlanner(const ClearanceMap& map, const DwaParams& params) : params_(params) {
  params_.validate();
  critics_ = make_critics(params_);  // once: the switches do not change
  clearance_ = ClearanceEstimator(map);
  footprint_ = params_.robot.outline();
  if (!footprint_.is_disc()) {
    grid_ = map.grid();
    resolution_ = map.resolution();
    origin_ = map.origin();
    border_ = map.border_is_obstacle();
  }
  cell_radius_ = params_.obstacle_cell_radius < 0.0 ? 0.5 * map.resolution() : params_.obstacle_cell_radius;
  steps_ = params_.horizon_steps();
  const bool stand = params_.safe_stop || params_.mover_time_critic;
  stand_steps_ = stand ? int(std::lround(params_.stand_time / params_.dt)) : 0;
}

void DwaPlanner::update_map(const ClearanceMap& map, const std::vector<Cell>& changed) {
  clearance_.update(map, changed);
  if (!footprint_.is_disc()) grid_ = map.grid();
}

void DwaPlanner::read_costmap(const CostmapParams& costmap) {
  costmap.validate();
  costmap_ = costmap;
}

double DwaPlanner::polygon_static_gap(Pose2D pose) const {
  // The nearest cell centre is d from the robot's centre: the polygon is at least d - R from it
  // (R circumscribed) and at most d - r (r inscribed), so every cell that can be nearer than
  // that lies within d + R - r of the centre.
  const double d = clearance_({pose.x, pose.y});
  const double R = footprint_.circumscribed_radius(), lower = d - R - cell_radius_;
  if (lower >= kExactBand) return lower;
  thread_local std::vector<Point2D> placed;  // no allocation per pose
  footprint_.place(pose, placed);
  const double reach = d + R - footprint_.inscribed_radius() + 1e-9;
  double best = std::numeric_limits<double>::infinity();
  for_blocked_cells_near(
      grid_, resolution_, origin_, {pose.x, pose.y}, reach, border_, [&](int32_t x, int32_t y) {
        const Point2D c{origin_.x + (x + 0.5) * resolution_, origin_.y + (y + 0.5) * resolution_};
        if (std::hypot(c.x - pose.x, c.y - pose.y) > reach) return;
        best = std::min(best, polygon_point_distance(placed, c) - cell_radius_);
      });
  return std::min(best, d - footprint_.inscribed_radius() - cell_radius_);
}

std::vector<Pose2D> DwaPlanner::rollout(Pose2D start, Twist2D command) const {
  RolloutSetup s;
  s.start = start;
  s.dt = params_.dt;
  s.steps = steps_;
  s.robot_radius = params_.robot.radius;
  s.start_gap = s.start_static = ClearanceMap::kNoCap;  // poses only: nothing stops the loop
  std::vector<Pose2D> poses;
  poses.reserve(size_t(steps_));
  roll_out(
      s, command, [](Point2D) { return ClearanceMap::kNoCap; }, &poses);
  return poses;
}

RolloutSetup DwaPlanner::setup(const DwaInput& in, double d_near) const {
  RolloutSetup s;
  s.start = in.pose;
  s.velocity = in.velocity;
  s.dt = params_.dt;
  s.steps = steps_;
  s.robot_radius = params_.robot.radius;
  s.start_gap = d_near;
  s.start_static = static_gap(Point2D{in.pose.x, in.pose.y});
  for (const MovingObstacle& o : in.movers) {
    s.mover_speed = std::max(s.mover_speed, std::hypot(o.velocity.x, o.velocity.y));
  }
  s.movers = &in.movers;
  s.frozen_movers = params_.mover_braking;
  s.stand_steps = stand_steps_;
  s.brake = params_.robot.accel;  // the continuations brake as the robot can
  if (!footprint_.is_disc()) {
    s.footprint = &footprint_;
    s.start_static = static_gap(in.pose);
  }
  return s;
}

double DwaPlanner::exact_gap(const VelocityWindow& window, const RolloutSetup& s) const {
  // Every use of a window rollout's gaps saturates below this: the clearance term at its cap, the
  // penalty at d_safe, the braking constraints at v^2 / 2a and omega^2 / 2 alpha (a least gap
  // mixes two steps' gaps: exact_after's margin more).
  const RobotParams& R = params_.robot;
  const double v = window.top_speed(), w = window.top_turn();
  const double saturates =
      std::max({params_.clearance_cap, params_.d_safe, v * v / (2.0 * R.accel), w * w / (2.0 * R.alpha)});
  return saturates + exact_after(window, s);
}

double DwaPlanner::exact_after(const VelocityWindow& window, const RolloutSetup& s) const {
  // After the horizon a gap decides only the contact: whether it, or its bound between two
  // poses, reaches zero. Two steps' travel and a quarter metre to spare.
  const double v = window.top_speed(), w = window.top_turn();
  return 2.0 * (v + w * s.turn_reach() + s.mover_speed) * s.dt + 0.25;
}

std::vector<Rollout> DwaPlanner::judge(const VelocityWindow& window, const RolloutSetup& setup) const {
  const RobotParams& R = params_.robot;
  const double horizon = steps_ * params_.dt, stand = stand_steps_ * params_.dt;
  auto gap_of = [this](Pose2D p) { return static_gap(p); };
  std::vector<Rollout> out(size_t(window.size()));
  for (int i = 0; i < window.size(); ++i) {
    Rollout& r = out[size_t(i)];
    r = roll_out(setup, window.sample(i), gap_of);
    if (r.verdict != RolloutVerdict::Admissible) continue;
    // Va: it can stop within its least free distance.
    if (params_.braking_constraint && (std::abs(r.command.v) > std::sqrt(2.0 * r.least_gap * R.accel) ||
                                       std::abs(r.command.omega) > std::sqrt(2.0 * r.least_gap * R.alpha))) {
      r.verdict = RolloutVerdict::Braking;
    } else if (params_.mover_braking &&
               std::abs(r.command.v) > std::sqrt(2.0 * std::max(0.0, r.least_frozen) * R.accel)) {
      r.verdict = RolloutVerdict::Braking;
    } else if (params_.safe_stop && r.mover_contact <= horizon + stand) {
      r.verdict = RolloutVerdict::MoverAfterStop;
    }
  }
  return out;
}

void DwaPlanner::score(const DwaInput& in, const std::vector<Rollout>& rollouts, DwaResult& out) const {
  const DwaParams& P = params_;
  // What the path ahead allows: no more clearance is asked for than it keeps.
  const double path = in.path_clearance > 0.0 ? in.path_clearance : std::numeric_limits<double>::infinity();
  const CriticContext ctx{P,
                          in,
                          rollouts,
                          out.admissible,
                          out.d_near,
                          P.clearance_to_path ? std::min(P.clearance_cap, path) : P.clearance_cap,
                          P.penalty_to_path ? std::min(P.d_safe, path) : P.d_safe,
                          (steps_ + stand_steps_) * P.dt,
                          costmap_ ? &*costmap_ : nullptr,
                          cell_radius_ + footprint_.inscribed_radius()};
  const auto& critics = critics_;
  out.critics.clear();
  for (const auto& c : critics) {
    CriticScores cs{c->name(), c->weight(ctx), std::vector<double>(rollouts.size(), 0.0), {}};
    c->score(ctx, cs.raw);
    out.critics.push_back(std::move(cs));
  }
  for (size_t k = 0; k < critics.size(); ++k) {
    CriticScores& cs = out.critics[k];
    const char* basis = critics[k]->basis();
    if (basis && std::string(basis) == "count") {
      normalize_by_count(cs.raw, out.admissible, out.admissible_count, P.normalization, cs.normalized);
      continue;
    }
    const CriticScores* by = &cs;
    for (const CriticScores& o : out.critics) {
      if (basis && o.name == basis) by = &o;
    }
    normalize(cs.raw, by->raw, out.admissible, P.normalization, cs.normalized);
  }
  out.lambda = VelocityCritic::lambda(P, out.d_near);
}

namespace {

// [m] How deep `end` lies in the course of a mover heading for it: the most, over the movers
// with `end` ahead of them (within kCourseTime at their speed), of the sweep's half-width
// (outline, robot and 0.2 m) less its distance from the mover's line; 0 when out of every course.
double course_depth(Pose2D end, const std::vector<MovingObstacle>& movers, double robot_radius) {
  constexpr double kCourseTime = 30.0, kMargin = 0.2;  // [s], [m]
  double depth = 0.0;
  for (const MovingObstacle& o : movers) {
    const double speed = std::hypot(o.velocity.x, o.velocity.y);
    if (!(speed > 0.02)) continue;
    const double ux = o.velocity.x / speed, uy = o.velocity.y / speed;
    const double rx = end.x - o.position.x, ry = end.y - o.position.y;
    const double along = rx * ux + ry * uy;
    if (along <= 0.0 || along > speed * kCourseTime) continue;
    const double sweep = o.reach() + robot_radius + kMargin;
    depth = std::max(depth, sweep - std::abs(rx * uy - ry * ux));
  }
  return depth;
}

// The evasion's order: the later contact; at the same contact (none within the horizon, often),
// with evasion_off_course (`off_course`) one that keeps kNarrow from the movers, then the end out
// of the oncoming movers' courses (a robot backing away from a faster mover on its line is caught
// after the horizon; one that turns off the line is not); then the wider escape, then the faster.
// `depth` is course_depth's.
bool escapes_better(const Rollout& r, double r_depth, const Rollout& b, double b_depth, bool off_course) {
  constexpr double kNarrow = 0.25;  // [m] an escape this narrow is no way out of a course
  if (r.mover_contact > b.mover_contact + 1e-9) return true;
  if (r.mover_contact < b.mover_contact - 1e-9) return false;
  if (off_course) {
    const bool r_wide = r.least_escape >= kNarrow, b_wide = b.least_escape >= kNarrow;
    if (r_wide != b_wide) return r_wide;
    if (r_depth < b_depth - 0.05) return true;
    if (r_depth > b_depth + 0.05) return false;
  }
  if (r.least_escape > b.least_escape + 1e-6) return true;
  if (r.least_escape < b.least_escape - 1e-6) return false;
  return std::abs(r.command.v) > std::abs(b.command.v);
}

// The escape escapes_better puts first among those not ruled out (-1: none); `depth` is
// course_depth's for each.
int first_escape(const std::vector<Rollout>& rollouts, const std::vector<double>& depth,
                 const std::vector<char>& ruled_out, bool off_course) {
  int best = -1;
  for (int i = 0; i < int(rollouts.size()); ++i) {
    if (ruled_out[size_t(i)]) continue;
    const size_t b = size_t(best);
    if (best < 0 || escapes_better(rollouts[size_t(i)], depth[size_t(i)], rollouts[b], depth[b], off_course))
      best = i;
  }
  return best;
}

}  // namespace

bool DwaPlanner::evade(const DwaInput& in, const RolloutSetup& setup, DwaResult& out) const {
  // Every rollout meets a predicted mover (or stops in one's way): drive the one that meets
  // them last, backing off too, among those that keep clear of the map and can stop before it.
  bool movers = false;
  for (const RolloutVerdict v : out.verdict) {
    movers = movers || v == RolloutVerdict::CollisionMover || v == RolloutVerdict::MoverAfterStop;
  }
  if (!params_.evasion || !movers) return false;
  const RobotParams& R = params_.robot;
  const double reverse = params_.evasion_reverse_speed();
  const VelocityWindow window = dynamic_window(params_, in.velocity, in.v_limit, std::min(R.v_min, -reverse));
  std::vector<Rollout> rollouts = judge(window, setup);
  if (params_.evasion_manoeuvres) {
    for (Rollout& r : escape_rollouts(setup)) rollouts.push_back(std::move(r));
  }
  const bool off_course = params_.evasion_off_course;
  std::vector<char> ruled_out(rollouts.size(), 0);
  std::vector<double> depth(rollouts.size(), 0.0);
  for (size_t i = 0; i < rollouts.size(); ++i) {
    const Rollout& r = rollouts[i];
    // A constant command must be able to stop before the map; a manoeuvre that brakes to a stop
    // by itself (evasion_sidestep) was judged the whole way.
    const bool stops = params_.evasion_sidestep && r.stops;
    ruled_out[i] = r.verdict == RolloutVerdict::CollisionStatic || !(r.least_static > 0.0) ||
                   (!stops && std::abs(r.command.v) > std::sqrt(2.0 * r.least_static * R.accel));
    if (off_course && !ruled_out[i]) depth[i] = course_depth(r.end, in.movers, setup.robot_radius);
  }
  int best = first_escape(rollouts, depth, ruled_out, off_course);
  if (best < 0) return false;
  if (params_.contingency && params_.evasion_way_out) {
    best = escape_keeping_way_out(in, setup, rollouts, depth, std::move(ruled_out), best);
  }
  out.status = DwaResult::Status::Evasive;
  out.command = rollouts[size_t(best)].command;
  return true;
}

int DwaPlanner::escape_keeping_way_out(const DwaInput& in, const RolloutSetup& setup,
                                       const std::vector<Rollout>& rollouts, const std::vector<double>& depth,
                                       std::vector<char> ruled_out, int best) const {
  const std::vector<TurnHypothesis> turns = hypotheses(in);
  if (turns.empty()) return best;
  const double contact = rollouts[size_t(best)].mover_contact;
  const double full = way_out_horizon();
  int longest = best;  // with no way out: the escape whose own escape lasts longest
  double longest_time = -1.0;
  for (int k = 0; k < params_.contingency_candidates; ++k) {
    const int i = first_escape(rollouts, depth, ruled_out, params_.evasion_off_course);
    if (i < 0 || rollouts[size_t(i)].mover_contact < contact - 1e-9) break;  // an earlier contact
    const double t = way_out_time(setup, rollouts[size_t(i)].command, turns, longest_time);
    if (t >= full - 1e-9) return i;
    if (t > longest_time) {
      longest_time = t;
      longest = i;
    }
    ruled_out[size_t(i)] = 1;
  }
  return params_.contingency_longest ? longest : best;
}

void DwaInput::validate() const {
  auto finite = [](std::initializer_list<double> v) {
    for (const double x : v) {
      if (!std::isfinite(x)) return false;
    }
    return true;
  };
  auto refuse = [](const std::string& what) { throw std::invalid_argument("DWA input: " + what); };
  if (!finite({pose.x, pose.y, pose.yaw})) refuse("the pose is not finite");
  if (!finite({velocity.v, velocity.omega})) refuse("the velocity is not finite");
  if (!finite({goal.x, goal.y, subgoal.x, subgoal.y})) refuse("the goal or sub-goal is not finite");
  if (!(v_limit >= 0.0)) refuse("v_limit must be >= 0 (+inf: none)");
  if (!(goal_tolerance >= 0.0) || !std::isfinite(goal_tolerance))
    refuse("goal_tolerance must be finite and >= 0");
  for (size_t i = 0; i < movers.size(); ++i) {
    const MovingObstacle& o = movers[i];
    const std::string name = "mover " + std::to_string(i);
    if (!finite({o.position.x, o.position.y, o.velocity.x, o.velocity.y})) {
      refuse(name + ": position or velocity not finite");
    }
    const bool sized =
        o.box ? o.half_extent.x > 0.0 && o.half_extent.y > 0.0 && finite({o.half_extent.x, o.half_extent.y})
              : o.radius > 0.0 && std::isfinite(o.radius);
    if (!sized) refuse(name + ": its size must be finite and > 0");
  }
}

DwaResult DwaPlanner::plan(const DwaInput& in) {
  in.validate();
  const DwaParams& P = params_;
  const RobotParams& R = P.robot;
  DwaResult out;
  // Free distance now, for lambda and the bound between the rollouts' first poses.
  const Point2D here{in.pose.x, in.pose.y};
  RolloutSetup s = setup(in, 0.0);
  tabulate_centres(s, steps_ + stand_steps_, centres_);
  out.d_near = std::min(static_gap(in.pose), movers_gap(s, here.x, here.y, in.pose.yaw, 0.0));
  s.start_gap = out.d_near;
  const VelocityWindow window = dynamic_window(P, in.velocity, in.v_limit, R.v_min);
  // The window's rollouts measure only the movers that can come near enough to matter, and
  // after the horizon only the contact (the evasion and the way out below measure all of it).
  RolloutSetup near = s;
  cull_movers(near, window.top_speed(), exact_gap(window, s), exact_after(window, s), nearby_);
  near.escape_gaps = false;
  const std::vector<Rollout> rollouts = judge(window, near);
  const size_t n = rollouts.size();
  out.samples.resize(n);
  out.admissible.assign(n, 0);
  out.verdict.resize(n);
  out.min_gap.resize(n);
  out.mover_contact.resize(n);
  out.score.assign(n, -std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < n; ++i) {
    out.samples[i] = rollouts[i].command;
    out.verdict[i] = rollouts[i].verdict;
    out.admissible[i] = rollouts[i].verdict == RolloutVerdict::Admissible;
    out.min_gap[i] = rollouts[i].least_gap;
    out.mover_contact[i] = rollouts[i].mover_contact;
    out.admissible_count += out.admissible[i];
  }
  score(in, rollouts, out);
  // Forward: faster than a thousandth of v_res (v samples are lo + i v_res, so "zero" may be a
  // rounding error either side of it).
  const double moving = 1e-3 * P.v_res;
  bool any_forward = false;
  for (size_t i = 0; i < n && in.require_motion; ++i) {
    any_forward = any_forward || (out.admissible[i] && out.samples[i].v > moving);
  }
  for (size_t i = 0; i < n; ++i) {
    if (!out.admissible[i]) continue;
    if (any_forward && out.samples[i].v <= moving) continue;
    double g = 0.0;
    for (const CriticScores& c : out.critics) g += c.weight * c.normalized[i];
    out.score[i] = g;
    if (out.best < 0 || g > out.score[size_t(out.best)]) out.best = int(i);
  }
  if (out.best >= 0 && P.contingency) keep_way_out(in, s, out);
  if (out.best >= 0) {
    out.status = DwaResult::Status::Ok;
    out.command = out.samples[size_t(out.best)];
  } else if (!evade(in, s, out)) {
    // No admissible velocity: brake as hard as the limits allow, on the same arc (the curvature
    // the last cycle chose and checked), turning in place slows down on its own.
    out.status = DwaResult::Status::NoAdmissible;
    const double v = in.velocity.v, w = in.velocity.omega;
    out.command.v = v > 0.0 ? std::max(0.0, v - R.accel * P.dt) : std::min(0.0, v + R.accel * P.dt);
    if (std::abs(v) > 1e-9) {
      out.command.omega = w * out.command.v / v;
    } else {
      out.command.omega = w > 0.0 ? std::max(0.0, w - R.alpha * P.dt) : std::min(0.0, w + R.alpha * P.dt);
    }
  }
  return out;
}

const char* to_string(RolloutVerdict v) {
  switch (v) {
    case RolloutVerdict::Admissible:
      return "admissible";
    case RolloutVerdict::CollisionStatic:
      return "collision_static";
    case RolloutVerdict::CollisionMover:
      return "collision_mover";
    case RolloutVerdict::Braking:
      return "braking";
    case RolloutVerdict::MoverAfterStop:
      return "mover_after_stop";
  }
  return "";
}

}  // namespace gridnav::control
