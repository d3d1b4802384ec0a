#include "subgoal_graph.hpp"

#include <algorithm>

#include "jump_scanner.hpp"

namespace gridnav::plan::detail {
namespace {

constexpr int kStepX[4] = {1, -1, 0, 0};
constexpr int kStepY[4] = {0, 0, 1, -1};
int direction_of(int dx, int dy) { return dx > 0 ? 0 : dx < 0 ? 1 : dy > 0 ? 2 : 3; }

}  // namespace

SubgoalGraph::SubgoalGraph(const Grid& grid)
    : grid_(grid), revision_(grid.revision()), width_(grid.width()), height_(grid.height()) {
  id_.assign(size_t(width_) * size_t(height_), kNone);
  for (int32_t y = 0; y < height_; ++y) {
    for (int32_t x = 0; x < width_; ++x) {
      if (!corner(x, y)) continue;
      id_[size_t(y) * size_t(width_) + size_t(x)] = int32_t(cells_.size());
      cells_.push_back({x, y});
    }
  }
  measure_clearances();
  first_.reserve(cells_.size() + 1);
  std::vector<uint32_t> found;
  for (const Cell c : cells_) {
    first_.push_back(uint32_t(targets_.size()));
    found.clear();
    reachable(c, found);
    targets_.insert(targets_.end(), found.begin(), found.end());
  }
  first_.push_back(uint32_t(targets_.size()));
}

size_t SubgoalGraph::bytes() const {
  size_t b = id_.size() * sizeof(int32_t) + cells_.size() * sizeof(Cell) + first_.size() * sizeof(uint32_t) +
             targets_.size() * sizeof(uint32_t);
  for (const auto& c : clear_) b += c.size() * sizeof(uint16_t);
  return b;
}

bool SubgoalGraph::corner(int32_t x, int32_t y) const {
  // A free cell with a blocked diagonal neighbour whose two cells beside it are free: the shortest
  // paths round that obstacle corner turn here.
  if (grid_.blocked(x, y)) return false;
  for (const int dy : {-1, 1}) {
    for (const int dx : {-1, 1}) {
      if (grid_.blocked(x + dx, y + dy) && !grid_.blocked(x + dx, y) && !grid_.blocked(x, y + dy))
        return true;
    }
  }
  return false;
}

void SubgoalGraph::measure_clearances() {
  // Each line swept from its far end: a cell's clearance is 0 before an obstacle, the edge or a
  // subgoal, else its neighbour's plus one.
  for (int dir = 0; dir < 4; ++dir) {
    std::vector<uint16_t>& clear = clear_[size_t(dir)];
    clear.assign(size_t(width_) * size_t(height_), 0);
    const int dx = kStepX[dir], dy = kStepY[dir];
    const int32_t lines = dx != 0 ? height_ : width_, length = dx != 0 ? width_ : height_;
    for (int32_t line = 0; line < lines; ++line) {
      for (int32_t k = length - 1; k >= 0; --k) {
        // k counts from the far end of the line in direction dir.
        const int32_t along = (dx + dy) > 0 ? k : length - 1 - k;
        const Cell c = dx != 0 ? Cell{along, line} : Cell{line, along};
        const Cell n{c.x + dx, c.y + dy};
        if (grid_.blocked(c) || !grid_.in_bounds(n) || grid_.blocked(n) || id(n) != kNone) continue;
        clear[size_t(c.y) * size_t(width_) + size_t(c.x)] = uint16_t(clearance(n, dir) + 1);
      }
    }
  }
}

void SubgoalGraph::straight_hit(Cell c, int dir, int32_t limit, std::vector<uint32_t>& out) const {
  const int32_t j = clearance(c, dir) + 1;  // the first cell that is not free and plain
  const Cell t{c.x + j * kStepX[dir], c.y + j * kStepY[dir]};
  if (j <= limit && grid_.in_bounds(t) && id(t) != kNone) out.push_back(uint32_t(id(t)));
}

void SubgoalGraph::reachable(Cell c, std::vector<uint32_t>& out) const {
  constexpr int32_t kAny = INT32_MAX;
  for (int dir = 0; dir < 4; ++dir) straight_hit(c, dir, kAny, out);
  for (const int dy : {-1, 1}) {
    for (const int dx : {-1, 1}) {
      const int hx = direction_of(dx, 0), hy = direction_of(0, dy);
      // The straight scans off the diagonal go no farther than the previous ones ended (less one
      // when a subgoal ended one): a cell beyond is reached as fast through what stopped them.
      int32_t max_x = clearance(c, hx), max_y = clearance(c, hy);
      Cell p = c;
      while (diagonal_step_legal(grid_, p, dx, dy)) {
        p = {p.x + dx, p.y + dy};
        if (id(p) != kNone) {
          out.push_back(uint32_t(id(p)));
          break;
        }
        straight_hit(p, hx, max_x, out);
        straight_hit(p, hy, max_y, out);
        max_x = std::min(max_x, clearance(p, hx));
        max_y = std::min(max_y, clearance(p, hy));
      }
    }
  }
}

}  // namespace gridnav::plan::detail
