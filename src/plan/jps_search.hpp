#pragma once
// One Jump Point Search, steppable, shared by jps, jps-improved and bijps (internal header).
#include <cstdint>
#include <vector>

#include "gridnav/plan/planner.hpp"
#include "jump_scanner.hpp"
#include "jump_table.hpp"
#include "search_common.hpp"

namespace gridnav::plan::detail {

/// What varies between the JPS family's searches.
struct JpsConfig {
  bool quadrant_pruning = false;         // SPEC 2.3 filter on forced and start successors
  WeightForm weight = WeightForm::None;  // SPEC 2.2 weight on h
  double weight_scale = 1.0;             // k: the weight's varying part scaled
  BaseHeuristic heuristic = BaseHeuristic::Octile;
  bool defer_pruned = false;  // pruned directions wait; the open list empty, resumed unpruned
  bool reopen = false;        // reopen closed nodes reached more cheaply
  double turn_penalty = 0.0;  // [cells] per direction change (bijps)
  /// JPS2 (Harabor and Grastien 2014): a diagonal jump pushes no intermediate jump point; the
  /// straight jump points found from each diagonal cell are pushed with the node as parent (an
  /// edge of a diagonal leg, then a straight one), and the diagonal goes on.
  bool elide_diagonal = false;
};

class JpsSearch {
 public:
  enum class Step { Expanded, ReachedTarget, Exhausted };

  explicit JpsSearch(const Grid& grid);
  /// Jumps by the table's precomputed distances from now on (jps-plus), or by scanning the grid
  /// (nullptr, the default); the answers are the same.
  void use_table(const JumpTable* table) { jumps_ = table; }

  /// Starts a search from `source` to `target`; the heuristic aims at `target` until aim() moves it.
  /// When `record` is given, every expanded node is appended to it.
  void begin(Cell source, Cell target, const JpsConfig& config, std::vector<Cell>* record = nullptr);
  /// Pops and expands one node.
  Step step();
  /// Moves the heuristic's aim (bijps aims at the other search's latest node); entries already on
  /// the open list keep their keys.
  void aim(Cell c) { aim_ = c; }

  /// The node expanded by the last step().
  Cell last() const { return last_; }
  bool closed(Cell c) const {
    const uint32_t slot = table_.find(uint32_t(grid_.index(c.x, c.y)));
    return slot != SparseNodeTable::kNone && table_.at(slot).closed;
  }
  /// The jump points from the source to c (c must have been reached).
  std::vector<Cell> chain(Cell c) const;

  int64_t expanded = 0;
  int64_t generated = 0;
  int64_t scanned = 0;
  int64_t deferred_expanded = 0;  // nodes expanded again in their deferred directions (resumed)

 private:
  double key(Cell c, double g) const;
  void relax(uint32_t from_node, Cell to, double g_new);
  /// The directions to jump from n (reached from parent); those the quadrant filter prunes go
  /// to `pruned` as a bit mask of kAll's order.
  int successor_directions(Cell n, uint32_t parent, int (&dirs)[8][2], uint8_t& pruned) const;
  /// Jumps from node n (with cost g) in each direction of `dirs`, relaxing what it reaches.
  void jump_from(Cell n, uint32_t node, uint32_t parent, double g, const int (&dirs)[8][2], int count);
  /// elide_diagonal: the diagonal (dx, dy) from node n, each straight jump point off it relaxed
  /// from n.
  void jump_diagonal_elided(Cell n, uint32_t node, double g, int dx, int dy);
  bool jump(Cell from, int dx, int dy, Cell& out) {
    return jumps_ ? jumps_->jump(from, dx, dy, target_, out, scanned)
                  : scanner_.jump(from, dx, dy, target_, out, scanned);
  }
  /// With defer_pruned, when the open list is empty: turns the pruning off for the rest of the
  /// search and jumps every deferred direction. False when that reaches nothing new.
  bool resume_deferred();

  const Grid& grid_;
  JumpScanner scanner_;
  const JumpTable* jumps_ = nullptr;
  SparseNodeTable table_;
  OpenList<SparseNodeTable> open_;
  JpsConfig config_;
  Cell source_, target_, aim_, last_;
  double beta_ = 0.0;  // |source - target|, for the weight
  std::vector<Cell>* record_ = nullptr;
  struct Deferred {
    uint32_t node;
    uint8_t directions;  // bits of kAll's order
  };
  std::vector<Deferred> deferred_;
};

/// Runs `search` from query.start to query.goal to its end, polling `deadline`; on success fills
/// result's path. The search's statistics are added to result.stats.
PlanStatus run_search(JpsSearch& search, const PlanQuery& query, const JpsConfig& config,
                      const Deadline& deadline, PlanResult& result);

}  // namespace gridnav::plan::detail
