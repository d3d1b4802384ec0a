#include "jump_table.hpp"

#include "jump_scanner.hpp"

#include <algorithm>

namespace gridnav::plan::detail {
namespace {

// The stored distance one step further on: a jump point next (1), or one more step than the
// next cell's own distance, either way.
int16_t step_further(int next) { return int16_t(next > 0 ? next + 1 : next - 1); }

}  // namespace

JumpTable::JumpTable(const Grid& grid)
    : grid_(&grid), revision_(grid.revision()), table_(grid.padded_size() * 8, int16_t(0)) {
  // Straight first: the diagonals' jump points are the cells whose straight jumps find one.
  build_straight(1, 0);
  build_straight(0, 1);
  build_straight(-1, 0);
  build_straight(0, -1);
  build_diagonal(1, 1);
  build_diagonal(-1, 1);
  build_diagonal(-1, -1);
  build_diagonal(1, -1);
}

void JumpTable::build_straight(int dx, int dy) {
  const Grid& g = *grid_;
  const int dir = direction(dx, dy);
  const int ox = dy, oy = dx;  // the two sides: (ox, oy) and (-ox, -oy)
  // Each cell after the one beyond it: along the line against the direction.
  const int32_t w = g.width(), h = g.height();
  for (int32_t i = 0; i < w * int64_t(h); ++i) {
    const int32_t a = dx != 0 ? i % w : i % h, b = dx != 0 ? i / w : i / h;  // along, across
    const int32_t along = (dx + dy) > 0 ? (dx != 0 ? w : h) - 1 - a : a;
    const Cell c = dx != 0 ? Cell{along, b} : Cell{b, along};
    if (g.blocked(c)) continue;
    const Cell n{c.x + dx, c.y + dy};
    int16_t& d = table_[g.index(c.x, c.y) * 8 + size_t(dir)];
    if (g.blocked(n)) {
      d = 0;
      continue;
    }
    const bool forced = forced_side(g, n, dx, dy, ox, oy) || forced_side(g, n, dx, dy, -ox, -oy);
    d = forced ? int16_t(1) : step_further(at(n, dir));
  }
}

void JumpTable::build_diagonal(int dx, int dy) {
  const Grid& g = *grid_;
  const int dir = direction(dx, dy), along_x = direction(dx, 0), along_y = direction(0, dy);
  const int32_t w = g.width(), h = g.height();
  for (int32_t r = 0; r < h; ++r) {
    const int32_t y = dy > 0 ? h - 1 - r : r;  // the row beyond first
    for (int32_t x = 0; x < w; ++x) {
      if (g.blocked(x, y)) continue;
      int16_t& d = table_[g.index(x, y) * 8 + size_t(dir)];
      if (!diagonal_step_legal(g, {x, y}, dx, dy)) {
        d = 0;
        continue;
      }
      const Cell n{x + dx, y + dy};
      const bool jump_point = at(n, along_x) > 0 || at(n, along_y) > 0;
      d = jump_point ? int16_t(1) : step_further(at(n, dir));
    }
  }
}

bool JumpTable::jump_straight(Cell from, int dx, int dy, Cell target, Cell& out) const {
  const int v = at(from, direction(dx, dy));
  const int free = v > 0 ? v : -v;  // steps that stay on free cells
  // The target on the line ahead, within them.
  const bool on_line = dx != 0 ? target.y == from.y : target.x == from.x;
  const int t = dx != 0 ? (target.x - from.x) * dx : (target.y - from.y) * dy;
  if (on_line && t >= 1 && t <= free) {
    out = target;
    return true;
  }
  if (v <= 0) return false;
  out = {from.x + v * dx, from.y + v * dy};
  return true;
}

bool JumpTable::jump_diagonal(Cell from, int dx, int dy, Cell target, Cell& out) const {
  const int v = at(from, direction(dx, dy));
  const int free = v > 0 ? v : -v;
  // The one diagonal cell whose straight jump can meet the target: on the target's row or
  // column, whichever comes first.
  const int kx = (target.x - from.x) * dx, ky = (target.y - from.y) * dy;
  const int m = std::min(kx, ky);
  if (m >= 1 && m <= free) {
    const Cell c{from.x + m * dx, from.y + m * dy};
    const int t = kx > ky ? kx - ky : ky - kx;
    const int s = t == 0 ? 0 : kx > ky ? at(c, direction(dx, 0)) : at(c, direction(0, dy));
    if (t == 0 || t <= (s > 0 ? s : -s)) {
      out = t == 0 ? target : c;
      return true;
    }
  }
  if (v <= 0) return false;
  out = {from.x + v * dx, from.y + v * dy};
  return true;
}

}  // namespace gridnav::plan::detail
