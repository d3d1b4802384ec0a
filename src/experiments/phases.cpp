#include "gridnav/experiments/phases.hpp"

#include <stdexcept>

#include "gridnav/sim/dynamic_worlds.hpp"

namespace gridnav::experiments {

sim::NavigatorParams scenario_navigator(const config::Scenario& scenario, bool improved) {
  sim::NavigatorParams p = scenario.navigator;
  if (!improved) p.dwa = control::DwaParams::classic_for(p.dwa);
  return p;
}

namespace {

PhasesResult run_draws(const config::Scenario& s, const Evaluation& e, const sim::NavigatorParams& params,
                       const PhasesOptions& o) {
  const WallClock clock;
  EpisodeSet set;
  set.label = s.name + ", " + e.name + " DWA";
  set.key = {"phases", s.name, e.name, 0, o.seed, ""};
  for (size_t i = 0; i < size_t(o.phases); ++i) set.indices.push_back(i);
  set.world_of = [&](size_t i) {
    WorldCase c{s.world, s.episode, "", ""};
    sim::randomize_phases(c.world, o.seed * 1000003ULL + i);  // the same draws for every evaluation
    return c;
  };
  set.name_of = [&](size_t i) { return s.name + "_" + std::to_string(i) + "_" + e.name; };
  const Episodes run = run_episodes(set, params, o);
  PhasesResult r;
  r.scenario = s.name;
  r.evaluation = e.name;
  r.phases = o.phases;
  r.seed = o.seed;
  r.draws = run.indices;
  r.summary = report::summarize(run.results);
  for (size_t k = 0; k < run.results.size(); ++k) {
    if (!run.results[k].success) r.failures.emplace_back(run.indices[k], miss_reason(run.results[k]));
  }
  r.wall_s = clock.seconds();
  return r;
}

}  // namespace

std::vector<PhasesResult> phases_suite(
    const std::vector<config::Scenario>& scenarios, const std::vector<Evaluation>& evaluations,
    const std::function<sim::NavigatorParams(const config::Scenario&, const Evaluation&)>& navigator,
    const PhasesOptions& options) {
  if (options.phases < 1 || options.phases > 100000)
    throw std::invalid_argument("--phases must be 1..100000");
  std::vector<PhasesResult> out;
  for (const config::Scenario& s : scenarios) {
    const size_t first = out.size();
    for (const Evaluation& e : evaluations) {
      PhasesResult r = run_draws(s, e, navigator(s, e), options);
      if (out.size() > first && out[first].draws == r.draws) {
        r.paired = report::mcnemar(out[first].summary.reached, r.summary.reached);
        r.paired_with = out[first].evaluation;
      }
      out.push_back(std::move(r));
    }
  }
  return out;
}

}  // namespace gridnav::experiments
