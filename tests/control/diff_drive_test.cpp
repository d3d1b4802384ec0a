#include "gridnav/control/diff_drive.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace gridnav::control {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(DiffDrive, WheelSpeedsRoundTrip) {
  const double L = 0.5;
  const Twist2D t{0.8, 0.4};
  const WheelSpeeds w = to_wheels(t, L);
  EXPECT_NEAR(w.left, 0.7, 1e-12);
  EXPECT_NEAR(w.right, 0.9, 1e-12);
  const Twist2D back = from_wheels(w, L);
  EXPECT_NEAR(back.v, t.v, 1e-12);
  EXPECT_NEAR(back.omega, t.omega, 1e-12);
  EXPECT_NEAR(turning_radius(t), 2.0, 1e-12);
  EXPECT_TRUE(std::isinf(turning_radius({1.0, 0.0})));  // equal wheels: a straight line
}

TEST(DiffDrive, ArcIsAQuarterCircle) {
  // v = 1, omega = pi/2 for 1 s from the origin facing +x: a quarter circle of radius 2/pi.
  const Pose2D p = arc_pose({0, 0, 0}, {1.0, kPi / 2}, 1.0);
  const double r = 2.0 / kPi;
  EXPECT_NEAR(p.x, r, 1e-12);
  EXPECT_NEAR(p.y, r, 1e-12);
  EXPECT_NEAR(p.yaw, kPi / 2, 1e-12);
  const Pose2D straight = arc_pose({1, 2, kPi / 4}, {2.0, 0.0}, 1.5);
  EXPECT_NEAR(straight.x, 1 + 3 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(straight.y, 2 + 3 / std::sqrt(2.0), 1e-12);
}

TEST(DiffDrive, DiscreteStepsConvergeToTheArc) {
  // The SPEC's Euler model approaches the closed-form arc as dt shrinks, at first order.
  const Pose2D start{1.0, -2.0, 0.3};
  const Twist2D t{0.7, -0.9};
  const Pose2D exact = arc_pose(start, t, 3.0);
  double previous_error = 1e9;
  for (const double dt : {0.1, 0.01, 0.001}) {
    Pose2D p = start;
    for (int k = 0; k < int(std::lround(3.0 / dt)); ++k) p = step_pose(p, t, dt);
    const double err = std::hypot(p.x - exact.x, p.y - exact.y);
    EXPECT_LT(err, 0.7 * dt * 3.0);  // O(dt) with the turn's constant
    EXPECT_LT(err, previous_error / 5.0);
    previous_error = err;
    EXPECT_NEAR(p.yaw, exact.yaw, 1e-9);
  }
}

TEST(DiffDrive, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(0.5 - 4 * kPi), 0.5, 1e-12);
}

}  // namespace
}  // namespace gridnav::control
