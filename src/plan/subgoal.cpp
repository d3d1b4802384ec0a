// The subgoal planner: A* on a simple subgoal graph (subgoal_graph.hpp), built on the first query
// that passes the endpoint checks and again on the first after the grid changed.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <utility>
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
  void link_goal(Cell goal);
  void offer_goal_link(uint32_t node, double cost, int32_t chain, int32_t place);
  void expand(uint32_t node, Cell start, Cell goal, PlanStats& stats);
  // Node `to` (at cell b) reached from `from` at cost g(from) + cost, over `chain` (or none).
  bool relax(uint32_t from, uint32_t to, Cell b, double cost, int32_t chain, Cell goal, PlanStats& stats);
  Cell node_cell(uint32_t node) const {
    return node < start_node_ ? graph().cell(node) : ends_[node - start_node_];
  }
  // The subgoals of chain c from the end `from` (the node before them) up to place `to`.
  void chain_cells(int32_t c, uint32_t from, int32_t to, std::vector<Cell>& out) const;
  void trace_path(PlanResult& result) const;

  const Grid& grid_;
  Preprocessed<SubgoalGraph> graph_;
  uint64_t sized_revision_ = UINT64_MAX;  // the revision of the graph the records below are of
  NodeTable table_;
  OpenList<NodeTable> open_;
  uint32_t start_node_ = 0;      // the query's start and goal are the graph's last two nodes
  Cell ends_[2]{};               // their cells
  std::vector<uint32_t> reach_;  // scratch: subgoals reachable from an end
  std::vector<int32_t> via_;     // per node: the chain its parent reached it over (kNone: none)
  // Per subgoal, for the search stamped in goal_stamp_: the cost on to the goal, and over which
  // chain to which place on it (kNone: straight to the goal).
  std::vector<uint32_t> goal_stamp_;
  std::vector<double> goal_cost_;
  std::vector<std::pair<int32_t, int32_t>> goal_via_;
  std::pair<int32_t, int32_t> reached_goal_via_{SubgoalGraph::kNone, 0};  // the goal's, as relaxed
  uint32_t search_ = 0;
  int64_t work_ = 0;  // this search's expansions and the subgoals of the chains it crossed
};

void SubgoalPlanner::size_records() {
  sized_revision_ = graph().revision();
  start_node_ = uint32_t(graph().size());
  table_.resize(graph().size() + 2);
  via_.assign(graph().size() + 2, SubgoalGraph::kNone);
  goal_stamp_.assign(graph().size(), 0);
  goal_cost_.assign(graph().size(), 0.0);
  goal_via_.assign(graph().size(), {SubgoalGraph::kNone, 0});
}

void SubgoalPlanner::offer_goal_link(uint32_t node, double cost, int32_t chain, int32_t place) {
  if (goal_stamp_[node] == search_ && !(cost < goal_cost_[node] - kCostEpsilon)) return;
  goal_stamp_[node] = search_;
  goal_cost_[node] = cost;
  goal_via_[node] = {chain, place};
}

void SubgoalPlanner::link_goal(Cell goal) {
  // The subgoals the goal's scan reaches (and the goal itself, when it is one) lead to it; those
  // on a chain, through the chain's ends too (the search steps over chains).
  if (++search_ == 0) {  // wrap: clear once every 2^32 searches
    std::fill(goal_stamp_.begin(), goal_stamp_.end(), 0);
    search_ = 1;
  }
  reach_.clear();
  graph().reachable(goal, reach_);
  if (graph().id(goal) != SubgoalGraph::kNone) reach_.push_back(uint32_t(graph().id(goal)));
  for (const uint32_t r : reach_) {
    const Cell c = graph().cell(r);
    const double last = octile(goal.x - c.x, goal.y - c.y);
    offer_goal_link(r, last, SubgoalGraph::kNone, 0);
    const int32_t k = graph().chain_of(r);
    if (k == SubgoalGraph::kNone) continue;
    const SubgoalGraph::Chain& ch = graph().chain(k);
    const int32_t at = graph().place_on_chain(r);
    offer_goal_link(ch.p, ch.from_p[size_t(at)] + last, k, at);
    offer_goal_link(ch.q, ch.length - ch.from_p[size_t(at)] + last, k, at);
  }
}

bool SubgoalPlanner::relax(uint32_t from, uint32_t to, Cell b, double cost, int32_t chain, Cell goal,
                           PlanStats& stats) {
  if (table_.closed(to)) return false;
  const double g = table_.g(from) + cost;
  if (table_.seen(to) && !(g < table_.g(to) - kCostEpsilon)) return false;
  table_.open(to, g, from);
  via_[to] = chain;
  open_.push({g + octile(goal.x - b.x, goal.y - b.y), g, to, to});
  ++stats.generated;
  return true;
}

