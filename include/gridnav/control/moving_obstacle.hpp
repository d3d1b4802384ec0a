#pragma once
// A moving obstacle as the robot predicts it, and the free distance to it.
#include "gridnav/core/types.hpp"

namespace gridnav::control {

/// A moving obstacle as the robot perceives it: a disc, or an axis-aligned box, with a constant
/// velocity over the rollout.
struct MovingObstacle {
  Point2D position;     // [m] centre
  Point2D velocity;     // [m/s]
  double radius = 0.5;  // [m] disc radius (when !box)
  bool box = false;
  Point2D half_extent{0.5, 0.5};  // [m] box half sizes (when box)
};

/// Free distance [m] between a robot disc of radius r at p and the obstacle at time t.
double gap(const MovingObstacle& o, Point2D p, double t, double robot_radius);
/// The same with the obstacle's outline centred at `centre` (a place on its lane, say).
double shape_gap(const MovingObstacle& o, Point2D centre, Point2D p, double robot_radius);

}  // namespace gridnav::control
