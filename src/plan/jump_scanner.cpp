#include "jump_scanner.hpp"

#include <bit>
#include <cstring>

namespace gridnav::plan::detail {
namespace {

// Bits [p, p + kSpan) of a bit row, bit 0 of the result being bit p: one unaligned 8-byte load
// (rows are little-endian words with a spare word at the end) and a shift, no branch.
constexpr int kSpan = 56;
constexpr uint64_t kSpanMask = (uint64_t(1) << kSpan) - 1;
inline uint64_t window(const uint64_t* row, int64_t p) {
  uint64_t v;
  std::memcpy(&v, reinterpret_cast<const unsigned char*>(row) + (p >> 3), sizeof v);
  return v >> (p & 7);
}

struct ScanStop {
  int64_t pos;  // bit position of the cell where the scan stopped
  bool jump;    // true: that cell is a jump point; false: it is blocked
};

// Scans a line towards increasing positions from p0. A cell q is a jump point when one of its
// side neighbours is free while the side neighbour one step back is blocked (a forced
// neighbour); the scan stops at the first such cell or at the first blocked cell.
inline ScanStop scan_up(const uint64_t* line, const uint64_t* side_a, const uint64_t* side_b, int64_t p0) {
  for (int64_t p = p0;; p += kSpan) {
    const uint64_t blocked = window(line, p);
    const uint64_t forced_a = ~window(side_a, p) & window(side_a, p - 1);
    const uint64_t forced_b = ~window(side_b, p) & window(side_b, p - 1);
    const uint64_t stop = (blocked | forced_a | forced_b) & kSpanMask;
    if (stop != 0) {
      const int k = std::countr_zero(stop);
      return {p + k, ((blocked >> k) & 1u) == 0};
    }
  }
}

// The same towards decreasing positions: the side neighbour "one step back" is at q + 1. The
// window [p - kSpan + 1, p] is read and scanned from its top bit.
inline ScanStop scan_down(const uint64_t* line, const uint64_t* side_a, const uint64_t* side_b, int64_t p0) {
  constexpr int top = kSpan - 1;
  for (int64_t p = p0;; p -= kSpan) {
    const int64_t lo = p - top;
    const uint64_t blocked = window(line, lo);
    const uint64_t forced_a = ~window(side_a, lo) & window(side_a, lo + 1);
    const uint64_t forced_b = ~window(side_b, lo) & window(side_b, lo + 1);
    const uint64_t stop = (blocked | forced_a | forced_b) & kSpanMask;
    if (stop != 0) {
      const int j = std::countl_zero(stop) - (64 - kSpan);  // distance below p
      return {p - j, ((blocked >> (top - j)) & 1u) == 0};
    }
  }
}

// A straight jump along axis 0 (a row, x changes) or 1 (a column, y changes), towards D = +1 or
// -1; each of the four straight directions gets its own copy of this code.
template <int Axis, int D>
inline bool straight(const JumpScanner::Lines& lines, Cell from, Cell target, Cell& out, int64_t& scanned) {
  constexpr int64_t pad = Grid::kBitPad;
  const int32_t along = Axis == 0 ? from.x : from.y;   // position on the line
  const int32_t across = Axis == 0 ? from.y : from.x;  // which line
  const uint64_t* base = Axis == 0 ? lines.rows : lines.cols;
  const size_t words = Axis == 0 ? lines.row_words : lines.col_words;
  const uint64_t* line = base + size_t(across + 1) * words;
  const int64_t p0 = along + D + pad;
  const ScanStop s =
      D > 0 ? scan_up(line, line + words, line - words, p0) : scan_down(line, line + words, line - words, p0);
  const int64_t reach = (s.pos - pad - along) * D;  // cells from `from` to the stop
  if ((Axis == 0 ? target.y : target.x) == across) {
    const int64_t t = (int64_t(Axis == 0 ? target.x : target.y) - along) * D;
    if (t >= 1 && (t < reach || (t == reach && s.jump))) {
      scanned += t;
      out = target;
      return true;
    }
  }
  scanned += s.jump ? reach : reach - 1;
  if (!s.jump) return false;
  const auto stop = int32_t(s.pos - pad);
  out = Axis == 0 ? Cell{stop, from.y} : Cell{from.x, stop};
  return true;
}

template <int DX, int DY>
inline bool diagonal(const Grid& grid, const JumpScanner::Lines& lines, Cell from, Cell target, Cell& out,
                     int64_t& scanned) {
  const uint8_t* blocked = grid.bytes();
  const auto stride = int64_t(grid.stride());
  int64_t i = int64_t(grid.index(from.x, from.y));
  const int64_t step_x = DX, step_y = DY * stride;
  Cell c = from;
  Cell found;
  // A diagonal step is legal when both orthogonal cells beside it are free (no corner cutting).
  while (!blocked[i + step_x] && !blocked[i + step_y] && !blocked[i + step_x + step_y]) {
    i += step_x + step_y;
    c.x += DX;
    c.y += DY;
    ++scanned;
    if (c == target || straight<0, DX>(lines, c, target, found, scanned) ||
        straight<1, DY>(lines, c, target, found, scanned)) {
      out = c;
      return true;
    }
  }
  return false;
}

}  // namespace

JumpScanner::JumpScanner(const Grid& grid)
    : grid_(grid), lines_{grid.row_bits(-1), grid.row_words(), grid.col_bits(-1), grid.col_words()} {}

bool JumpScanner::jump_straight(Cell from, int dx, int dy, Cell target, Cell& out, int64_t& scanned) const {
  if (dx > 0) return straight<0, 1>(lines_, from, target, out, scanned);
  if (dx < 0) return straight<0, -1>(lines_, from, target, out, scanned);
  if (dy > 0) return straight<1, 1>(lines_, from, target, out, scanned);
  return straight<1, -1>(lines_, from, target, out, scanned);
}

bool JumpScanner::jump_diagonal(Cell from, int dx, int dy, Cell target, Cell& out, int64_t& scanned) const {
  if (dx > 0) {
    return dy > 0 ? diagonal<1, 1>(grid_, lines_, from, target, out, scanned)
                  : diagonal<1, -1>(grid_, lines_, from, target, out, scanned);
  }
  return dy > 0 ? diagonal<-1, 1>(grid_, lines_, from, target, out, scanned)
                : diagonal<-1, -1>(grid_, lines_, from, target, out, scanned);
}

}  // namespace gridnav::plan::detail
