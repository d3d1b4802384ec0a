#include "jump_scanner.hpp"

#include <bit>

namespace gridnav::plan::detail {
namespace {

// Bits [p, p + 64) of a bit row, bit 0 of the result being bit p.
inline uint64_t window(const uint64_t* row, int64_t p) {
  const int64_t w = p >> 6;
  const int o = int(p & 63);
  uint64_t v = row[w] >> o;
  if (o != 0) v |= row[w + 1] << (64 - o);
  return v;
}

struct ScanStop {
  int64_t pos;  // bit position of the cell where the scan stopped
  bool jump;    // true: that cell is a jump point; false: it is blocked
};

// Scans a line towards increasing positions from p0. A cell q is a jump point when one of its
// side neighbours is free while the side neighbour one step back is blocked (a forced
// neighbour); the scan stops at the first such cell or at the first blocked cell.
inline ScanStop scan_up(const uint64_t* line, const uint64_t* side_a, const uint64_t* side_b,
                        int64_t p0) {
  for (int64_t p = p0;; p += 64) {
    const uint64_t blocked = window(line, p);
    const uint64_t forced_a = ~window(side_a, p) & window(side_a, p - 1);
    const uint64_t forced_b = ~window(side_b, p) & window(side_b, p - 1);
    const uint64_t stop = blocked | forced_a | forced_b;
    if (stop != 0) {
      const int k = std::countr_zero(stop);
      return {p + k, ((blocked >> k) & 1u) == 0};
    }
  }
}

// The same towards decreasing positions: the side neighbour "one step back" is at q + 1.
inline ScanStop scan_down(const uint64_t* line, const uint64_t* side_a, const uint64_t* side_b,
                          int64_t p0) {
  for (int64_t p = p0;; p -= 64) {
    const int64_t lo = p - 63;  // the window [lo, p]; bit 63 is p
    const uint64_t blocked = window(line, lo);
    const uint64_t forced_a = ~window(side_a, lo) & window(side_a, lo + 1);
    const uint64_t forced_b = ~window(side_b, lo) & window(side_b, lo + 1);
    const uint64_t stop = blocked | forced_a | forced_b;
    if (stop != 0) {
      const int j = std::countl_zero(stop);
      return {p - j, ((blocked >> (63 - j)) & 1u) == 0};
    }
  }
}

}  // namespace

bool JumpScanner::jump_straight(Cell from, int dx, int dy, Cell target, Cell& out,
                                int64_t& scanned) const {
  constexpr int64_t pad = Grid::kBitPad;
  if (dy == 0) {  // along row from.y
    const uint64_t* line = grid_.row_bits(from.y);
    const uint64_t* up = grid_.row_bits(from.y + 1);
    const uint64_t* down = grid_.row_bits(from.y - 1);
    const int64_t p0 = from.x + dx + pad;
    const ScanStop s = dx > 0 ? scan_up(line, up, down, p0) : scan_down(line, up, down, p0);
    const int64_t stop_x = s.pos - pad;
    const int64_t reach = (stop_x - from.x) * dx;  // cells from `from` to the stop
    if (target.y == from.y) {
      const int64_t t = (int64_t(target.x) - from.x) * dx;
      if (t >= 1 && (t < reach || (t == reach && s.jump))) {
        scanned += t;
        out = target;
        return true;
      }
    }
    scanned += s.jump ? reach : reach - 1;
    if (!s.jump) return false;
    out = {int32_t(stop_x), from.y};
    return true;
  }
  // along column from.x
  const uint64_t* line = grid_.col_bits(from.x);
  const uint64_t* right = grid_.col_bits(from.x + 1);
  const uint64_t* left = grid_.col_bits(from.x - 1);
  const int64_t p0 = from.y + dy + pad;
  const ScanStop s = dy > 0 ? scan_up(line, right, left, p0) : scan_down(line, right, left, p0);
  const int64_t stop_y = s.pos - pad;
  const int64_t reach = (stop_y - from.y) * dy;
  if (target.x == from.x) {
    const int64_t t = (int64_t(target.y) - from.y) * dy;
    if (t >= 1 && (t < reach || (t == reach && s.jump))) {
      scanned += t;
      out = target;
      return true;
    }
  }
  scanned += s.jump ? reach : reach - 1;
  if (!s.jump) return false;
  out = {from.x, int32_t(stop_y)};
  return true;
}

bool JumpScanner::jump_diagonal(Cell from, int dx, int dy, Cell target, Cell& out,
                                int64_t& scanned) const {
  Cell c = from;
  Cell found;
  while (diagonal_step_legal(c, dx, dy)) {
    c.x += dx;
    c.y += dy;
    ++scanned;
    if (c == target || jump_straight(c, dx, 0, target, found, scanned) ||
        jump_straight(c, 0, dy, target, found, scanned)) {
      out = c;
      return true;
    }
  }
  return false;
}

}  // namespace gridnav::plan::detail
