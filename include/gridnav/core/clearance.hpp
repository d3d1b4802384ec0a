#pragma once
// Clearance of continuous points: the distance to the nearest blocked cell centre, in metres.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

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
  ClearanceMap(const Grid& grid, double resolution, Point2D origin = {}, bool border_is_obstacle = false);

  double resolution() const { return resolution_; }
  Point2D origin() const { return origin_; }
  const Grid& grid() const { return grid_; }
  const DistanceField& field() const { return field_; }
  /// Whether the cells beyond the map's edge count as blocked.
  bool border_is_obstacle() const { return border_; }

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
  /// The cells `added` become blocked; the field is updated where they change it
  /// (DistanceField::add_obstacles: the same as a map made anew). Returns the cells whose nearest
  /// obstacle or distance moved (for ClearanceEstimator::update). Cells outside are ignored.
  std::vector<Cell> add_obstacles(const std::vector<Cell>& added);

  static constexpr double kNoCap = 1e300;

 private:
  friend class ClearanceEstimator;
  Grid grid_;
  DistanceField field_;
  double resolution_ = 1.0;
  Point2D origin_;
  bool border_ = false;
};

/// ClearanceMap::estimate() with its candidates precomputed: for every cell, the distinct nearest
/// obstacles of the 4 x 4 cells around it, stored contiguously, so a query reads one short list
/// (typically one to three obstacles). Same values as estimate(); for controllers.
class ClearanceEstimator {
 public:
  ClearanceEstimator() = default;
  explicit ClearanceEstimator(const ClearanceMap& map);
  /// The same for `map` after ClearanceMap::add_obstacles returned `changed`, in place: only the
  /// lists of the cells round a changed cell are made again, and only their rows are written
  /// (equal to ClearanceEstimator(map), tested). A full build when the map's size, frame or
  /// emptiness changed.
  void update(const ClearanceMap& map, const std::vector<Cell>& changed);
  /// The same lists for the same map (however they are laid out).
  bool operator==(const ClearanceEstimator& o) const;
  double operator()(Point2D p) const {
    const double fx = (p.x - ox_) * inv_res_, fy = (p.y - oy_) * inv_res_;
    if (!(fx >= 0.0 && fy >= 0.0 && fx <= w_ && fy <= h_)) return 0.0;
    if (empty_) return ClearanceMap::kNoCap;
    const double ux = fx - 0.5, uy = fy - 0.5;
    int32_t x0 = int32_t(std::floor(ux)), y0 = int32_t(std::floor(uy));
    x0 = x0 < -1 ? -1 : x0;  // the lists are kept for base cells -1 .. side - 1
    y0 = y0 < -1 ? -1 : y0;
    const size_t b = size_t(y0 + 1) * size_t(w_ + 2) + size_t(x0 + 1);
    double best = 1e300;
    for (uint32_t k = offset_[b]; k < offset_[b + 1]; ++k) {
      const double dx = ux - sites_[k].x, dy = uy - sites_[k].y;
      best = std::min(best, dx * dx + dy * dy);
    }
    return std::sqrt(best) * res_;
  }

 private:
  /// Marks in redo_ the bases whose 4 x 4 cells hold c, and lists their rows in `rows` once.
  void mark_redo(Cell c, std::vector<int32_t>& rows);
  /// The lists of the bases of row y0 into row_offset_ and row_sites_; with `redo`, the bases
  /// not marked in redo_ keep their lists as they are (and the row's marks are cleared).
  void build_row(const ClearanceMap& map, int32_t y0, bool redo);
  /// Writes row_sites_ as row y0's lists: in the row's region when they fit, else in a new
  /// region at the end of sites_ (the old one left behind until compact()).
  void place_row(int32_t y0, bool fresh);
  /// The regions in use moved down over those left behind, in place: when a row that moves
  /// would not fit in the memory sites_ holds (fresh memory costs a page fault a page, more than
  /// the move).
  void compact();

  size_t stride() const { return size_t(w_) + 2; }  // offsets a row: its w + 1 bases and its end

  // Row y0's lists lie in its region of sites_, from offset_[(y0 + 1) * stride()] to
  // capacity_[y0 + 1]; base (x0, y0)'s list from offset_[(y0 + 1) * stride() + x0 + 1] to the
  // next offset (the row's last entry is the end of its last list).
  std::vector<uint32_t> offset_;
  std::vector<uint32_t> capacity_;
  std::vector<Cell> sites_;
  size_t held_ = 0;  // the sites of the rows' regions (sites_ less the regions left behind)
  // Scratch: the bases to make again (0 between updates) and the rows holding one; build_row's
  // columns (each column's distinct nearest obstacles), a base's list and the row being made.
  std::vector<uint8_t> redo_, row_marked_;
  std::vector<std::array<Cell, 4>> column_;
  std::vector<uint8_t> count_;
  std::vector<Cell> local_, row_sites_;
  std::vector<uint32_t> row_offset_;
  double ox_ = 0, oy_ = 0, res_ = 1, inv_res_ = 1;
  int32_t w_ = 0, h_ = 0;
  bool empty_ = true;
};

}  // namespace gridnav
