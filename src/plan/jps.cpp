// Jump Point Search (SoCS 2012 rules without corner cutting), its preprocessed form JPS+ and the
// paper's improved JPS.
#include <vector>

#include "jps_search.hpp"
#include "planners.hpp"

namespace gridnav::plan::detail {
namespace {

// jps, or with config.elide_diagonal jps2; with `table` JPS+ (Harabor and Grastien 2014), the
// same search with its jumps read from a table of precomputed jump distances instead of scanned
// (jps-plus, jps2-plus). The table is built on the first query that passes the endpoint checks
// and again on the first after the grid changed (Grid::revision()).
class JpsPlanner final : public GlobalPlanner {
 public:
  JpsPlanner(const Grid& grid, std::string_view name, const JpsConfig& config, bool table)
      : search_(grid), name_(name), config_(config), tabled_(table), table_(grid) {}
  std::string_view name() const override { return name_; }

  PlanResult plan(const PlanQuery& query) override {
    return table_.plan(query, tabled_, [&](PlanResult& result) {
      search_.use_table(table_.get());
      return run_search(search_, query, config_, Deadline(query), result);
    });
  }

  Preprocessing preprocessing() const override { return table_.info(); }

 private:
  JpsSearch search_;
  std::string_view name_;
  JpsConfig config_;
  bool tabled_;
  Preprocessed<JumpTable> table_;
};

JpsConfig jps2_config() {
  JpsConfig c;
  c.elide_diagonal = true;
  return c;
}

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

std::unique_ptr<GlobalPlanner> make_jps(const Grid& grid) {
  return std::make_unique<JpsPlanner>(grid, "jps", JpsConfig{}, false);
}
std::unique_ptr<GlobalPlanner> make_jps2(const Grid& grid) {
  return std::make_unique<JpsPlanner>(grid, "jps2", jps2_config(), false);
}
std::unique_ptr<GlobalPlanner> make_jps_plus(const Grid& grid) {
  return std::make_unique<JpsPlanner>(grid, "jps-plus", JpsConfig{}, true);
}
std::unique_ptr<GlobalPlanner> make_jps2_plus(const Grid& grid) {
  return std::make_unique<JpsPlanner>(grid, "jps2-plus", jps2_config(), true);
}
std::unique_ptr<GlobalPlanner> make_improved_jps(const Grid& grid, const ImprovedJpsOptions& o) {
  return std::make_unique<ImprovedJpsPlanner>(grid, o);
}

}  // namespace gridnav::plan::detail
