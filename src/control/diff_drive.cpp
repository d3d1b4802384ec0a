#include "gridnav/control/diff_drive.hpp"

#include <cmath>
#include <limits>
#include <numbers>

namespace gridnav::control {

double turning_radius(Twist2D t) {
  if (t.omega == 0.0) {
    return t.v >= 0.0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  }
  return t.v / t.omega;
}

Pose2D step_pose(Pose2D p, Twist2D t, double dt) {
  p.yaw += t.omega * dt;
  p.x += t.v * dt * std::cos(p.yaw);
  p.y += t.v * dt * std::sin(p.yaw);
  return p;
}

Pose2D arc_pose(Pose2D p, Twist2D t, double time) {
  const double dtheta = t.omega * time;
  if (std::abs(dtheta) < 1e-9) {  // straight (second-order term for tiny turns)
    const double mid = p.yaw + dtheta / 2.0;
    return {p.x + t.v * time * std::cos(mid), p.y + t.v * time * std::sin(mid), p.yaw + dtheta};
  }
  const double r = t.v / t.omega;
  return {p.x + r * (std::sin(p.yaw + dtheta) - std::sin(p.yaw)),
          p.y - r * (std::cos(p.yaw + dtheta) - std::cos(p.yaw)), p.yaw + dtheta};
}

double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

}  // namespace gridnav::control
