// gridnav bench phases: the paper's dynamic scenarios with their movers started at random points
// of their tracks, every evaluation on the same draws.
#include <fmt/core.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "common.hpp"
#include "gridnav/config/scenario.hpp"
#include "gridnav/sim/dynamic_worlds.hpp"
#include "suites.hpp"

namespace gridnav::app {

std::vector<nlohmann::json> phases_suite(const PhasesArgs& a) {
  if (a.phases < 1 || a.phases > 100000) throw std::invalid_argument("--phases must be 1..100000");
  std::vector<std::string> files = a.scenarios;
  if (files.empty()) {
    for (const char* m : {"simple", "standard", "complex"})
      files.push_back(a.experiments + "/scenarios/" + m + "_dynamic.yaml");
  }
  if (!a.traces.empty()) std::filesystem::create_directories(a.traces);
  std::vector<nlohmann::json> out;
  for (const std::string& file : files) {
    const config::Scenario s = config::read_scenario(file);
    std::vector<bool> first;
    std::string first_name;
    for (const Evaluation& e : dwa_evaluations(a.evaluation, a.ablation)) {
      // The scenario's own navigator (its DWA: the paper preset); classic: the classic
      // evaluation with the scenario's robot, period and horizon.
      auto make = [&](bool improved) {
        sim::NavigatorParams p = s.navigator;
        if (!improved) p.dwa = control::DwaParams::classic_for(p.dwa);
        return p;
      };
      const sim::NavigatorParams params = evaluation_navigator(e, make, a.dwa_set, a.navigator_set);
      std::vector<sim::EpisodeResult> results(size_t(a.phases));
      const auto t0 = std::chrono::steady_clock::now();
      parallel_for(results.size(), a.jobs, fmt::format("{}, {} DWA", s.name, e.name), [&](size_t i) {
        sim::World w = s.world;
        sim::randomize_phases(w, a.seed * 1000003ULL + i);  // the same draws for every evaluation
        sim::EpisodeSpec spec = s.episode;
        spec.record_trace = !a.traces.empty();
        results[i] = sim::run_episode(w, spec, params);
        if (!a.traces.empty() && !results[i].success) {
          write_case_trace(a.traces, fmt::format("{}_{}_{}", s.name, i, e.name), w, spec, params, results[i]);
        }
        results[i].trace.clear();
        results[i].plans.clear();
      });
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const report::OutcomeSummary sum = report::summarize(results);
      nlohmann::json j = outcome_json(sum);
      j["scenario"] = s.name;
      j["dwa"] = e.name;
      j["phases"] = a.phases;
      j["seed"] = a.seed;
      j["reached"] = sum.reached;
      nlohmann::json failures = nlohmann::json::array();
      for (size_t i = 0; i < results.size(); ++i) {
        if (!results[i].success) failures.push_back({i, results[i].collision ? "collision" : "timeout"});
      }
      j["failures"] = std::move(failures);
      if (first.empty()) {
        first = sum.reached;
        first_name = e.name;
      } else {
        j["paired"] = paired_text(first_name, first, e.name, sum.reached);
      }
      j["wall_s"] = wall;
      out.push_back(std::move(j));
    }
  }
  return out;
}

namespace {

int run_phases(const PhasesArgs& a) {
  for (nlohmann::json& j : phases_suite(a)) {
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
  sub->callback([args, &run] { run = [args] { return run_phases(*args); }; });
}

}  // namespace gridnav::app
