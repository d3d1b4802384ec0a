#pragma once
// One interface for every global planner, and one result type.
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "gridnav/core/costmap.hpp"
#include "gridnav/core/enum_names.hpp"
#include "gridnav/core/grid.hpp"
#include "gridnav/core/types.hpp"

namespace gridnav::plan {

/// How a search ended. Names follow nav2's planner exceptions.
enum class PlanStatus {
  Ok,
  StartOutOfBounds,
  GoalOutOfBounds,
  StartOccupied,
  GoalOccupied,
  NoPath,
  Timeout,
  Cancelled,
};

/// "ok", "start_out_of_bounds", ... (stable: scripts read it from --json output).
std::string_view to_string(PlanStatus status);

/// One planning request on the planner's grid.
struct PlanQuery {
  Cell start;
  Cell goal;
  /// Wall-time budget for the search; zero means none.
  std::chrono::microseconds time_budget{0};
  /// Polled every few expansions; returning true ends the search with Cancelled.
  std::function<bool()> cancel;
  /// Keep the expanded nodes, in the order they were expanded, in PlanResult::expanded_cells
  /// (for pictures; off, a search allocates nothing for them).
  bool record_expanded = false;
};

/// Search statistics, as SPEC section 2 defines them.
struct PlanStats {
  int64_t expanded = 0;    // nodes popped from the open list (stale duplicates not counted)
  int64_t generated = 0;   // nodes pushed onto the open list
  int64_t scanned = 0;     // cells touched by jump scans (JPS family; 0 for A*, Dijkstra, jps-plus, subgoal)
  double length = 0.0;     // path length [cells], exact: straight + sqrt(2) * diagonal moves
  int32_t turns = 0;       // direction changes along the path
  double search_us = 0.0;  // wall time of the search alone [us]
  /// [us] jps-plus, jps2-plus, subgoal: building the jump table or the subgoal graph before this
  /// query (its first query past the endpoint checks, and the first after the grid changed); not
  /// in search_us. 0 for the others.
  double preprocess_us = 0.0;
  size_t preprocess_bytes = 0;  // the memory of the table or graph it searched (0 for the others)
  bool fallback = false;        // a fallback search ran (jps-improved: pruning off; bijps: plain JPS)
  int32_t searches = 1;         // searches run, fallbacks included
  /// The path's cost: its length [cells], or with a costmap (A*, Dijkstra) the sum over its moves
  /// of length (1 + travel_multiplier cost / 252).
  double cost = 0.0;
};

/// The answer: a status, the path (jump points and every cell) and statistics.
struct PlanResult {
  PlanStatus status = PlanStatus::NoPath;
  /// Turning points from start to goal (for JPS: the jump points on the path). Consecutive
  /// waypoints are joined by a straight or a 45-degree line of free cells.
  std::vector<Cell> waypoints;
  /// Every cell from start to goal, 8-connected, no corner cut.
  std::vector<Cell> cells;
  PlanStats stats;
  /// With PlanQuery::record_expanded: every node popped from the open list, in order, fallback
  /// searches included (for the JPS family these are jump points; for bijps both directions).
  std::vector<Cell> expanded_cells;
  bool ok() const { return status == PlanStatus::Ok; }
};

/// What a preprocessed planner (jps-plus, jps2-plus, subgoal) has built for its grid so far.
struct Preprocessing {
  int builds = 0;        // tables built: the first, and one each time the grid had changed
  double last_us = 0.0;  // [us] the latest build's wall time
  size_t bytes = 0;      // the tables' memory now
  bool current = false;  // the tables are of the grid as it is now
};

/// A global planner bound to one grid; its working memory is reused across queries.
/// plan() never throws for a query: every expected outcome is a status.
class GlobalPlanner {
 public:
  virtual ~GlobalPlanner() = default;
  virtual std::string_view name() const = 0;
  virtual PlanResult plan(const PlanQuery& query) = 0;
  /// A preprocessed planner's tables (all zero for an online one).
  virtual Preprocessing preprocessing() const { return {}; }
};

/// Heuristic weight of SPEC 2.2: w = 1 + sin(min(alpha/beta, pi/2)) and its variants.
enum class WeightForm { OnePlusSine, Sine, Linear, None };
enum class BaseHeuristic { Euclidean, Octile };

inline constexpr EnumNames<WeightForm, 4> kWeightFormNames{{{WeightForm::OnePlusSine, "one-plus-sine"},
                                                            {WeightForm::Sine, "sine"},
                                                            {WeightForm::Linear, "linear"},
                                                            {WeightForm::None, "none"}}};
inline constexpr EnumNames<BaseHeuristic, 2> kBaseHeuristicNames{
    {{BaseHeuristic::Euclidean, "euclidean"}, {BaseHeuristic::Octile, "octile"}}};
inline const char* to_string(WeightForm w) { return enum_name(kWeightFormNames, w); }
inline const char* to_string(BaseHeuristic h) { return enum_name(kBaseHeuristicNames, h); }
/// Throws std::invalid_argument "must be one-plus-sine, sine, linear or none, got '...'".
inline WeightForm parse_weight_form(std::string_view name, const std::string& what = "") {
  return enum_parse(kWeightFormNames, name, what);
}
/// Throws std::invalid_argument "must be euclidean or octile, got '...'".
inline BaseHeuristic parse_base_heuristic(std::string_view name, const std::string& what = "") {
  return enum_parse(kBaseHeuristicNames, name, what);
}

/// k chosen by the README's rule (measured by `gridnav paper`, section "The sine weight's scale
/// k"), the default; 1 is the literal reading of the paper, reported beside it.
inline constexpr double kRuleWeightScale = 0.4;
inline constexpr double kLiteralWeightScale = 1.0;

/// Options of jps-improved; each improvement can be switched alone for an ablation.
struct ImprovedJpsOptions {
  bool quadrant_pruning = true;                 // SPEC 2.3
  WeightForm weight = WeightForm::OnePlusSine;  // SPEC 2.2
  /// k, the scale of the weight's varying part (SPEC 2.2; the equation is lost in the paper's
  /// text, so its scale is free): w = 1 + k sin(min(alpha / beta, pi / 2)) (Linear: 1 + k ratio,
  /// Sine: k sin). 1 is the literal reading; 0 leaves the base heuristic alone. In [0, 10].
  /// The default is the README's rule (the largest k of 0, 0.1, .., 1 whose mean length ratio on
  /// the Moving AI sets stays below 1.01): kRuleWeightScale.
  double weight_scale = kRuleWeightScale;
  /// Throws std::invalid_argument "weight_scale must be in [0, 10], got ..." for a bad k.
  void validate() const;
  BaseHeuristic heuristic = BaseHeuristic::Euclidean;  // SPEC 2.2: the paper's Euclidean h
  /// Reopen a closed node when a cheaper route to it is found (the weighted heuristic is not
  /// consistent, so this can happen).
  bool reopen = true;
  /// Complete through the fallback: when the pruned search fails, search again with pruning off,
  /// then with plain JPS. Off: answer NoPath where the pruned search failed.
  bool fallback = true;
  /// [ours] Another reading of the pruning (SPEC 2.3): the pruned directions are deferred, not
  /// dropped. When the open list runs empty, the search resumes: every deferred direction is
  /// jumped and nothing is pruned from then on. One search, complete, no fallback; it expands what
  /// the fallback does without starting again (README: measured, with two readings not kept).
  bool defer_pruned = false;
};

/// Options of the bidirectional JPS baseline (SPEC 2.4).
struct BiJpsOptions {
  double turn_penalty = 0.5;  // [cells] added per direction change
  /// When one open list empties before the fronts meet (a convergence failure), run plain JPS.
  bool fallback = true;
};

/// Costs for A* and Dijkstra, in the manner of nav2 Smac 2D's cost_travel_multiplier: a move of
/// length L (1 or sqrt 2 cells) onto a cell of cost c costs L (1 + travel_multiplier min(c, 252) /
/// 252); the octile heuristic stays admissible. The cells the planner may not enter are the
/// grid's (give it costmap.lethal(...)). The JPS family ignores the costs: its pruning needs
/// uniform costs; it plans on the grid it is given.
struct CostOptions {
  const Costmap* costmap = nullptr;  // the grid's size; must outlive the planner; none: uniform
  double travel_multiplier = 2.0;    // nav2 Smac 2D's default
};

/// Every planner's options in one place, for make_planner().
struct PlannerOptions {
  ImprovedJpsOptions improved;
  BiJpsOptions bijps;
  CostOptions cost;
};

/// True for the planners that read CostOptions (astar, dijkstra).
bool uses_costs(std::string_view planner);

/// The names make_planner() accepts: dijkstra, astar, jps, jps-improved, bijps, jps-plus, jps2,
/// jps2-plus, subgoal.
const std::vector<std::string>& planner_names();

/// Throws std::invalid_argument naming the accepted planners for an unknown name, and for a
/// costmap of another size than the grid or a travel_multiplier that is not finite and >= 0.
/// The grid must outlive the planner; after changing it, make a new planner (jps-plus, jps2-plus
/// and subgoal, whose tables or graph would be out of date, rebuild them themselves on their next
/// query: Grid::revision()).
std::unique_ptr<GlobalPlanner> make_planner(std::string_view name, const Grid& grid,
                                            const PlannerOptions& options = {});

/// Length of a cell path [cells]: straight moves + sqrt(2) * diagonal moves, counted exactly.
double path_length(const std::vector<Cell>& cells);

/// True when the path starts at `start`, ends at `goal`, and every move is to one of the 8
/// neighbours, onto a free cell, without cutting a corner. `why` (optional) receives the reason.
bool path_is_valid(const Grid& grid, const std::vector<Cell>& cells, Cell start, Cell goal,
                   std::string* why = nullptr);

}  // namespace gridnav::plan
