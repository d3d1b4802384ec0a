#pragma once
// The paper's dynamic scenarios with their movers started at random points of their tracks
// (sim::randomize_phases) as an experiment: every evaluation on the same draws, typed results.
// `gridnav bench phases`, `gridnav paper` and Python's phases_suite run it from here.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gridnav/config/scenario.hpp"
#include "gridnav/experiments/suite.hpp"
#include "gridnav/report/stats.hpp"

namespace gridnav::experiments {

/// The navigator a scenario is compared with: its own (the paper preset, say) for the improved
/// evaluation; for the classic one the classic DWA with the scenario's robot, period and horizon
/// (DwaParams::classic_for).
sim::NavigatorParams scenario_navigator(const config::Scenario& scenario, bool improved);

struct PhasesOptions : RunOptions {
  int phases = 100;   // random draws a scenario, 1..100000
  uint64_t seed = 1;  // of the draws: draw k of a seed is the same for every evaluation
};

/// One evaluation on one scenario's draws.
struct PhasesResult {
  std::string scenario;
  std::string evaluation;
  int phases = 0;
  uint64_t seed = 0;
  std::vector<size_t> draws;                             // those run: all, or a shard's, less those recorded
  report::OutcomeSummary summary;                        // with `reached` per draw run
  std::vector<std::pair<size_t, std::string>> failures;  // (draw, "collision" or "timeout")
  std::optional<report::Paired> paired;                  // against the first evaluation (on the same draws)
  std::string paired_with;
  double wall_s = 0.0;
};

/// Every evaluation (in order) on each scenario; navigator(scenario, e) gives an evaluation's
/// navigator (evaluation_navigator over scenario_navigator, say). Misses are named
/// SCENARIO_DRAW_EVALUATION. Throws std::invalid_argument for phases outside 1..100000 and what
/// the episodes or the callbacks throw.
std::vector<PhasesResult> phases_suite(
    const std::vector<config::Scenario>& scenarios, const std::vector<Evaluation>& evaluations,
    const std::function<sim::NavigatorParams(const config::Scenario&, const Evaluation&)>& navigator,
    const PhasesOptions& options);

}  // namespace gridnav::experiments
