#pragma once
// A simple subgoal graph (Uras, Koenig and Hernández 2013), internal header: the subgoals are the
// free cells at the convex corners of the obstacles, and each is joined to the subgoals it can
// reach by an octile-length move pattern (k diagonal steps, then straight ones) that passes no
// other subgoal. A shortest grid path bends only at subgoals, so a search of this graph, with the
// start and the goal joined to it by the same scan, finds a shortest path (tested against
// Dijkstra and on every Moving AI query). The corridors are contracted for the search: a subgoal
// with exactly two neighbours lies on a chain between two others, and the search crosses a chain
// by one arc of the chain's length (a maze's bends are most of its subgoals).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "gridnav/core/grid.hpp"

namespace gridnav::plan::detail {

class SubgoalGraph {
 public:
  static constexpr int32_t kNone = -1;
  /// An arc of the search: to a neighbour (chain kNone), or over chain `chain` to its other end.
  struct Arc {
    uint32_t to;
    int32_t chain;
    double cost;  // [cells]
  };
  /// A run of subgoals with two neighbours each, between the subgoals p and q (not on it).
  struct Chain {
    uint32_t p, q;
    std::vector<uint32_t> nodes;  // from p's side
    std::vector<double> from_p;   // [cells] each node's distance from p along the chain
    double length;                // [cells] p to q
  };
  explicit SubgoalGraph(const Grid& grid);

  uint64_t revision() const { return revision_; }  // of the grid it was built on
  size_t bytes() const;
  size_t size() const { return cells_.size(); }  // subgoals
  size_t edges() const { return arcs_.size(); }
  /// The subgoal at c, or kNone (c must be on the map).
  int32_t id(Cell c) const { return id_[size_t(c.y) * size_t(width_) + size_t(c.x)]; }
  Cell cell(uint32_t id) const { return cells_[id]; }
  /// The arcs the search follows from subgoal `id`: arc(first(id)) .. arc(first(id + 1) - 1): a
  /// subgoal on a chain has its two neighbours, the others their neighbours off chains and an
  /// arc over each chain they end.
  uint32_t first(uint32_t id) const { return first_[id]; }
  const Arc& arc(uint32_t k) const { return arcs_[k]; }
  /// The chain subgoal `id` lies on (kNone: none) and its place in chain(c).nodes.
  int32_t chain_of(uint32_t id) const { return chain_of_[id]; }
  int32_t place_on_chain(uint32_t id) const { return place_[id]; }
  const Chain& chain(int32_t c) const { return chains_[size_t(c)]; }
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
  // Each subgoal's neighbours either way (a pattern is free both ways), sorted, as first / list.
  void neighbours(const std::vector<uint32_t>& out_first, const std::vector<uint32_t>& out,
                  std::vector<uint32_t>& first, std::vector<uint32_t>& list) const;
  // The chains of the graph (first / list: neighbours()), then the search's arcs.
  void contract(const std::vector<uint32_t>& first, const std::vector<uint32_t>& list);
  void make_arcs(const std::vector<uint32_t>& first, const std::vector<uint32_t>& list);
  double step(uint32_t a, uint32_t b) const;  // [cells] the octile distance between two subgoals

  const Grid& grid_;
  uint64_t revision_;
  int32_t width_, height_;
  std::vector<int32_t> id_;         // per cell: its subgoal, or kNone
  std::vector<Cell> cells_;         // per subgoal
  std::vector<uint16_t> clear_[4];  // per cell and cardinal direction
  std::vector<uint32_t> first_;     // per subgoal, and one past the last: into arcs_
  std::vector<Arc> arcs_;
  std::vector<int32_t> chain_of_, place_;  // per subgoal
  std::vector<Chain> chains_;
};

}  // namespace gridnav::plan::detail
