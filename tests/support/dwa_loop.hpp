#pragma once
// The minimal closed loop of the DWA tests: one robot on a static map, no global planner.
#include <cmath>
#include <vector>

#include "gridnav/control/dwa.hpp"

namespace gridnav::test {

struct LoopResult {
  bool reached = false;
  bool collided = false;
  int steps = 0;
  int no_admissible = 0;     // cycles without an admissible velocity
  double least_gap = 1e300;  // [m] exact, over the whole run
  std::vector<Pose2D> trajectory;
  double final_distance = 0.0;  // [m] to the goal
};

/// Drives from `start` towards `goal` (also the sub-goal) with DWA; the robot moves on exact arcs
/// and its clearance is checked exactly (ClearanceMap::clearance) after every step.
inline LoopResult drive(control::DwaPlanner& dwa, const ClearanceMap& map, Pose2D start, Point2D goal,
                        double tolerance, int max_steps, double cell_radius) {
  LoopResult out;
  Pose2D pose = start;
  control::Twist2D velocity;
  const double dt = dwa.params().dt, radius = dwa.params().robot.radius;
  out.trajectory.push_back(pose);
  for (; out.steps < max_steps; ++out.steps) {
    if (std::hypot(goal.x - pose.x, goal.y - pose.y) <= tolerance) {
      out.reached = true;
      break;
    }
    const control::DwaResult r = dwa.plan({pose, velocity, goal, goal, {}});
    out.no_admissible += r.status != control::DwaResult::Status::Ok;
    velocity = r.command;
    pose = control::arc_pose(pose, velocity, dt);
    out.trajectory.push_back(pose);
    const double g = map.clearance({pose.x, pose.y}) - cell_radius - radius;
    out.least_gap = std::min(out.least_gap, g);
    if (g <= 0.0) {
      out.collided = true;
      break;
    }
  }
  out.final_distance = std::hypot(goal.x - pose.x, goal.y - pose.y);
  return out;
}

}  // namespace gridnav::test
