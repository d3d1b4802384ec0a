#pragma once
// Precomputed jump distances of Jump Point Search without corner cutting, JPS+ (Harabor and
// Grastien 2014, "Improving Jump Point Search"; internal header).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "gridnav/core/grid.hpp"

namespace gridnav::plan::detail {

/// For every free cell and each of the eight directions, how far the jump of JumpScanner goes
/// when no target is in the way: d > 0, the jump point d steps on; d <= 0, -d free steps before
/// the line (or the diagonal) is stopped by an obstacle or the edge, and no jump point on it.
/// jump() answers exactly as JumpScanner::jump does, target included, from the table and at most
/// one more lookup, so a search with either expands the same nodes in the same order. It scans
/// no cell: `scanned` is left as it was.
class JumpTable {
 public:
  /// Builds the table of `grid` (about 16 bytes a cell); the grid's revision is remembered.
  explicit JumpTable(const Grid& grid);

  bool jump(Cell from, int dx, int dy, Cell target, Cell& out, int64_t& /*scanned*/) const {
    if (dx == 0 || dy == 0) return jump_straight(from, dx, dy, target, out);
    return jump_diagonal(from, dx, dy, target, out);
  }
  /// The stored distance from `c` in direction (dx, dy) (tests and pictures).
  int distance(Cell c, int dx, int dy) const { return at(c, direction(dx, dy)); }

  uint64_t revision() const { return revision_; }  // the grid's when the table was built
  size_t bytes() const { return table_.size() * sizeof(int16_t); }

 private:
  // E, N, W, S, NE, NW, SW, SE: straight first.
  static int direction(int dx, int dy) {
    if (dy == 0) return dx > 0 ? 0 : 2;
    if (dx == 0) return dy > 0 ? 1 : 3;
    if (dx > 0) return dy > 0 ? 4 : 7;
    return dy > 0 ? 5 : 6;
  }
  int at(Cell c, int dir) const { return table_[grid_->index(c.x, c.y) * 8 + size_t(dir)]; }
  bool jump_straight(Cell from, int dx, int dy, Cell target, Cell& out) const;
  bool jump_diagonal(Cell from, int dx, int dy, Cell target, Cell& out) const;
  void build_straight(int dx, int dy);
  void build_diagonal(int dx, int dy);

  const Grid* grid_;
  uint64_t revision_;
  std::vector<int16_t> table_;  // 8 a padded cell index, in direction()'s order
};

}  // namespace gridnav::plan::detail
