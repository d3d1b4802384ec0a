#pragma once
// The randomized dynamic worlds (DynaBARN-like, sim::make_dynamic_case) as an experiment: the
// robot they are run with, and the suite of every evaluation on every level with typed results.
// `gridnav bench dynamic`, `gridnav paper` and Python's dynamic_suite run it from here.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gridnav/experiments/suite.hpp"
#include "gridnav/report/stats.hpp"
#include "gridnav/sim/dynamic_worlds.hpp"

namespace gridnav::experiments {

/// The dynamic worlds' robot (experiments/robots/dynamic.yaml, with its reasons) on the suites'
/// settings: radius 0.25 m, v in [-0.3, 1] m/s, d_safe 0.3 m, success within 0.5 m, the adaptive
/// look-ahead.
sim::NavigatorParams dynamic_navigator(bool improved);

struct DynamicSuiteOptions : RunOptions {
  int count = 100;    // worlds a level
  uint64_t seed = 1;  // of the world generator: world i of a level is the same for every evaluation
};

/// One evaluation on one level.
struct DynamicLevelResult {
  std::string evaluation;
  sim::DynamicLevel level;
  uint64_t seed = 0;
  std::vector<size_t> worlds;      // the indices run: all, or a shard's, less those recorded
  report::OutcomeSummary summary;  // with `reached` per world run
  /// Against the first evaluation on the same worlds (none for the first, nor when the worlds run
  /// differ: a resumed run).
  std::optional<report::Paired> paired;
  std::string paired_with;  // the first evaluation's name
  double wall_s = 0.0;
  unsigned threads = 0;
};

/// Every evaluation (in order) on every level (easy, medium, hard); navigator(e) gives an
/// evaluation's navigator (evaluation_navigator over dynamic_navigator, say). Misses are named
/// LEVEL_INDEX_EVALUATION. Throws std::invalid_argument for a count below 1 and what the
/// episodes or the callbacks throw.
std::vector<DynamicLevelResult> dynamic_suite(
    const std::vector<Evaluation>& evaluations,
    const std::function<sim::NavigatorParams(const Evaluation&)>& navigator,
    const DynamicSuiteOptions& options);

}  // namespace gridnav::experiments
