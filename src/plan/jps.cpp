// Jump Point Search (SoCS 2012 rules without corner cutting) and the paper's improved JPS.
#include <vector>

#include "jps_search.hpp"
#include "planners.hpp"

namespace gridnav::plan::detail {
namespace {

class JpsPlanner final : public GlobalPlanner {
 public:
  explicit JpsPlanner(const Grid& grid) : grid_(grid), search_(grid) {}
  std::string_view name() const override { return "jps"; }

  PlanResult plan(const PlanQuery& query) override {
    return timed_plan(grid_, query, [&](PlanResult& r) {
      return run_search(search_, query, JpsConfig{}, Deadline(query), r);
    });
  }

 private:
  const Grid& grid_;
  JpsSearch search_;
};

class ImprovedJpsPlanner final : public GlobalPlanner {
 public:
  ImprovedJpsPlanner(const Grid& grid, const ImprovedJpsOptions& options)
      : grid_(grid), search_(grid), options_(options) {}
  std::string_view name() const override { return "jps-improved"; }

  PlanResult plan(const PlanQuery& query) override {
    return timed_plan(grid_, query, [&](PlanResult& r) { return search(query, r); });
  }

 private:
  PlanStatus search(const PlanQuery& query, PlanResult& result) {
    const Deadline deadline(query);
    JpsConfig config;
    config.quadrant_pruning = options_.quadrant_pruning;
    config.weight = options_.weight;
    config.weight_scale = options_.weight_scale;
    config.heuristic = options_.heuristic;
    config.reopen = options_.reopen;
    config.defer_pruned = options_.defer_pruned;
    result.stats.searches = 0;
    // Pruned search, then unpruned with the same heuristic, then plain JPS: the last is
    // complete, so the planner never answers NoPath while a path exists.
    std::vector<JpsConfig> attempts{config};
    if (options_.fallback) {
      if (config.quadrant_pruning && !config.defer_pruned) {  // deferred, the search is complete
        JpsConfig unpruned = config;
        unpruned.quadrant_pruning = false;
        attempts.push_back(unpruned);
      }
      if (config.weight != WeightForm::None || config.heuristic != BaseHeuristic::Octile) {
        attempts.push_back(JpsConfig{});
      }
    }
    PlanStatus status = PlanStatus::NoPath;
    for (size_t i = 0; i < attempts.size(); ++i) {
      ++result.stats.searches;
      result.stats.fallback = i > 0;
      status = run_search(search_, query, attempts[i], deadline, result);
      if (status != PlanStatus::NoPath) break;
    }
    return status;
  }

  const Grid& grid_;
  JpsSearch search_;
  ImprovedJpsOptions options_;
};

}  // namespace

std::unique_ptr<GlobalPlanner> make_jps(const Grid& grid) { return std::make_unique<JpsPlanner>(grid); }
std::unique_ptr<GlobalPlanner> make_improved_jps(const Grid& grid, const ImprovedJpsOptions& o) {
  return std::make_unique<ImprovedJpsPlanner>(grid, o);
}

}  // namespace gridnav::plan::detail
