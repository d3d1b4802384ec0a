#pragma once
// A robot's outline: a disc, or a simple polygon about the robot's centre (nav2's
// `footprint: [[x, y], ...]`, in the robot frame: x forward, y left), and the free distance from
// it, placed at a pose, to a point, a disc and an axis-aligned box.
#include <string>
#include <vector>

#include "gridnav/core/types.hpp"

namespace gridnav {

class Footprint {
 public:
  static constexpr size_t kMaxVertices = 256;

  /// A disc of radius r (> 0, finite; std::invalid_argument otherwise).
  static Footprint disc(double r);
  /// A polygon: at least 3 finite vertices (at most kMaxVertices), no two edges crossing or
  /// touching but neighbours at their shared vertex, non-zero area, the robot's centre (0, 0)
  /// strictly inside. Either orientation; kept counter-clockwise. std::invalid_argument naming
  /// what is wrong (the vertex or the edges) otherwise.
  static Footprint polygon(std::vector<Point2D> vertices);

  bool is_disc() const { return vertices_.empty(); }
  /// Counter-clockwise, in the robot frame; empty for a disc.
  const std::vector<Point2D>& vertices() const { return vertices_; }
  /// [m] the largest disc about the centre inside the outline (nav2's inscribed radius).
  double inscribed_radius() const { return inscribed_; }
  /// [m] the smallest disc about the centre holding the outline (nav2's circumscribed radius).
  double circumscribed_radius() const { return circumscribed_; }
  /// [m/s per rad/s] how fast the outline's farthest point moves as the robot turns on the spot:
  /// 0 for a disc (turning does not move it), the circumscribed radius for a polygon.
  double turn_reach() const { return is_disc() ? 0.0 : circumscribed_; }
  /// The vertices placed at `pose`, in the world frame, into `out`.
  void place(Pose2D pose, std::vector<Point2D>& out) const;
  /// "disc of radius 0.3 m" or "polygon of 4 vertices (inscribed 0.215 m, circumscribed 0.333 m)".
  std::string describe() const;

 private:
  std::vector<Point2D> vertices_;
  double inscribed_ = 0.0, circumscribed_ = 0.0;
};

/// Distance [m] from p to the segment a-b.
double point_segment_distance(Point2D p, Point2D a, Point2D b);
/// Signed distance [m] from q to a polygon (placed vertices, counter-clockwise): > 0 outside,
/// <= 0 inside or on it.
double polygon_point_distance(const std::vector<Point2D>& polygon, Point2D q);
/// Free distance [m] from the polygon to an axis-aligned box (centre, half sizes); <= 0 when they
/// overlap (0 when they touch or overlap: no penetration depth).
double polygon_box_distance(const std::vector<Point2D>& polygon, Point2D centre, Point2D half);
/// Free distance [m] from the footprint at `pose` to a disc (radius 0: a point).
double footprint_disc_gap(const Footprint& f, Pose2D pose, Point2D centre, double radius);
/// Free distance [m] from the footprint at `pose` to an axis-aligned box.
double footprint_box_gap(const Footprint& f, Pose2D pose, Point2D centre, Point2D half);

}  // namespace gridnav
