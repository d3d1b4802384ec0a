// A* with the octile heuristic, and Dijkstra (the same search with h = 0); both with or without
// a costmap's costs.
#include <algorithm>

#include "planners.hpp"
#include "search_common.hpp"

namespace gridnav::plan::detail {
namespace {

class AStarPlanner final : public GlobalPlanner {
 public:
  AStarPlanner(const Grid& grid, bool heuristic, const CostOptions& cost)
      : grid_(grid), heuristic_(heuristic), cost_(cost), open_(table_) {
    const auto s = int64_t(grid.stride());
    // E, N, W, S, then NE, NW, SW, SE; diagonal i uses orthogonals kSideA[i] and kSideB[i].
    const int64_t off[8] = {1, s, -1, -s, s + 1, s - 1, -s - 1, -s + 1};
    for (int i = 0; i < 8; ++i) offset_[i] = off[i];
  }

  std::string_view name() const override { return heuristic_ ? "astar" : "dijkstra"; }

  PlanResult plan(const PlanQuery& query) override {
    return timed_plan(grid_, query, [&](PlanResult& r) { return search(query, r); });
  }

 private:
  static constexpr int kDx[8] = {1, 0, -1, 0, 1, -1, -1, 1};
  static constexpr int kDy[8] = {0, 1, 0, -1, 1, 1, -1, -1};
  static constexpr int kSideA[8] = {0, 0, 0, 0, 0, 2, 2, 0};  // the x-move orthogonal
  static constexpr int kSideB[8] = {0, 0, 0, 0, 1, 1, 3, 3};  // the y-move orthogonal

  // 1 + travel_multiplier min(c, 252) / 252 for each cell, by padded index.
  static std::vector<float> step_factors(const Grid& grid, const CostOptions& cost) {
    std::vector<float> f(grid.padded_size(), 1.0f);
    for (int32_t y = 0; y < grid.height(); ++y) {
      for (int32_t x = 0; x < grid.width(); ++x) {
        const int c = std::min<int>(cost.costmap->cost(x, y), kInscribedCost - 1);
        f[grid.index(x, y)] = float(1.0 + cost.travel_multiplier * c / double(kInscribedCost - 1));
      }
    }
    return f;
  }

  double step(int direction, uint32_t to) const {
    const double length = direction < 4 ? 1.0 : kSqrt2;
    return step_factor_.empty() ? length : length * step_factor_[to];
  }

  double h(int32_t x, int32_t y, Cell goal) const {
    return heuristic_ ? octile(goal.x - x, goal.y - y) : 0.0;
  }

  // The per-cell records and step costs, made by the first query that passes its endpoint checks
  // (a planner whose queries all fail them allocates nothing per cell).
  void prepare() {
    if (prepared_) return;
    table_.resize(grid_.padded_size());
    if (cost_.costmap) step_factor_ = step_factors(grid_, cost_);
    prepared_ = true;
  }

  PlanStatus search(const PlanQuery& query, PlanResult& result) {
    prepare();
    const Deadline deadline(query);
    const uint8_t* blocked = grid_.bytes();
    const auto start = uint32_t(grid_.index(query.start.x, query.start.y));
    const auto goal = uint32_t(grid_.index(query.goal.x, query.goal.y));
    const auto stride = uint32_t(grid_.stride());
    PlanStats& st = result.stats;
    table_.new_search();
    open_.clear();
    table_.open(start, 0.0, kNoParent);
    open_.push({h(query.start.x, query.start.y, query.goal), 0.0, start, start});
    st.generated = 1;
    while (!open_.empty()) {
      const auto e = open_.pop();
      if (table_.closed(e.node) || e.g > table_.g(e.node)) continue;
      table_.close(e.node);
      ++st.expanded;
      if (query.record_expanded) result.expanded_cells.push_back(grid_.cell_of(e.node));
      if (e.node == goal) {
        std::vector<Cell> cells;
        for (uint32_t n = goal; n != kNoParent; n = table_.parent(n)) {
          cells.push_back(grid_.cell_of(n));
        }
        std::reverse(cells.begin(), cells.end());
        result.waypoints = turning_points(cells);
        complete_path(result);
        if (!step_factor_.empty()) st.cost = table_.g(goal);  // else the exact length
        return PlanStatus::Ok;
      }
      if (st.expanded % Deadline::kPollEvery == 0) {
        if (const PlanStatus s = deadline.poll(); s != PlanStatus::Ok) return s;
      }
      const int32_t x = int32_t(e.node % stride) - 1;
      const int32_t y = int32_t(e.node / stride) - 1;
      bool free_dir[4];
      for (int i = 0; i < 8; ++i) {
        const auto n = uint32_t(int64_t(e.node) + offset_[i]);
        const bool is_free = blocked[n] == 0;
        if (i < 4) free_dir[i] = is_free;
        if (!is_free) continue;
        if (i >= 4 && !(free_dir[kSideA[i]] && free_dir[kSideB[i]])) continue;  // corner cut
        const double g = e.g + step(i, n);
        if (table_.seen(n) && (table_.closed(n) || g >= table_.g(n) - kCostEpsilon)) continue;
        table_.open(n, g, e.node);
        open_.push({g + h(x + kDx[i], y + kDy[i], query.goal), g, n, n});
        ++st.generated;
      }
    }
    return PlanStatus::NoPath;
  }

  const Grid& grid_;
  bool heuristic_;
  CostOptions cost_;
  bool prepared_ = false;
  std::vector<float> step_factor_;  // empty: uniform costs
  int64_t offset_[8];
  NodeTable table_;
  OpenList<NodeTable> open_;
};

}  // namespace

std::unique_ptr<GlobalPlanner> make_astar(const Grid& grid, const CostOptions& cost) {
  return std::make_unique<AStarPlanner>(grid, true, cost);
}
std::unique_ptr<GlobalPlanner> make_dijkstra(const Grid& grid, const CostOptions& cost) {
  return std::make_unique<AStarPlanner>(grid, false, cost);
}

}  // namespace gridnav::plan::detail
