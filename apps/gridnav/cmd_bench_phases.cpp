// gridnav bench phases: the paper's dynamic scenarios with their movers started at random points
// of their tracks, every evaluation on the same draws (experiments/phases.hpp runs them; this
// prints them).
#include <fmt/core.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "common.hpp"
#include "gridnav/config/scenario.hpp"
#include "gridnav/experiments/phases.hpp"
#include "suites.hpp"

namespace gridnav::app {

nlohmann::json phases_json(const experiments::PhasesResult& r) {
  nlohmann::json j = outcome_json(r.summary);
  j["scenario"] = r.scenario;
  j["dwa"] = r.evaluation;
  j["phases"] = r.phases;
  j["seed"] = r.seed;
  j["reached"] = r.summary.reached;
  j["failures"] = failures_json(r.failures);
  if (r.paired) j["paired"] = r.paired->text(r.paired_with, r.evaluation);
  j["wall_s"] = r.wall_s;
  return j;
}

std::vector<nlohmann::json> phases_suite(const PhasesArgs& a, std::string& note) {
  std::vector<std::string> files = a.scenarios;
  if (files.empty()) {
    for (const char* m : {"simple", "standard", "complex"})
      files.push_back(a.experiments + "/scenarios/" + m + "_dynamic.yaml");
  }
  std::vector<config::Scenario> scenarios;
  for (const std::string& file : files) scenarios.push_back(config::read_scenario(file));
  experiments::PhasesOptions o;
  static_cast<experiments::RunOptions&>(o) = run_options(a.jobs, a.traces);
  o.phases = a.phases;
  o.seed = a.seed;
  auto navigator = [&](const config::Scenario& s, const Evaluation& e) {
    return evaluation_navigator(
        e, [&](bool improved) { return experiments::scenario_navigator(s, improved); }, a.dwa_set,
        a.navigator_set);
  };
  const auto results = experiments::with_campaign(
      a.campaign, o,
      [&] {
        return experiments::phases_suite(scenarios, dwa_evaluations(a.evaluation, a.ablation), navigator, o);
      },
      &note);
  std::vector<nlohmann::json> out;
  for (const auto& r : results) out.push_back(phases_json(r));
  return out;
}

namespace {

int run_phases(const PhasesArgs& a) {
  std::string note;  // the campaign's, printed after the figures it speaks of
  for (nlohmann::json& j : phases_suite(a, note)) {
    j.erase("reached");
    if (a.json) {
      fmt::print("{}\n", j.dump());
      continue;
    }
    fmt::print("{}, {} DWA, {} random phases: {}, mean time {:.1f} s, wall {:.1f} s\n",
               j["scenario"].get<std::string>(), j["dwa"].get<std::string>(), j["phases"].get<int>(),
               outcome_text(j), j["mean_time_s"].get<double>(), j["wall_s"].get<double>());
    if (j.contains("paired")) fmt::print("  {}\n", j["paired"].get<std::string>());
  }
  if (!a.json) {
    fmt::print(
        "(phase k of a scenario is the same for every evaluation: draw k of --seed; rates with Wilson 95% "
        "intervals)\n");
  }
  print_campaign_note(note);
  return kExitOk;
}

}  // namespace

void add_bench_phases_command(CLI::App& bench, Action& run) {
  auto args = std::make_shared<PhasesArgs>();
  CLI::App* sub = bench.add_subcommand(
      "phases", "The paper's dynamic scenarios with the movers started at random points of their tracks");
  sub->add_option("scenarios", args->scenarios,
                  "Scenario files (default: the three *_dynamic.yaml of --experiments)");
  sub->add_option("--experiments", args->experiments, "The experiments directory")->capture_default_str();
  sub->add_option("--phases", args->phases, "Random phase draws per scenario")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  sub->add_option("--seed", args->seed, "Seed of the draws")->capture_default_str();
  add_evaluation_flags(*sub, args->evaluation, args->ablation, args->dwa_set, args->navigator_set);
  sub->add_option("--jobs", args->jobs, "Threads (0: all cores)")->capture_default_str();
  sub->add_flag("--json", args->json, "One JSON object per scenario and evaluation");
  sub->add_option("--traces", args->traces, "Write the trace of every draw not reached into this directory");
  args->campaign.add_to(*sub);
  sub->callback([args, &run] { run = [args] { return run_phases(*args); }; });
}

}  // namespace gridnav::app
