#pragma once
// Block-based jumps of Jump Point Search without corner cutting (internal header).
#include <cstddef>
#include <cstdint>

#include "gridnav/core/grid.hpp"

namespace gridnav::plan::detail {

/// A diagonal step from c is legal when both orthogonal cells beside it and the cell itself are
/// free (no corner cutting).
inline bool diagonal_step_legal(const Grid& grid, Cell c, int dx, int dy) {
  return !grid.blocked(c.x + dx, c.y) && !grid.blocked(c.x, c.y + dy) && !grid.blocked(c.x + dx, c.y + dy);
}

/// Arriving at n by the straight move (dx, dy): the side cell (ox, oy) of n is a forced neighbour
/// when it is free while the side cell one step back is blocked.
inline bool forced_side(const Grid& grid, Cell n, int dx, int dy, int ox, int oy) {
  return !grid.blocked(n.x + ox, n.y + oy) && grid.blocked(n.x + ox - dx, n.y + oy - dy);
}

/// The jump function of SPEC 2.1 on a Grid's bit-packed rows and columns: a straight jump tests
/// 64 cells per step (blocked cell, or a forced neighbour on either side) with word operations,
/// as the JPS authors' block-based jumping does.
class JumpScanner {
 public:
  explicit JumpScanner(const Grid& grid);

  /// Where the grid's bit rows and columns start (at row / column -1), and their lengths.
  struct Lines {
    const uint64_t* rows;
    size_t row_words;
    const uint64_t* cols;
    size_t col_words;
  };

  /// Jumps from `from` (not tested itself) in direction (dx, dy). Returns true with the jump
  /// point in `out` when one exists before the scan is stopped by an obstacle. `target` is
  /// always a jump point. `scanned` is increased by the cells the scan passed over.
  bool jump(Cell from, int dx, int dy, Cell target, Cell& out, int64_t& scanned) const {
    if (dx == 0 || dy == 0) return jump_straight(from, dx, dy, target, out, scanned);
    return jump_diagonal(from, dx, dy, target, out, scanned);
  }

  /// A straight jump (exactly one of dx, dy nonzero).
  bool jump_straight(Cell from, int dx, int dy, Cell target, Cell& out, int64_t& scanned) const;
  bool jump_diagonal(Cell from, int dx, int dy, Cell target, Cell& out, int64_t& scanned) const;

  /// detail::diagonal_step_legal on the scanner's grid.
  bool diagonal_step_legal(Cell c, int dx, int dy) const {
    return detail::diagonal_step_legal(grid_, c, dx, dy);
  }

 private:
  const Grid& grid_;
  Lines lines_;
};

}  // namespace gridnav::plan::detail
