// The subgoal planner: A* on a simple subgoal graph (subgoal_graph.hpp), built on the first query
// that passes the endpoint checks and again on the first after the grid changed.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "jump_scanner.hpp"
#include "planners.hpp"
#include "search_common.hpp"
#include "subgoal_graph.hpp"

namespace gridnav::plan::detail {
namespace {

// The move pattern from a to b of octile length: k diagonal steps first (diagonal_first) or last.
// True when every step of it is legal.
bool h_path_free(const Grid& grid, Cell a, Cell b, bool diagonal_first) {
  const int sx = sign(b.x - a.x), sy = sign(b.y - a.y);
  const int32_t ax = std::abs(b.x - a.x), ay = std::abs(b.y - a.y), k = std::min(ax, ay);
  const int lx = ax > ay ? sx : 0, ly = ax > ay ? 0 : sy;  // the straight steps' direction
  Cell p = a;
  auto diagonals = [&]() {
    for (int32_t i = 0; i < k; ++i, p = {p.x + sx, p.y + sy}) {
      if (!diagonal_step_legal(grid, p, sx, sy)) return false;
    }
    return true;
  };
  auto straights = [&]() {
    for (int32_t i = 0; i < std::max(ax, ay) - k; ++i) {
      p = {p.x + lx, p.y + ly};
      if (grid.blocked(p)) return false;
    }
    return true;
  };
  return diagonal_first ? diagonals() && straights() : straights() && diagonals();
}

// The corner of the free pattern from a to b (a or b when it is one straight or diagonal line).
Cell h_corner(const Grid& grid, Cell a, Cell b) {
  const int sx = sign(b.x - a.x), sy = sign(b.y - a.y);
  const int32_t k = std::min(std::abs(b.x - a.x), std::abs(b.y - a.y));
  if (h_path_free(grid, a, b, true)) return {a.x + k * sx, a.y + k * sy};
  return {b.x - k * sx, b.y - k * sy};
}

class SubgoalPlanner final : public GlobalPlanner {
 public:
  explicit SubgoalPlanner(const Grid& grid) : grid_(grid), graph_(grid), open_(table_) {}
  std::string_view name() const override { return "subgoal"; }

  PlanResult plan(const PlanQuery& query) override {
    return graph_.plan(query, true, [&](PlanResult& result) {
      if (graph().revision() != sized_revision_) size_records();
      return search(query, result);
    });
  }

  Preprocessing preprocessing() const override { return graph_.info(); }

 private:
  const SubgoalGraph& graph() const { return *graph_.get(); }
  void size_records();
  PlanStatus search(const PlanQuery& query, PlanResult& result);
  void link_goal(Cell goal, uint32_t goal_node);
  void relax(uint32_t from, uint32_t to, Cell to_cell, Cell goal, PlanStats& stats);
  Cell node_cell(uint32_t node) const {
    return node < start_node_ ? graph().cell(node) : ends_[node - start_node_];
  }
  void trace_path(uint32_t goal_node, PlanResult& result) const;

