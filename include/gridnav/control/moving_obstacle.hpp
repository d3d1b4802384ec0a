#pragma once
// A moving obstacle as the robot predicts it, and the free distance to it.
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "gridnav/core/types.hpp"

namespace gridnav::control {

/// A moving obstacle as the robot perceives it: a disc, or an axis-aligned box, moving at a
/// constant velocity over the rollout or along a forecast.
struct MovingObstacle {
  Point2D position;     // [m] centre
  Point2D velocity;     // [m/s]
  double radius = 0.5;  // [m] disc radius (when !box)
  bool box = false;
  Point2D half_extent{0.5, 0.5};  // [m] box half sizes (when box)
  /// Optional predicted centres at times k * future_dt from now; past its end, constant velocity.
  std::shared_ptr<const std::vector<Point2D>> future = nullptr;
  double future_dt = 0.1;
  /// An obstacle of this outline, at rest at the origin.
  static MovingObstacle outline(double radius, bool box, Point2D half_extent) {
    MovingObstacle o;
    o.radius = radius;
    o.box = box;
    o.half_extent = half_extent;
    return o;
  }
  /// [m] the radius of the circle round its outline (a box's half diagonal).
  double reach() const { return box ? std::hypot(half_extent.x, half_extent.y) : radius; }
  /// [m] its centre t seconds from now: the forecast, else constant velocity.
  Point2D centre_at(double t) const {
    if (future && !future->empty()) {
      const double k = t / future_dt;
      const size_t n = future->size();
      if (k < double(n - 1)) {
        const size_t i = size_t(k);
        const double f = k - double(i);
        const Point2D a = (*future)[i], b = (*future)[i + 1];
        return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
      }
      const Point2D e = future->back();
      const double r = t - double(n - 1) * future_dt;
      return {e.x + velocity.x * r, e.y + velocity.y * r};
    }
    return {position.x + velocity.x * t, position.y + velocity.y * t};
  }
};

/// Free distance [m] between a robot disc of radius r at p and the obstacle's outline centred at
/// `centre` (where it is at some time, or a place on its lane); inside a box: minus the
/// penetration. Inline: the rollouts ask it for every mover at every step.
inline double shape_gap(const MovingObstacle& o, Point2D centre, Point2D p, double robot_radius) {
  const double dx = p.x - centre.x, dy = p.y - centre.y;
  if (!o.box) return std::sqrt(dx * dx + dy * dy) - o.radius - robot_radius;
  const double ex = std::abs(dx) - o.half_extent.x, ey = std::abs(dy) - o.half_extent.y;
  if (ex <= 0.0 && ey <= 0.0) return std::max(ex, ey) - robot_radius;  // inside: penetration
  const double ox = std::max(ex, 0.0), oy = std::max(ey, 0.0);
  return std::sqrt(ox * ox + oy * oy) - robot_radius;
}
/// The same with the obstacle where it is predicted at time t.
inline double gap(const MovingObstacle& o, Point2D p, double t, double robot_radius) {
  return shape_gap(o, o.centre_at(t), p, robot_radius);
}

}  // namespace gridnav::control