void SubgoalPlanner::expand(uint32_t node, Cell start, Cell goal, PlanStats& stats) {
  const Cell here = node_cell(node);
  if (node == start_node_) {  // the start off the graph: its scan
    reach_.clear();
    graph().reachable(start, reach_);
    for (const uint32_t n : reach_) {
      const Cell c = graph().cell(n);
      relax(node, n, c, octile(c.x - here.x, c.y - here.y), SubgoalGraph::kNone, goal, stats);
    }
    return;
  }
  ++work_;
  for (uint32_t k = graph().first(node); k < graph().first(node + 1); ++k) {
    const SubgoalGraph::Arc& a = graph().arc(k);
    if (a.chain != SubgoalGraph::kNone) work_ += int64_t(graph().chain(a.chain).nodes.size());
    relax(node, a.to, graph().cell(a.to), a.cost, a.chain, goal, stats);
  }
  if (goal_stamp_[node] == search_ &&
      relax(node, start_node_ + 1, goal, goal_cost_[node], SubgoalGraph::kNone, goal, stats))
    reached_goal_via_ = goal_via_[node];
}

PlanStatus SubgoalPlanner::search(const PlanQuery& query, PlanResult& result) {
  const Cell s = query.start, t = query.goal;
  if (s == t || h_path_free(grid_, s, t, true) || h_path_free(grid_, s, t, false)) {
    result.waypoints = {s, h_corner(grid_, s, t), t};  // as short as any path can be
    complete_path(result);
    result.waypoints = turning_points(result.cells);
    return PlanStatus::Ok;
  }
  // Polled before the goal's scan and after it (on a wide open map the scan is the work), then
  // every kPollEvery expansions and subgoals of the chains crossed.
  const Deadline deadline(query);
  if (const PlanStatus p = deadline.poll(); p != PlanStatus::Ok) return p;
  ends_[0] = s, ends_[1] = t;
  const uint32_t start = graph().id(s) >= 0 ? uint32_t(graph().id(s)) : start_node_;
  const uint32_t goal = start_node_ + 1;
  link_goal(t);
  if (const PlanStatus p = deadline.poll(); p != PlanStatus::Ok) return p;
  table_.new_search();
  open_.clear();
  table_.open(start, 0.0, kNoParent);
  via_[start] = SubgoalGraph::kNone;
  open_.push({octile(t.x - s.x, t.y - s.y), 0.0, start, start});
  work_ = 0;
  int64_t next_poll = Deadline::kPollEvery;
  while (!open_.empty()) {
    const auto e = open_.pop();
    table_.close(e.node);
    ++result.stats.expanded;
    if (query.record_expanded) result.expanded_cells.push_back(node_cell(e.node));
    if (e.node == goal) {
      trace_path(result);
      return PlanStatus::Ok;
    }
    if (work_ >= next_poll) {  // a chain counts its subgoals: it stands for a corridor's bends
      next_poll = work_ + Deadline::kPollEvery;
      if (const PlanStatus p = deadline.poll(); p != PlanStatus::Ok) return p;
    }
    expand(e.node, s, t, result.stats);
  }
  return PlanStatus::NoPath;
}

void SubgoalPlanner::chain_cells(int32_t c, uint32_t from, int32_t to, std::vector<Cell>& out) const {
  const SubgoalGraph::Chain& ch = graph().chain(c);
  const int32_t n = int32_t(ch.nodes.size());
  if (ch.p == from) {
    for (int32_t i = 0; i <= to; ++i) out.push_back(graph().cell(ch.nodes[size_t(i)]));
  } else {
    for (int32_t i = n - 1; i >= to; --i) out.push_back(graph().cell(ch.nodes[size_t(i)]));
  }
}

void SubgoalPlanner::trace_path(PlanResult& result) const {
  std::vector<uint32_t> nodes;
  for (uint32_t n = start_node_ + 1; n != kNoParent; n = table_.parent(n)) nodes.push_back(n);
  std::reverse(nodes.begin(), nodes.end());
  std::vector<Cell> cells;  // the subgoals passed, chains put back
  for (size_t i = 0; i < nodes.size(); ++i) {
    const bool last = i + 1 == nodes.size();
    const int32_t c = last ? reached_goal_via_.first : via_[nodes[i]];
    if (c != SubgoalGraph::kNone) {
      const int32_t to = last                                 ? reached_goal_via_.second
                         : graph().chain(c).p == nodes[i - 1] ? int32_t(graph().chain(c).nodes.size()) - 1
                                                              : 0;
      chain_cells(c, nodes[i - 1], to, cells);
    }
    cells.push_back(node_cell(nodes[i]));
  }
  result.waypoints.clear();
  for (size_t i = 0; i < cells.size(); ++i) {
    if (i > 0) result.waypoints.push_back(h_corner(grid_, cells[i - 1], cells[i]));
    result.waypoints.push_back(cells[i]);
  }
  complete_path(result);
  result.waypoints = turning_points(result.cells);
}

}  // namespace

std::unique_ptr<GlobalPlanner> make_subgoal(const Grid& grid) {
  return std::make_unique<SubgoalPlanner>(grid);
}

}  // namespace gridnav::plan::detail
