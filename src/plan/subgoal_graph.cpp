#include "subgoal_graph.hpp"

#include <algorithm>

#include "jump_scanner.hpp"
#include "search_common.hpp"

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
  std::vector<uint32_t> out_first, out;  // the scans' edges
  out_first.reserve(cells_.size() + 1);
  for (const Cell c : cells_) {
    out_first.push_back(uint32_t(out.size()));
    reachable(c, out);
  }
  out_first.push_back(uint32_t(out.size()));
  std::vector<uint32_t> first, list;
  neighbours(out_first, out, first, list);
  contract(first, list);
  make_arcs(first, list);
}

double SubgoalGraph::step(uint32_t a, uint32_t b) const {
  return octile(cells_[b].x - cells_[a].x, cells_[b].y - cells_[a].y);
}

void SubgoalGraph::neighbours(const std::vector<uint32_t>& out_first, const std::vector<uint32_t>& out,
                              std::vector<uint32_t>& first, std::vector<uint32_t>& list) const {
  const size_t n = cells_.size();
  std::vector<uint32_t> count(n + 1, 0);
  for (size_t u = 0; u < n; ++u) {
    for (uint32_t k = out_first[u]; k < out_first[u + 1]; ++k) ++count[u], ++count[out[k]];
  }
  first.assign(n + 1, 0);
  for (size_t u = 0; u < n; ++u) first[u + 1] = first[u] + count[u];
  list.assign(first[n], 0);
  std::vector<uint32_t> at(first.begin(), first.end() - 1);
  for (uint32_t u = 0; u < n; ++u) {
    for (uint32_t k = out_first[u]; k < out_first[u + 1]; ++k) list[at[u]++] = out[k], list[at[out[k]]++] = u;
  }
  // Each list sorted and without repeats (an edge found from both ends), closed up.
  uint32_t write = 0;
  for (size_t u = 0; u < n; ++u) {
    const auto a = list.begin() + first[u], b = list.begin() + first[u + 1];
    std::sort(a, b);
    const auto end = std::unique(a, b);
    const uint32_t from = write;
    for (auto i = a; i != end; ++i) list[write++] = *i;
    first[u] = from;
  }
  first[n] = write;
  list.resize(write);
}

void SubgoalGraph::contract(const std::vector<uint32_t>& first, const std::vector<uint32_t>& list) {
  // From each subgoal that is no chain's (not two neighbours), along each neighbour that has two,
  // to the first that has not: a chain, unless the walk comes back to a subgoal on a chain (a
  // ring) or to where it began (a loop); those stay as they are.
  const size_t n = cells_.size();
  auto two = [&](uint32_t u) { return first[u + 1] - first[u] == 2; };
  chain_of_.assign(n, kNone);
  place_.assign(n, kNone);
  for (uint32_t p = 0; p < n; ++p) {
    if (two(p)) continue;
    for (uint32_t k = first[p]; k < first[p + 1]; ++k) {
      uint32_t prev = p, cur = list[k];
      if (!two(cur) || chain_of_[cur] != kNone) continue;
      Chain c{p, 0, {}, {}, 0.0};
      while (two(cur) && chain_of_[cur] == kNone && cur != p) {
        c.length += step(prev, cur);
        c.nodes.push_back(cur);
        c.from_p.push_back(c.length);
        chain_of_[cur] = int32_t(chains_.size());
        const uint32_t next = list[first[cur]] != prev ? list[first[cur]] : list[first[cur] + 1];
        prev = cur;
        cur = next;
      }
      if (two(cur) || cur == p) {  // a ring or a loop: left as it was
        for (const uint32_t u : c.nodes) chain_of_[u] = kNone;
        continue;
      }
      c.length += step(prev, cur);
      c.q = cur;
      for (size_t i = 0; i < c.nodes.size(); ++i) place_[c.nodes[i]] = int32_t(i);
      chains_.push_back(std::move(c));
    }
  }
}

void SubgoalGraph::make_arcs(const std::vector<uint32_t>& first, const std::vector<uint32_t>& list) {
  const size_t n = cells_.size();
  first_.assign(n + 1, 0);
  for (uint32_t u = 0; u < n; ++u) {
    first_[u] = uint32_t(arcs_.size());
    for (uint32_t k = first[u]; k < first[u + 1]; ++k) {
      const uint32_t v = list[k];
      const int32_t c = chain_of_[v];
      if (chain_of_[u] != kNone || c == kNone) {
        arcs_.push_back({v, kNone, step(u, v)});
      } else {  // u ends chain c: over it to its other end
        const Chain& ch = chains_[size_t(c)];
        arcs_.push_back({ch.p == u ? ch.q : ch.p, c, ch.length});
      }
    }
  }
  first_[n] = uint32_t(arcs_.size());
}

size_t SubgoalGraph::bytes() const {
  size_t b = id_.size() * sizeof(int32_t) + cells_.size() * (sizeof(Cell) + 2 * sizeof(int32_t)) +
             first_.size() * sizeof(uint32_t) + arcs_.size() * sizeof(Arc);
  for (const Chain& c : chains_) b += sizeof(Chain) + c.nodes.size() * (sizeof(uint32_t) + sizeof(double));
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
      // The straight scans off the diagonal go no farther than the free cells of the one before:
      // a subgoal beyond is reached as fast through what stopped that scan.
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
