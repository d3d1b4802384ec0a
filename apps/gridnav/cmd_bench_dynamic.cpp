// gridnav bench dynamic: randomized worlds of moving obstacles at three densities
// (experiments/dynamic.hpp runs them; this prints them).
#include <fmt/core.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "common.hpp"
#include "gridnav/experiments/dynamic.hpp"
#include "suites.hpp"

namespace gridnav::app {

nlohmann::json dynamic_level_json(const experiments::DynamicLevelResult& r) {
  nlohmann::json j = outcome_json(r.summary);
  j["dwa"] = r.evaluation;
  j["level"] = r.level.name;
  j["movers"] = r.level.movers;
  j["speed_min"] = r.level.speed_min;
  j["speed_max"] = r.level.speed_max;
  j["seed"] = r.seed;
  j["reached"] = r.summary.reached;
  if (r.paired) j["paired"] = r.paired->text(r.paired_with, r.evaluation);
  j["wall_s"] = r.wall_s;
  j["threads"] = r.threads;
  return j;
}

std::vector<nlohmann::json> dynamic_suite(const DynamicArgs& a, std::string& note) {
  experiments::DynamicSuiteOptions o;
  static_cast<experiments::RunOptions&>(o) = run_options(a.jobs, a.traces);
  o.count = a.count;
  o.seed = a.seed;
  auto navigator = [&](const Evaluation& e) {
    return evaluation_navigator(e, experiments::dynamic_navigator, a.dwa_set, a.navigator_set);
  };
  const auto results = experiments::with_campaign(
      a.campaign, o,
      [&] { return experiments::dynamic_suite(dwa_evaluations(a.evaluation, a.ablation), navigator, o); },
      &note);
  std::vector<nlohmann::json> out;
  for (const auto& r : results) out.push_back(dynamic_level_json(r));
  return out;
}

namespace {

int run_dynamic(const DynamicArgs& a) {
  std::string note;  // the campaign's, printed after the figures it speaks of
  for (nlohmann::json& j : dynamic_suite(a, note)) {
    if (a.json) {
      j.erase("reached");
      fmt::print("{}\n", j.dump());
      continue;
    }
    fmt::print(
        "dynamic, {} DWA, {:6} ({:2} movers, {:.1f}-{:.1f} m/s), {} worlds: {}, mean time {:.1f} s, wall "
        "{:.1f} s on {} threads\n",
        j["dwa"].get<std::string>(), j["level"].get<std::string>(), j["movers"].get<int>(),
        j["speed_min"].get<double>(), j["speed_max"].get<double>(), j["worlds"].get<int>(), outcome_text(j),
        j["mean_time_s"].get<double>(), j["wall_s"].get<double>(), j["threads"].get<unsigned>());
    if (j.contains("paired")) fmt::print("  {}\n", j["paired"].get<std::string>());
  }
  if (!a.json) {
    fmt::print(
        "(rates with Wilson 95% intervals; the movers do not give way: 'hit' is a mover running into a robot "
        "that stood or was moving away)\n");
  }
  print_campaign_note(note);
  return kExitOk;  // collisions are results here, not failures: the movers do not give way
}

}  // namespace

void add_bench_dynamic_command(CLI::App& bench, Action& run) {
  auto args = std::make_shared<DynamicArgs>();
  CLI::App* sub = bench.add_subcommand(
      "dynamic", "Randomized worlds of moving obstacles, easy / medium / hard (DynaBARN-like)");
  sub->add_option("--count", args->count, "Worlds per level")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--seed", args->seed, "Seed of the world generator")->capture_default_str();
  add_evaluation_flags(*sub, args->evaluation, args->ablation, args->dwa_set, args->navigator_set);
  sub->add_option("--jobs", args->jobs, "Threads (0: all cores)")->capture_default_str();
  sub->add_flag("--json", args->json, "One JSON object per evaluation and level");
  sub->add_option("--traces", args->traces, "Write the trace of every world not reached into this directory");
  args->campaign.add_to(*sub);
  sub->callback([args, &run] { run = [args] { return run_dynamic(*args); }; });
}

}  // namespace gridnav::app
