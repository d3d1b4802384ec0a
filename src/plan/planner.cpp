#include "gridnav/plan/planner.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "gridnav/core/param_table.hpp"
#include "planners.hpp"
#include "search_common.hpp"

namespace gridnav::plan {

std::string_view to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::Ok:
      return "ok";
    case PlanStatus::StartOutOfBounds:
      return "start_out_of_bounds";
    case PlanStatus::GoalOutOfBounds:
      return "goal_out_of_bounds";
    case PlanStatus::StartOccupied:
      return "start_occupied";
    case PlanStatus::GoalOccupied:
      return "goal_occupied";
    case PlanStatus::NoPath:
      return "no_path";
    case PlanStatus::Timeout:
      return "timeout";
    case PlanStatus::Cancelled:
      return "cancelled";
  }
  return "unknown";
}

const std::vector<std::string>& planner_names() {
  static const std::vector<std::string> names{"dijkstra", "astar", "jps",       "jps-improved", "bijps",
                                              "jps-plus", "jps2",  "jps2-plus", "subgoal"};
  return names;
}

bool uses_costs(std::string_view planner) { return planner == "astar" || planner == "dijkstra"; }

namespace {

void check_costs(const Grid& grid, const CostOptions& cost) {
  if (!std::isfinite(cost.travel_multiplier) || cost.travel_multiplier < 0.0) {
    throw std::invalid_argument("the cost travel_multiplier must be a finite number >= 0");
  }
  if (cost.costmap && (cost.costmap->width() != grid.width() || cost.costmap->height() != grid.height())) {
    throw std::invalid_argument("the costmap (" + std::to_string(cost.costmap->width()) + " x " +
                                std::to_string(cost.costmap->height()) + ") is not the grid's size (" +
                                std::to_string(grid.width()) + " x " + std::to_string(grid.height()) + ")");
  }
}

}  // namespace

void ImprovedJpsOptions::validate() const {
  if (!(weight_scale >= 0.0 && weight_scale <= 10.0))  // NaN too
    throw std::invalid_argument("weight_scale must be in [0, 10], got " + number_text(weight_scale));
}

std::unique_ptr<GlobalPlanner> make_planner(std::string_view name, const Grid& grid,
                                            const PlannerOptions& options) {
  if (grid.empty()) throw std::invalid_argument("make_planner: the grid is empty");
  check_costs(grid, options.cost);
  if (name == "dijkstra") return detail::make_dijkstra(grid, options.cost);
  if (name == "astar") return detail::make_astar(grid, options.cost);
  if (name == "jps") return detail::make_jps(grid);
  if (name == "jps-plus") return detail::make_jps_plus(grid);
  if (name == "jps2") return detail::make_jps2(grid);
  if (name == "jps2-plus") return detail::make_jps2_plus(grid);
  if (name == "subgoal") return detail::make_subgoal(grid);
  if (name == "jps-improved") {
    options.improved.validate();
    return detail::make_improved_jps(grid, options.improved);
  }
  if (name == "bijps") return detail::make_bijps(grid, options.bijps);
  std::string known;
  for (const auto& n : planner_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown planner '" + std::string(name) + "' (known: " + known + ")");
}

double path_length(const std::vector<Cell>& cells) {
  int64_t straight = 0, diagonal = 0;
  for (size_t i = 1; i < cells.size(); ++i) {
    const int ax = std::abs(cells[i].x - cells[i - 1].x);
    const int ay = std::abs(cells[i].y - cells[i - 1].y);
    if (ax != 0 && ay != 0) {
      diagonal += std::max(ax, ay);
    } else {
      straight += ax + ay;
    }
  }
  return double(straight) + detail::kSqrt2 * double(diagonal);
}

bool path_is_valid(const Grid& grid, const std::vector<Cell>& cells, Cell start, Cell goal,
                   std::string* why) {
  auto fail = [&](const std::string& reason) {
    if (why != nullptr) *why = reason;
    return false;
  };
  auto str = [](Cell c) { return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")"; };
  if (cells.empty()) return fail("the path is empty");
  if (cells.front() != start) return fail("the path starts at " + str(cells.front()));
  if (cells.back() != goal) return fail("the path ends at " + str(cells.back()));
  for (size_t i = 0; i < cells.size(); ++i) {
    const Cell c = cells[i];
    if (!grid.passable(c)) return fail("cell " + str(c) + " is blocked or outside the map");
    if (i == 0) continue;
    const Cell p = cells[i - 1];
    const int dx = c.x - p.x, dy = c.y - p.y;
    if (std::abs(dx) > 1 || std::abs(dy) > 1 || (dx == 0 && dy == 0)) {
      return fail("move " + str(p) + " -> " + str(c) + " is not to a neighbour");
    }
    if (dx != 0 && dy != 0 && (grid.blocked(p.x + dx, p.y) || grid.blocked(p.x, p.y + dy))) {
      return fail("move " + str(p) + " -> " + str(c) + " cuts a corner");
    }
  }
  return true;
}

}  // namespace gridnav::plan
