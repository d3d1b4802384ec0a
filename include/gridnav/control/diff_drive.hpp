#pragma once
// Differential-drive kinematics (SPEC section 4).
#include "gridnav/core/types.hpp"

namespace gridnav::control {

/// A velocity command; converts one-to-one to geometry_msgs/Twist (linear.x, angular.z).
struct Twist2D {
  double v = 0.0;      // [m/s]
  double omega = 0.0;  // [rad/s], counter-clockwise
};

struct WheelSpeeds {
  double left = 0.0;   // [m/s]
  double right = 0.0;  // [m/s]
};

/// v = (v_r + v_l) / 2, omega = (v_r - v_l) / L.
inline Twist2D from_wheels(WheelSpeeds w, double wheel_base) {
  return {(w.right + w.left) / 2.0, (w.right - w.left) / wheel_base};
}
inline WheelSpeeds to_wheels(Twist2D t, double wheel_base) {
  return {t.v - t.omega * wheel_base / 2.0, t.v + t.omega * wheel_base / 2.0};
}
/// R = v / omega [m]; +-infinity when driving straight.
double turning_radius(Twist2D t);

/// One step of the SPEC's discrete model: theta += omega dt; x += v dt cos(theta);
/// y += v dt sin(theta). This is what DWA rollouts use.
Pose2D step_pose(Pose2D p, Twist2D t, double dt);
/// The exact motion over time t with constant (v, omega): an arc of radius v / omega (a straight
/// line when omega = 0). The simulator integrates with it.
Pose2D arc_pose(Pose2D p, Twist2D t, double time);

/// Wraps an angle to (-pi, pi].
double wrap_angle(double a);

}  // namespace gridnav::control
