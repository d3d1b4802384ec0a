// gridnav bench barn: the BARN protocol (SPEC 6) on the 300 reconstructed worlds
// (experiments/barn.hpp runs them; this prints them).
#include <fmt/core.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "common.hpp"
#include "gridnav/experiments/barn.hpp"
#include "gridnav/io/barn.hpp"
#include "suites.hpp"

namespace gridnav::app {

nlohmann::json barn_json(const experiments::BarnResult& r) {
  nlohmann::json j = outcome_json(r.summary);
  j["dwa"] = r.evaluation;
  j["known"] = r.known;
  j["score"] = r.score;
  j["tuning"] = outcome_json(r.tuning);
  j["held_out"] = outcome_json(r.held_out);
  j["wall_s"] = r.wall_s;
  j["threads"] = r.threads;
  j["failures"] = failures_json(r.failures);
  return j;
}

std::vector<nlohmann::json> barn_suite(const BarnArgs& a, std::string& note) {
  namespace fs = std::filesystem;
  if (a.worlds != "all" && a.worlds != "eval") throw std::invalid_argument("--worlds must be all or eval");
  const io::BarnData barn = io::read_barn((fs::path(a.data) / "all_300_grids.npy").string(),
                                          (fs::path(a.data) / "metadata.json").string());
  experiments::BarnSuiteOptions o;
  static_cast<experiments::RunOptions&>(o) = run_options(a.jobs, "");
  o.known = a.known;
  o.evaluation_only = a.worlds == "eval";
  auto navigator = [&](const Evaluation& e) {
    return evaluation_navigator(e, experiments::barn_navigator, a.dwa_set, a.navigator_set);
  };
  const auto results = experiments::with_campaign(
      a.campaign, o,
      [&] { return experiments::barn_suite(barn, dwa_evaluations(a.evaluation, a.ablation), navigator, o); },
      &note);
  std::vector<nlohmann::json> out;
  for (const auto& r : results) out.push_back(barn_json(r));
  return out;
}

namespace {

int run_barn(const BarnArgs& a) {
  int status = kExitOk;
  std::string note;  // the campaign's, printed after the figures it speaks of
  for (const nlohmann::json& j : barn_suite(a, note)) {
    if (a.json) {
      fmt::print("{}\n", j.dump());
    } else {
      fmt::print(
          "BARN, {} DWA, {} worlds ({} field): {}, score {:.4f}, mean time {:.1f} s, wall {:.1f} s on {} "
          "threads\n",
          j["dwa"].get<std::string>(), j["worlds"].get<int>(), a.known ? "known" : "unknown", outcome_text(j),
          j["score"].get<double>(), j["mean_time_s"].get<double>(), j["wall_s"].get<double>(),
          j["threads"].get<unsigned>());
      const auto& t = j["tuning"];
      const auto& h = j["held_out"];
      fmt::print(
          "  tuning split (even worlds): success {:.1f}% of {}; held-out (odd worlds): success {:.1f}% of "
          "{}\n",
          100 * t["success_rate"].get<double>(), t["worlds"].get<int>(),
          100 * h["success_rate"].get<double>(), h["worlds"].get<int>());
      std::string failures;
      for (const auto& f : j["failures"]) {
        failures += fmt::format(" {}({})", f[0].get<int>(), f[1].get<std::string>()[0]);
      }
      if (!failures.empty()) fmt::print("  not reached (c = collision, t = timeout):{}\n", failures);
    }
    if (j["collision_rate"].get<double>() > 0.0) status = kExitNoAnswer;
  }
  if (!a.json) {
    fmt::print(
        "(published move_base DWA baseline in Gazebo: about 85% success, 5.6% collisions; "
        "this simulator is kinematic)\n");
  }
  print_campaign_note(note);
  return status;
}

}  // namespace

void add_bench_barn_command(CLI::App& bench, Action& run) {
  auto args = std::make_shared<BarnArgs>();
  CLI::App* sub = bench.add_subcommand("barn", "The BARN protocol on the 300 reconstructed worlds");
  sub->add_option("--data", args->data, "The BARN data directory")->capture_default_str();
  sub->add_option("--worlds", args->worlds, "all, or eval (the 50 evaluation worlds)")->capture_default_str();
  add_evaluation_flags(*sub, args->evaluation, args->ablation, args->dwa_set, args->navigator_set);
  sub->add_flag("--known", args->known, "The field's obstacles are known from the start");
  sub->add_option("--jobs", args->jobs, "Threads (0: all cores)")->capture_default_str();
  sub->add_flag("--json", args->json, "One JSON object per evaluation");
  args->campaign.add_to(*sub);
  sub->callback([args, &run] { run = [args] { return run_barn(*args); }; });
}

}  // namespace gridnav::app
