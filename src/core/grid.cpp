#include "gridnav/core/grid.hpp"

#include <atomic>
#include <stdexcept>
#include <string>

namespace gridnav {
namespace {

// Words for `cells` bits plus kBitPad blocked bits at each end and one spare word, so that a
// 64-bit window starting at any bit in [0, cells + 2 * kBitPad) can read one word past it.
size_t words_for(int32_t cells) { return (size_t(cells) + 2 * Grid::kBitPad + 63) / 64 + 1; }

void set_bit(uint64_t* words, int64_t bit, bool value) {
  const uint64_t mask = uint64_t(1) << (bit & 63);
  if (value) {
    words[bit >> 6] |= mask;
  } else {
    words[bit >> 6] &= ~mask;
  }
}

// Every content a grid takes gets a number of its own, across all grids: a copy keeps its
// original's (the same cells), a change takes a new one.
uint64_t next_revision() {
  static std::atomic<uint64_t> last{0};
  return last.fetch_add(1, std::memory_order_relaxed) + 1;
}

}  // namespace

Grid::Grid(int32_t width, int32_t height, bool all_blocked) {
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide ||
      int64_t(width) * height > kMaxCells) {
    throw std::invalid_argument("grid size " + std::to_string(width) + " x " + std::to_string(height) +
                                " is outside 1.." + std::to_string(kMaxSide) + " a side or above " +
                                std::to_string(kMaxCells) + " cells");
  }
  width_ = width;
  height_ = height;
  revision_ = next_revision();
  row_words_ = words_for(width);
  col_words_ = words_for(height);
  bytes_.assign(size_t(width + 2) * size_t(height + 2), 1);
  rows_.assign(row_words_ * size_t(height + 2), ~uint64_t(0));
  cols_.assign(col_words_ * size_t(width + 2), ~uint64_t(0));
  if (!all_blocked) {
    for (int32_t y = 0; y < height; ++y) {
      for (int32_t x = 0; x < width; ++x) write(x, y, false);
    }
  }
}

void Grid::set_blocked(int32_t x, int32_t y, bool value) {
  if (!in_bounds(x, y)) {
    throw std::out_of_range("cell (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the " +
                            std::to_string(width_) + " x " + std::to_string(height_) + " grid");
  }
  if (blocked(x, y) == value) return;
  write(x, y, value);
  revision_ = next_revision();
}

void Grid::write(int32_t x, int32_t y, bool value) {
  bytes_[index(x, y)] = value ? 1 : 0;
  set_bit(rows_.data() + size_t(y + 1) * row_words_, x + kBitPad, value);
  set_bit(cols_.data() + size_t(x + 1) * col_words_, y + kBitPad, value);
}

int64_t Grid::count_blocked() const {
  int64_t n = 0;
  for (int32_t y = 0; y < height_; ++y) {
    for (int32_t x = 0; x < width_; ++x) n += blocked(x, y);
  }
  return n;
}

}  // namespace gridnav
