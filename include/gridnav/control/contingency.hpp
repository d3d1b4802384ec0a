#pragma once
// [ours] Contingency against a mover's unseen turn. A mover the robot has no history for is
// forecast at constant velocity, and that forecast is wrong the moment it turns at a waypoint
// the robot has not seen it use: each of the 15 collisions of `bench dynamic --seed 3` hard came
// within 2.2 s of such a turn before this was built (README). A careful driver keeps a way out should the
// mover ahead turn back or aside now: the command chosen must leave the robot, after its reaction time, one
// escape (a braking, turning, reversing or accelerating manoeuvre within its limits) that keeps clear of the
// turned mover and the map for the contingency horizon.
#include <vector>

#include "gridnav/control/diff_drive.hpp"
#include "gridnav/control/moving_obstacle.hpp"

namespace gridnav::control {

struct RobotParams;

/// What a mover might do now that its forecast does not foresee: turn back, or turn a quarter
/// either way, at its speed (at constant velocity from where it is now).
struct TurnHypothesis {
  int mover = -1;  // index into the movers it was made from
  MovingObstacle obstacle;
};

/// The hypotheses for the movers forecast at constant velocity (no replayed `future`), faster
/// than 0.05 m/s, that could come within contact of a robot at `robot` within `time` seconds
/// (both at full speed: robot_speed and the mover's).
std::vector<TurnHypothesis> turn_hypotheses(const std::vector<MovingObstacle>& movers, Point2D robot,
                                            double robot_radius, double robot_speed, double time);

/// The escapes tried from the reaction pose: every target (v, omega) with v in {v_min, 0, the
/// speed then, v_max} and omega in {-omega_max, 0, omega_max}, reached within the robot's
/// accelerations.
std::vector<Twist2D> escape_targets(const RobotParams& robot, double v_now);

/// One step of an escape: the speeds move towards `target` by at most accel dt and alpha dt,
/// then the pose moves by the SPEC's discrete model.
void escape_step(Pose2D& pose, Twist2D& speed, Twist2D target, const RobotParams& robot, double dt);

}  // namespace gridnav::control
