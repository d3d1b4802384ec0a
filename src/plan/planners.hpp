#pragma once
// Factories of the concrete planners (internal header).
#include <memory>

#include "gridnav/plan/planner.hpp"

namespace gridnav::plan::detail {

std::unique_ptr<GlobalPlanner> make_astar(const Grid& grid, const CostOptions& cost);
std::unique_ptr<GlobalPlanner> make_dijkstra(const Grid& grid, const CostOptions& cost);
std::unique_ptr<GlobalPlanner> make_jps(const Grid& grid);
std::unique_ptr<GlobalPlanner> make_jps_plus(const Grid& grid);
std::unique_ptr<GlobalPlanner> make_jps2(const Grid& grid);
std::unique_ptr<GlobalPlanner> make_jps2_plus(const Grid& grid);
std::unique_ptr<GlobalPlanner> make_subgoal(const Grid& grid);
std::unique_ptr<GlobalPlanner> make_improved_jps(const Grid& grid, const ImprovedJpsOptions& o);
std::unique_ptr<GlobalPlanner> make_bijps(const Grid& grid, const BiJpsOptions& o);

}  // namespace gridnav::plan::detail
