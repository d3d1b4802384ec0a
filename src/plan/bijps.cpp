// Bidirectional JPS, the paper's "Wang et al." baseline (SPEC 2.4).
#include <algorithm>

#include "jps_search.hpp"
#include "planners.hpp"

namespace gridnav::plan::detail {
namespace {

class BiJpsPlanner final : public GlobalPlanner {
 public:
  BiJpsPlanner(const Grid& grid, const BiJpsOptions& options)
      : grid_(grid), scanner_(grid), forward_(grid), backward_(grid), options_(options) {}
  std::string_view name() const override { return "bijps"; }

  PlanResult plan(const PlanQuery& query) override {
    return timed_plan(grid_, query, [&](PlanResult& r) { return search(query, r); });
  }

 private:
  // True when a, b lie on one straight or 45-degree line of free cells with no corner cut.
  bool line_joins(Cell a, Cell b) const {
    const int dx = sign(b.x - a.x), dy = sign(b.y - a.y);
    const int ax = std::abs(b.x - a.x), ay = std::abs(b.y - a.y);
    if (ax != 0 && ay != 0 && ax != ay) return false;
    for (Cell c = a; c != b; c = {c.x + dx, c.y + dy}) {
      if (dx != 0 && dy != 0) {
        if (!scanner_.diagonal_step_legal(c, dx, dy)) return false;
      } else if (grid_.blocked(c.x + dx, c.y + dy)) {
        return false;
      }
    }
    return true;
  }

  // Forward chain to `meet_f`, then (optionally a line to) `meet_b` and back along the
  // backward chain to the goal.
  void join(Cell meet_f, Cell meet_b, PlanResult& result) const {
    result.waypoints = forward_.chain(meet_f);
    std::vector<Cell> back = backward_.chain(meet_b);  // goal .. meet_b
    if (meet_f == meet_b) back.pop_back();
    result.waypoints.insert(result.waypoints.end(), back.rbegin(), back.rend());
    complete_path(result);
  }

  PlanStatus search(const PlanQuery& query, PlanResult& result) {
    const Deadline deadline(query);
    JpsConfig config;
    config.turn_penalty = options_.turn_penalty;
    std::vector<Cell>* record = query.record_expanded ? &result.expanded_cells : nullptr;
    forward_.begin(query.start, query.goal, config, record);
    backward_.begin(query.goal, query.start, config, record);
    PlanStatus status = PlanStatus::NoPath;
    bool converged = false;
    for (int64_t steps = 1;; ++steps) {
      // Alternate: forward expands, then backward; each then aims at the other's latest node.
      JpsSearch& mine = steps % 2 == 1 ? forward_ : backward_;
      JpsSearch& other = steps % 2 == 1 ? backward_ : forward_;
      const JpsSearch::Step s = mine.step();
      if (s == JpsSearch::Step::Exhausted) break;
      const Cell n = mine.last();
      const bool is_forward = &mine == &forward_;
      if (s == JpsSearch::Step::ReachedTarget || other.closed(n)) {
        join(n, n, result);
        converged = true;
        status = PlanStatus::Ok;
        break;
      }
      const Cell m = other.last();
      if (line_joins(n, m)) {
        join(is_forward ? n : m, is_forward ? m : n, result);
        converged = true;
        status = PlanStatus::Ok;
        break;
      }
      other.aim(n);
      mine.aim(m);
      if (steps % Deadline::kPollEvery == 0) {
        status = deadline.poll();
        if (status != PlanStatus::Ok) break;
        status = PlanStatus::NoPath;
      }
    }
    result.stats.expanded = forward_.expanded + backward_.expanded;
    result.stats.generated = forward_.generated + backward_.generated;
    result.stats.scanned = forward_.scanned + backward_.scanned;
    if (converged || status != PlanStatus::NoPath || !options_.fallback) return status;
    // A convergence failure: one open list emptied before the fronts met. Plain JPS decides,
    // in the forward search's memory.
    result.stats.fallback = true;
    result.stats.searches = 2;
    return run_search(forward_, query, JpsConfig{}, deadline, result);
  }

  const Grid& grid_;
  JumpScanner scanner_;
  JpsSearch forward_, backward_;
  BiJpsOptions options_;
};

}  // namespace

std::unique_ptr<GlobalPlanner> make_bijps(const Grid& grid, const BiJpsOptions& o) {
  return std::make_unique<BiJpsPlanner>(grid, o);
}

}  // namespace gridnav::plan::detail
