#pragma once
// A simple subgoal graph (Uras, Koenig and Hernández 2013), internal header: the subgoals are the
// free cells at the convex corners of the obstacles, and each is joined to the subgoals it can
// reach by an octile-length move pattern (k diagonal steps, then straight ones) that passes no
// other subgoal. A shortest grid path bends only at subgoals, so a search of this graph, with the
// start and the goal joined to it by the same scan, finds a shortest path (tested against
// Dijkstra and on every Moving AI query).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "gridnav/core/grid.hpp"

namespace gridnav::plan::detail {

class SubgoalGraph {
 public:
  static constexpr int32_t kNone = -1;
  explicit SubgoalGraph(const Grid& grid);

  uint64_t revision() const { return revision_; }  // of the grid it was built on
  size_t bytes() const;
  size_t size() const { return cells_.size(); }  // subgoals
  size_t edges() const { return targets_.size(); }
  /// The subgoal at c, or kNone (c must be on the map).
  int32_t id(Cell c) const { return id_[size_t(c.y) * size_t(width_) + size_t(c.x)]; }
  Cell cell(uint32_t id) const { return cells_[id]; }
  /// The subgoals subgoal `id` is joined to: targets()[first(id)] .. targets()[first(id + 1) - 1].
  uint32_t first(uint32_t id) const { return first_[id]; }
  const std::vector<uint32_t>& targets() const { return targets_; }
  /// Appends to `out` the subgoals reachable from the free cell c by k diagonal steps and then
  /// straight ones passing no other subgoal (the scan that made the edges; c itself not listed).
  void reachable(Cell c, std::vector<uint32_t>& out) const;

 private:
  bool corner(int32_t x, int32_t y) const;
  void measure_clearances();
  // [steps] free cells from c in cardinal direction dir (0: +x, 1: -x, 2: +y, 3: -y) before an
  // obstacle, the map's edge or a subgoal.
  int32_t clearance(Cell c, int dir) const {
    return clear_[size_t(dir)][size_t(c.y) * size_t(width_) + size_t(c.x)];
  }
  // The subgoal the straight scan from c in dir ends at, if it is one within `limit` steps.
  void straight_hit(Cell c, int dir, int32_t limit, std::vector<uint32_t>& out) const;

  const Grid& grid_;
  uint64_t revision_;
  int32_t width_, height_;
  std::vector<int32_t> id_;         // per cell: its subgoal, or kNone
  std::vector<Cell> cells_;         // per subgoal
  std::vector<uint16_t> clear_[4];  // per cell and cardinal direction
  std::vector<uint32_t> first_;     // per subgoal, and one past the last
  std::vector<uint32_t> targets_;   // the edges' ends, subgoal by subgoal
};

}  // namespace gridnav::plan::detail
