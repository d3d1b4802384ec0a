#include <algorithm>
#include <cmath>
#include <numbers>

#include "gridnav/control/critics.hpp"
#include "gridnav/control/dwa.hpp"
#include "gridnav/control/rollout.hpp"

namespace gridnav::control {
namespace {
// A rollout arrives when it passes within this share of the goal tolerance: the robot drives
// the chosen command one cycle only, and with the whole tolerance each cycle's choice could
// graze its edge a little further out until none arrived (traced: a robot orbiting the goal of
// complex_dynamic 0.5 m off, with a tolerance of 0.5 m).
constexpr double kArrivalShare = 0.5;
}  // namespace

double HeadingCritic::weight(const CriticContext& c) const { return c.params.heading_weight; }

void HeadingCritic::score(const CriticContext& c, std::vector<double>& raw) const {
  const Point2D target = c.params.subgoal_heading ? c.input.subgoal : c.input.goal;
  const DwaParams& P = c.params;
  const int steps = P.horizon_steps();
  const double tolerance = c.input.goal_tolerance, horizon = steps * P.dt;
  const Pose2D& at = c.input.pose;
  // Arrival: the goal within the reach of the fastest rollout.
  const bool arrival = P.goal_arrival && tolerance > 0.0 &&
                       std::hypot(c.input.goal.x - at.x, c.input.goal.y - at.y) <=
                           std::max(std::abs(P.robot.v_min), P.robot.v_max) * horizon + tolerance;
  for (size_t i = 0; i < raw.size(); ++i) {
    if (!c.admissible[i]) continue;
    const Rollout& r = c.rollouts[i];
    if (arrival && nearest_approach(at, r.command, P.dt, steps, c.input.goal) <= kArrivalShare * tolerance) {
      raw[i] = std::numbers::pi;
      continue;
    }
    const Pose2D& e = r.end;
    const double to_target = std::atan2(target.y - e.y, target.x - e.x);
    raw[i] = std::numbers::pi - std::abs(wrap_angle(to_target - e.yaw));
  }
}

}  // namespace gridnav::control
