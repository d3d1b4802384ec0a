#include "gridnav/experiments/dynamic.hpp"

#include <stdexcept>

#include "gridnav/experiments/barn.hpp"
#include "gridnav/experiments/robots.hpp"

namespace gridnav::experiments {

sim::NavigatorParams dynamic_navigator(bool improved) { return robot_preset("dynamic", improved); }

namespace {

// One evaluation on one level: its worlds on the pool, summarized.
DynamicLevelResult run_level(const Evaluation& e, const sim::NavigatorParams& params, size_t l,
                             const DynamicSuiteOptions& o) {
  const sim::DynamicLevel& level = sim::dynamic_levels()[l];
  const WallClock clock;
  EpisodeSet set;
  set.label = e.name + " DWA, " + level.name;
  set.key = {"dynamic", level.name, e.name, 0, o.seed, ""};
  for (size_t i = 0; i < size_t(o.count); ++i) set.indices.push_back(i);
  set.world_of = [&](size_t i) {
    // One world per (seed, level, index), the same for every evaluation.
    sim::DynamicCase c = sim::make_dynamic_case(level, o.seed * 1000003ULL + l * 10007ULL + i);
    return WorldCase{std::move(c.world), c.spec, "", ""};
  };
  set.name_of = [&](size_t i) { return level.name + "_" + std::to_string(i) + "_" + e.name; };
  const Episodes run = run_episodes(set, params, o);
  DynamicLevelResult r;
  r.evaluation = e.name;
  r.level = level;
  r.seed = o.seed;
  r.worlds = run.indices;
  r.summary = report::summarize(run.results);
  r.wall_s = clock.seconds();
  r.threads = thread_count(o.jobs);
  return r;
}

}  // namespace

std::vector<DynamicLevelResult> dynamic_suite(
    const std::vector<Evaluation>& evaluations,
    const std::function<sim::NavigatorParams(const Evaluation&)>& navigator,
    const DynamicSuiteOptions& options) {
  if (options.count < 1) throw std::invalid_argument("--count must be at least 1");
  const size_t levels = sim::dynamic_levels().size();
  std::vector<DynamicLevelResult> out;
  for (const Evaluation& e : evaluations) {
    const sim::NavigatorParams params = navigator(e);
    for (size_t l = 0; l < levels; ++l) {
      DynamicLevelResult r = run_level(e, params, l, options);
      const DynamicLevelResult* first = out.size() >= levels ? &out[l] : nullptr;
      if (first != nullptr && first->worlds == r.worlds) {  // the first evaluation on this level
        r.paired = report::mcnemar(first->summary.reached, r.summary.reached);
        r.paired_with = first->evaluation;
      }
      out.push_back(std::move(r));
    }
  }
  return out;
}

}  // namespace gridnav::experiments
