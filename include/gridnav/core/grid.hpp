#pragma once
// The occupancy grid every planner works on.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "gridnav/core/types.hpp"

namespace gridnav {

/// A binary occupancy grid of up to kMaxSide x kMaxSide cells (x right, y up).
///
/// Guarantees: every cell outside the map reads as blocked, so neighbour access never needs a
/// bounds check. Three views are kept in step by set_blocked(): a padded byte array (one byte a
/// cell, a one-cell blocked border) for A*-style neighbour loops, and bit-packed rows and columns
/// (64 blocked cells of padding at each end) for block-based jump scans.
class Grid {
 public:
  static constexpr int32_t kMaxSide = 1 << 15;            // 32768 cells a side
  static constexpr int64_t kMaxCells = int64_t(1) << 28;  // 268 M cells in all
  static constexpr int32_t kBitPad = 64;                  // blocked bits before cell 0

  Grid() = default;
  /// Throws std::invalid_argument for sizes outside [1, kMaxSide] or above kMaxCells.
  Grid(int32_t width, int32_t height, bool all_blocked = false);

  int32_t width() const { return width_; }
  int32_t height() const { return height_; }
  int64_t cell_count() const { return int64_t(width_) * height_; }
  bool empty() const { return width_ == 0; }

  bool in_bounds(int32_t x, int32_t y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  bool in_bounds(Cell c) const { return in_bounds(c.x, c.y); }

  /// True for blocked cells and for every cell outside the map (x, y in [-1, side]).
  bool blocked(int32_t x, int32_t y) const { return bytes_[index(x, y)] != 0; }
  bool blocked(Cell c) const { return blocked(c.x, c.y); }
  bool passable(Cell c) const { return in_bounds(c) && !blocked(c); }

  void set_blocked(int32_t x, int32_t y, bool value);
  void set_blocked(Cell c, bool value) { set_blocked(c.x, c.y, value); }
  /// A number that names the grid's cells as they are: set_blocked() with a new value gives it a
  /// new one (never given before, to any grid); a copy keeps its original's. A preprocessed
  /// planner (jps-plus) compares it with its tables' to know they are out of date.
  uint64_t revision() const { return revision_; }

  int64_t count_blocked() const;

  // --- padded byte view: index(x, y) for x in [-1, width], y in [-1, height] ---
  int32_t stride() const { return width_ + 2; }
  size_t index(int32_t x, int32_t y) const { return size_t(y + 1) * size_t(width_ + 2) + size_t(x + 1); }
  Cell cell_of(size_t index) const {
    // Padded indices fit in 32 bits (kMaxCells); a 32-bit division is several times cheaper.
    const auto i = uint32_t(index), w = uint32_t(width_ + 2);
    return {int32_t(i % w) - 1, int32_t(i / w) - 1};
  }
  size_t padded_size() const { return bytes_.size(); }
  const uint8_t* bytes() const { return bytes_.data(); }

  // --- bit views: bit (v + kBitPad) of row y (y in [-1, height]) is cell (v, y) ---
  size_t row_words() const { return row_words_; }
  const uint64_t* row_bits(int32_t y) const { return rows_.data() + size_t(y + 1) * row_words_; }
  size_t col_words() const { return col_words_; }
  const uint64_t* col_bits(int32_t x) const { return cols_.data() + size_t(x + 1) * col_words_; }

  friend bool operator==(const Grid& a, const Grid& b) {
    return a.width_ == b.width_ && a.height_ == b.height_ && a.bytes_ == b.bytes_;
  }

 private:
  void write(int32_t x, int32_t y, bool value);  // the three views, no check, no new revision
  int32_t width_ = 0;
  int32_t height_ = 0;
  uint64_t revision_ = 0;
  size_t row_words_ = 0;
  size_t col_words_ = 0;
  std::vector<uint8_t> bytes_;
  std::vector<uint64_t> rows_;
  std::vector<uint64_t> cols_;
};

/// Calls visit(x, y) for every blocked cell of `grid` in the square window of half-size `reach`
/// [m] round `p`, cells `resolution` [m] wide with cell (0, 0)'s lower-left corner at `origin`:
/// x from floor((p.x - origin.x - reach) / resolution) to floor((p.x - origin.x + reach) /
/// resolution), y alike. Cells outside the grid are visited as blocked when outside_blocked,
/// else skipped. The one copy of the window the simulator's and DWA's exact gaps search.
template <class Visit>
void for_blocked_cells_near(const Grid& grid, double resolution, Point2D origin, Point2D p, double reach,
                            bool outside_blocked, Visit&& visit) {
  const double lx = p.x - origin.x, ly = p.y - origin.y;
  auto x0 = int32_t(std::floor((lx - reach) / resolution)),
       x1 = int32_t(std::floor((lx + reach) / resolution));
  auto y0 = int32_t(std::floor((ly - reach) / resolution)),
       y1 = int32_t(std::floor((ly + reach) / resolution));
  if (!outside_blocked) {
    x0 = std::max(x0, int32_t(0));
    y0 = std::max(y0, int32_t(0));
    x1 = std::min(x1, grid.width() - 1);
    y1 = std::min(y1, grid.height() - 1);
  }
  for (int32_t y = y0; y <= y1; ++y) {
    for (int32_t x = x0; x <= x1; ++x) {
      if (grid.in_bounds(x, y) ? grid.blocked(x, y) : outside_blocked) visit(x, y);
    }
  }
}

}  // namespace gridnav