  const Grid& grid_;
  Preprocessed<SubgoalGraph> graph_;
  uint64_t sized_revision_ = UINT64_MAX;  // the revision of the graph the records below are of
  NodeTable table_;
  OpenList<NodeTable> open_;
  uint32_t start_node_ = 0;           // the query's start and goal are the graph's last two nodes
  Cell ends_[2]{};                    // their cells
  std::vector<uint32_t> reach_;       // scratch: subgoals reachable from an end
  std::vector<uint32_t> goal_stamp_;  // per subgoal: the search that links it to the goal
  uint32_t search_ = 0;
};

void SubgoalPlanner::size_records() {
  sized_revision_ = graph().revision();
  start_node_ = uint32_t(graph().size());
  table_.resize(graph().size() + 2);
  goal_stamp_.assign(graph().size(), 0);
}

void SubgoalPlanner::link_goal(Cell goal, uint32_t goal_node) {
  if (++search_ == 0) {  // wrap: clear once every 2^32 searches
    std::fill(goal_stamp_.begin(), goal_stamp_.end(), 0);
    search_ = 1;
  }
  if (goal_node < start_node_) return;  // the goal is a subgoal: reached by the graph's edges
  reach_.clear();
  graph().reachable(goal, reach_);
  for (const uint32_t s : reach_) goal_stamp_[s] = search_;
}

void SubgoalPlanner::relax(uint32_t from, uint32_t to, Cell to_cell, Cell goal, PlanStats& stats) {
  if (table_.closed(to)) return;
  const Cell a = node_cell(from);
  const double g = table_.g(from) + octile(to_cell.x - a.x, to_cell.y - a.y);
  if (table_.seen(to) && !(g < table_.g(to) - kCostEpsilon)) return;
  table_.open(to, g, from);
  open_.push({g + octile(goal.x - to_cell.x, goal.y - to_cell.y), g, to, to});
  ++stats.generated;
}

PlanStatus SubgoalPlanner::search(const PlanQuery& query, PlanResult& result) {
  const Cell s = query.start, t = query.goal;
  if (s == t || h_path_free(grid_, s, t, true) || h_path_free(grid_, s, t, false)) {
    result.waypoints = {s, h_corner(grid_, s, t), t};  // as short as any path can be
    complete_path(result);
    result.waypoints = turning_points(result.cells);
    return PlanStatus::Ok;
  }
  ends_[0] = s, ends_[1] = t;
  const uint32_t start = graph().id(s) >= 0 ? uint32_t(graph().id(s)) : start_node_;
  const uint32_t goal = graph().id(t) >= 0 ? uint32_t(graph().id(t)) : start_node_ + 1;
  link_goal(t, goal);
  table_.new_search();
  open_.clear();
  table_.open(start, 0.0, kNoParent);
  open_.push({octile(t.x - s.x, t.y - s.y), 0.0, start, start});
  const Deadline deadline(query);
  while (!open_.empty()) {
    const auto e = open_.pop();
    table_.close(e.node);
    ++result.stats.expanded;
    if (query.record_expanded) result.expanded_cells.push_back(node_cell(e.node));
    if (e.node == goal) {
      trace_path(goal, result);
      return PlanStatus::Ok;
    }
    if (result.stats.expanded % Deadline::kPollEvery == 0) {
      if (const PlanStatus p = deadline.poll(); p != PlanStatus::Ok) return p;
    }
    if (e.node == start_node_) {  // the start off the graph: its scan
      reach_.clear();
      graph().reachable(s, reach_);
      for (const uint32_t n : reach_) relax(e.node, n, graph().cell(n), t, result.stats);
      continue;
    }
    for (uint32_t k = graph().first(e.node); k < graph().first(e.node + 1); ++k) {
      const uint32_t n = graph().targets()[k];
      relax(e.node, n, graph().cell(n), t, result.stats);
    }
    if (goal == start_node_ + 1 && goal_stamp_[e.node] == search_) relax(e.node, goal, t, t, result.stats);
  }
  return PlanStatus::NoPath;
}

void SubgoalPlanner::trace_path(uint32_t goal_node, PlanResult& result) const {
  std::vector<Cell> nodes;
  for (uint32_t n = goal_node; n != kNoParent; n = table_.parent(n)) nodes.push_back(node_cell(n));
  std::reverse(nodes.begin(), nodes.end());
  result.waypoints.clear();
  for (size_t i = 0; i < nodes.size(); ++i) {
    if (i > 0) result.waypoints.push_back(h_corner(grid_, nodes[i - 1], nodes[i]));
    result.waypoints.push_back(nodes[i]);
  }
  complete_path(result);
  result.waypoints = turning_points(result.cells);
}

}  // namespace

std::unique_ptr<GlobalPlanner> make_subgoal(const Grid& grid) {
  return std::make_unique<SubgoalPlanner>(grid);
}

}  // namespace gridnav::plan::detail
