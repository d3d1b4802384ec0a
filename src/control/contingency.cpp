#include "gridnav/control/contingency.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>

#include "gridnav/control/dwa.hpp"

namespace gridnav::control {
namespace {

constexpr double kMinSpeed = 0.05;  // [m/s] a slower mover turning cannot surprise the robot

Point2D rotated(Point2D v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

double toward(double from, double to, double step) {
  return from < to ? std::min(to, from + step) : std::max(to, from - step);
}

// Every (v, omega) of the two lists, each pair once, v major: the targets of the escapes.
std::vector<Twist2D> distinct_targets(std::initializer_list<double> vs, std::initializer_list<double> ws) {
  std::vector<Twist2D> out;
  for (const double v : vs) {
    for (const double w : ws) {
      const bool seen =
          std::any_of(out.begin(), out.end(), [&](Twist2D t) { return t.v == v && t.omega == w; });
      if (!seen) out.push_back({v, w});
    }
  }
  return out;
}

// [steps] the contingency's reaction (the command driven) and its escape's horizon.
int reaction_steps(const DwaParams& p) { return int(std::lround(p.contingency_reaction / p.dt)); }
int escape_steps(const DwaParams& p) { return std::max(1, int(std::lround(p.contingency_time / p.dt))); }

}  // namespace

std::vector<TurnHypothesis> turn_hypotheses(const std::vector<MovingObstacle>& movers, Point2D robot,
                                            double robot_radius, double robot_speed, double time) {
  std::vector<TurnHypothesis> out;
  for (size_t i = 0; i < movers.size(); ++i) {
    const MovingObstacle& o = movers[i];
    const double speed = std::hypot(o.velocity.x, o.velocity.y);
    if (o.future || !(speed > kMinSpeed)) continue;
    const double apart =
        std::hypot(o.position.x - robot.x, o.position.y - robot.y) - o.reach() - robot_radius;
    if (apart > (speed + robot_speed) * time) continue;
    for (const double angle : {M_PI, 0.5 * M_PI, -0.5 * M_PI}) {
      TurnHypothesis h{int(i), o};
      h.obstacle.velocity = rotated(o.velocity, angle);
      out.push_back(std::move(h));
    }
  }
  return out;
}

std::vector<Twist2D> escape_targets(const RobotParams& robot, double v_now) {
  return distinct_targets({v_now, 0.0, robot.v_min, robot.v_max}, {0.0, robot.omega_max, -robot.omega_max});
}

void escape_step(Pose2D& pose, Twist2D& speed, Twist2D target, const RobotParams& robot, double dt) {
  speed.v = toward(speed.v, target.v, robot.accel * dt);
  speed.omega = toward(speed.omega, target.omega, robot.alpha * dt);
  pose = step_pose(pose, speed, dt);
}

// The planner's side: the contingency's check and the evasion's manoeuvres.

double DwaPlanner::way_out_time(const RolloutSetup& s, Twist2D u,
                                const std::vector<TurnHypothesis>& hypotheses, double beat) const {
  const RobotParams& R = params_.robot;
  const double dt = params_.dt;
  const int reaction = reaction_steps(params_);
  const int horizon = escape_steps(params_);
  // The command's first poses, until the robot reacts.
  std::vector<Pose2D> first{s.start};
  for (int k = 1; k <= reaction; ++k) first.push_back(step_pose(first.back(), u, dt));
  const std::vector<Twist2D> escapes = escape_targets(R, u.v);
  RolloutSetup one = s;
  std::vector<MovingObstacle> single(1);
  one.movers = &single;
  one.centres = nullptr;  // the hypotheses' own centres
  // Between samples the gap cannot close by more than both speeds (a polygon's corners turning
  // too) times a step.
  const double robot_speed = std::max(std::abs(R.v_min), R.v_max) + R.omega_max * s.turn_reach();
  // [steps] the least, over the hypotheses, of the steps the command and its best escape keep clear
  int worst = reaction + horizon;
  for (size_t n = 0; n < hypotheses.size() && worst * dt > beat; ++n) {
    single[0] = hypotheses[n].obstacle;
    const double speed = std::hypot(single[0].velocity.x, single[0].velocity.y);
    const double margin = 0.5 * (robot_speed + speed) * dt;
    auto clear = [&](Pose2D p, int k) { return movers_gap(one, p.x, p.y, p.yaw, k * dt) > margin; };
    int k = 1;
    while (k <= reaction && clear(first[size_t(k)], k)) ++k;
    int best = k - 1;  // [steps] clear: the reaction's, then the best escape's
    for (size_t e = 0; k > reaction && e < escapes.size() && best < reaction + horizon; ++e) {
      Pose2D p = first.back();
      Twist2D v = u;
      int j = 1;
      for (; j <= horizon; ++j) {
        escape_step(p, v, escapes[e], R, dt);
        if (!(static_gap(p) > 0.0) || !clear(p, reaction + j)) break;
      }
      best = std::max(best, reaction + j - 1);
    }
    worst = std::min(worst, best);
  }
  return worst * dt;
}

Rollout DwaPlanner::escape_rollout(const RolloutSetup& s, Twist2D target, int hold) const {
  const RobotParams& R = params_.robot;
  const double dt = params_.dt;
  Rollout r;
  Pose2D p = s.start;
  Twist2D speed = s.velocity;
  double previous = s.start_gap;
  for (int j = 1; j <= steps_ + stand_steps_; ++j) {
    escape_step(p, speed, hold >= 0 && j > hold ? Twist2D{0.0, 0.0} : target, R, dt);
    if (j == 1) r.command = speed;
    const double gs = static_gap(p);
    r.least_static = std::min(r.least_static, gs);
    if (gs <= 0.0) {
      r.verdict = RolloutVerdict::CollisionStatic;
      break;
    }
    const double gm = movers_gap_step(s, p.x, p.y, p.yaw, j);
    r.least_escape = std::min(r.least_escape, gm);
    const double travel = (std::abs(speed.v) + std::abs(speed.omega) * s.turn_reach() + s.mover_speed) * dt;
    if (gm <= 0.0 || (previous + gm - travel) / 2.0 <= 0.0) {
      r.mover_contact = j * dt;
      r.verdict = RolloutVerdict::CollisionMover;
      break;
    }
    previous = gm;
  }
  r.end = p;
  r.least_gap = std::min(r.least_static, r.least_escape);
  r.stops = r.verdict != RolloutVerdict::CollisionStatic && speed.v == 0.0;
  return r;
}

std::vector<Rollout> DwaPlanner::escape_rollouts(const RolloutSetup& s) const {
  const RobotParams& R = params_.robot;
  std::vector<Rollout> out;
  const double w = R.omega_max;
  for (const Twist2D target :
       distinct_targets({std::min(R.v_min, -params_.evasion_reverse_speed()), 0.0, s.velocity.v, R.v_max},
                        {-w, -0.5 * w, 0.0, 0.5 * w, w})) {
    out.push_back(escape_rollout(s, target));
  }
  if (!params_.evasion_sidestep) return out;
  // Dash, then brake and stand: towards full speed ahead or reversing, straight or turning.
  for (const Twist2D target : distinct_targets({-params_.evasion_reverse_speed(), R.v_max}, {-w, 0.0, w})) {
    for (const double seconds : {1.0, 2.0, 3.0}) {
      out.push_back(escape_rollout(s, target, int(std::lround(seconds / params_.dt))));
    }
  }
  return out;
}

double DwaPlanner::way_out_horizon() const {
  return (reaction_steps(params_) + escape_steps(params_)) * params_.dt;
}

std::vector<TurnHypothesis> DwaPlanner::hypotheses(const DwaInput& in) const {
  const RobotParams& R = params_.robot;
  const double reach = params_.contingency_reaction + params_.contingency_time;
  return turn_hypotheses(in.movers, {in.pose.x, in.pose.y}, R.bounding_radius(), R.v_max, reach);
}

void DwaPlanner::keep_way_out(const DwaInput& in, const RolloutSetup& s, DwaResult& out) const {
  const std::vector<TurnHypothesis> turns = hypotheses(in);
  if (turns.empty()) return;
  std::vector<int> order;
  for (int i = 0; i < int(out.score.size()); ++i) {
    if (std::isfinite(out.score[size_t(i)])) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return out.score[size_t(a)] > out.score[size_t(b)]; });
  const size_t tries = std::min(order.size(), size_t(params_.contingency_candidates));
  const double full = way_out_horizon();
  int longest = out.best;  // with no way out: the command whose escape lasts longest
  double longest_time = -1.0;
  for (size_t k = 0; k < tries; ++k) {
    const double t = way_out_time(s, out.samples[size_t(order[k])], turns, longest_time);
    if (t >= full - 1e-9) {
      out.best = order[k];
      return;
    }
    if (t > longest_time) {
      longest_time = t;
      longest = order[k];
    }
  }
  out.way_out = false;  // none of the best keeps one
  if (params_.contingency_longest) out.best = longest;
}

}  // namespace gridnav::control
