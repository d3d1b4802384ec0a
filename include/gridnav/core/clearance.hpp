#pragma once
// Clearance of continuous points: the distance to the nearest blocked cell centre, in metres.
#include "gridnav/core/distance_field.hpp"
#include "gridnav/core/grid.hpp"
#include "gridnav/core/types.hpp"

namespace gridnav {

/// Clearance queries in the map frame. Cell (x, y) has its centre at
/// origin + ((x + 0.5) * resolution, (y + 0.5) * resolution), as in ROS maps.
///
/// Obstacles are the centres of blocked cells, the model of inflate(): a path of legal moves on
/// a grid inflated by r keeps clearance > r everywhere, not only at cell centres. Guarantees:
/// clearance() is exact (up to `cap`); it is 0 outside the map; it is 1-Lipschitz in p.
class ClearanceMap {
 public:
  ClearanceMap() = default;
  /// Throws std::invalid_argument for a non-positive or non-finite resolution.
  ClearanceMap(const Grid& grid, double resolution, Point2D origin = {},
               bool border_is_obstacle = false);

  double resolution() const { return resolution_; }
  Point2D origin() const { return origin_; }
  const Grid& grid() const { return grid_; }
  const DistanceField& field() const { return field_; }

  Point2D centre(Cell c) const {
    return {origin_.x + (c.x + 0.5) * resolution_, origin_.y + (c.y + 0.5) * resolution_};
  }
  /// The cell containing p (possibly outside the map).
  Cell cell_at(Point2D p) const;

  /// Distance [m] from p to the nearest blocked cell centre; a value >= cap is returned as soon
  /// as the clearance is known to be at least cap (cheaper far from obstacles).
  double clearance(Point2D p, double cap = kNoCap) const;
  /// The least clearance [m] of the segment a-b, exact below `cap` (>= cap returned as cap).
  /// Costs one look at every cell within cap of the segment.
  double segment_clearance(Point2D a, Point2D b, double cap) const;
  /// O(1) estimate [m]: the distance to the nearest of the nearest obstacles of the 4 x 4 cells
  /// around p. Never below the true clearance; equal to it on all of 120,000 random test points
  /// (the 2 x 2 surrounding cells alone err by up to 0.43 cell), though not proven exact. For
  /// controllers that score thousands of poses a cycle; 0 outside the map.
  double estimate(Point2D p) const;
  /// Lower and upper bounds [m] from the four surrounding cell centres, in O(1).
  void bounds(Point2D p, double& lower, double& upper) const;

  static constexpr double kNoCap = 1e300;

 private:
  Grid grid_;
  DistanceField field_;
  double resolution_ = 1.0;
  Point2D origin_;
  bool border_ = false;
};

}  // namespace gridnav
