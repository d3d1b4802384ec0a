#pragma once
// Exact Euclidean distance transform and robot-radius inflation.
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "gridnav/core/grid.hpp"

namespace gridnav {

/// Exact Euclidean distance, in cells, from every cell centre to the nearest blocked cell centre
/// (Felzenszwalb-Huttenlocher, two separable passes, O(cells)).
///
/// Guarantees: distance(c) == 0 on blocked cells; +infinity everywhere when the grid has no
/// blocked cell; the value is exact (the square root of an integer). The map border is not an
/// obstacle unless `border_is_obstacle` is set, in which case the cells just outside the map count.
class DistanceField {
 public:
  static constexpr float kInfinity = std::numeric_limits<float>::infinity();

  DistanceField() = default;
  /// With `nearest` false the nearest blocked cells are not computed (nearest() must not be
  /// called): less memory and time for a caller that reads distances only.
  explicit DistanceField(const Grid& grid, bool border_is_obstacle = false, bool nearest = true);

  int32_t width() const { return width_; }
  int32_t height() const { return height_; }
  /// Distance [cells] from the centre of (x, y); 0 outside the map.
  float distance(int32_t x, int32_t y) const {
    if (x < 0 || y < 0 || x >= width_ || y >= height_) return 0.0f;
    return dist_[size_t(y) * size_t(width_) + size_t(x)];
  }
  float distance(Cell c) const { return distance(c.x, c.y); }
  /// Squared distance [cells^2] as an exact integer (or a huge value when no obstacle exists).
  int64_t squared(int32_t x, int32_t y) const { return sq_[size_t(y) * size_t(width_) + size_t(x)]; }
  /// A nearest blocked cell of (x, y) inside the map (with `border_is_obstacle`, possibly one
  /// just outside it, x or y = -1 or the side); has_obstacle() tells whether there is one. Only
  /// for a field made with `nearest`.
  Cell nearest(int32_t x, int32_t y) const { return nearest_[size_t(y) * size_t(width_) + size_t(x)]; }
  bool has_obstacle() const { return !sq_.empty() && std::isfinite(dist_.front()); }
  /// Every distance [cells], row by row from y = 0 (width() values a row).
  const std::vector<float>& distances() const { return dist_; }

  /// The field of `grid` (this field's grid with the cells `added` now blocked, and perhaps
  /// others already blocked before): the columns of the added cells are transformed again, and
  /// then only the rows whose column distances moved, so the field equals DistanceField(grid, ..)
  /// made anew, value for value and nearest cell for nearest cell (tested). Returns the cells
  /// whose distance or nearest cell moved. Throws std::invalid_argument for another size.
  std::vector<Cell> add_obstacles(const Grid& grid, const std::vector<Cell>& added);

 private:
  struct Scratch {
    explicit Scratch(int32_t n);
    std::vector<int64_t> line, out;
    std::vector<int32_t> arg, v;
    std::vector<double> z;
  };
  /// Phase 1 on padded column x; the rows where the column moved are flagged in `moved` (when
  /// given, one flag a padded row).
  void column_pass(const Grid& grid, int32_t x, Scratch& s, std::vector<uint8_t>* moved);
  void row_pass(int32_t y, Scratch& s, std::vector<Cell>* changed);

  int32_t width_ = 0;
  int32_t height_ = 0;
  int32_t pad_ = 0;  // 1 with border_is_obstacle: the transform's grid is one larger a side
  bool with_nearest_ = false;
  std::vector<int64_t> columns_;  // the column pass: squared distances on the padded grid
  std::vector<int32_t> site_y_;   // the column pass's nearest obstacle row (with nearest cells)
  std::vector<int64_t> sq_;
  std::vector<float> dist_;
  std::vector<Cell> nearest_;
};

/// The planning grid for a disc robot: a cell is blocked when an obstacle cell centre lies within
/// `radius_cells` of its centre (distance <= radius). radius 0 returns the grid unchanged.
/// Throws std::invalid_argument for a negative or non-finite radius.
Grid inflate(const Grid& grid, double radius_cells, bool border_is_obstacle = false);

/// Dilation by a (2 k + 1) x (2 k + 1) window: a cell is blocked when an obstacle lies within k
/// cells in both x and y (the BARN data's c-space is k = 2). With border_is_obstacle the cells
/// outside the grid count as obstacles (the k cells along each edge are blocked). Throws for k < 0.
Grid inflate_square(const Grid& grid, int32_t k, bool border_is_obstacle = false);

/// An inflated grid updated for one more obstacle cell `c` of the grid it was inflated from:
/// afterwards `inflated` is inflate(grid with c blocked, radius_cells, border) (resp.
/// inflate_square(..., k, border)) exactly, at the cost of the cells within the radius of c
/// (inflation is a union over the obstacles). Throws as inflate (inflate_square) does.
void inflate_add(Grid& inflated, Cell c, double radius_cells);
void inflate_square_add(Grid& inflated, Cell c, int32_t k);

}  // namespace gridnav
