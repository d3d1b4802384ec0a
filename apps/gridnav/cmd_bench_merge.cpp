// gridnav bench merge: the summaries of a campaign from its record files (--jsonl of the suites'
// runs, sharded or resumed), as one run of all its episodes gives them
// (experiments/campaign.hpp merges them; this prints them).
#include <fmt/core.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "common.hpp"
#include "gridnav/experiments/campaign.hpp"
#include "gridnav/experiments/movingai.hpp"
#include "suites.hpp"

namespace gridnav::app {
namespace {

struct MergeArgs {
  std::vector<std::string> files;
  bool json = false;
  bool timing = false;  // the control-cycle figures too (they differ from machine to machine)
};

/// A planner's queries as bench scen's --json prints them (mean_us and p95_us only with timing).
nlohmann::json tally_json(const experiments::CampaignSummary& s, bool timing) {
  const experiments::Tally& t = *s.tally;
  nlohmann::json j = {{"suite", s.key.suite},         {"scen", s.key.group},
                      {"planner", t.planner},         {"params", s.key.params},
                      {"queries", t.queries},         {"optimal", t.optimal},
                      {"suboptimal", t.suboptimal},   {"failed", t.failed},
                      {"invalid", t.invalid},         {"optimum_wrong", t.optimum_wrong},
                      {"fallbacks", t.fallbacks},     {"max_ratio", t.max_ratio},
                      {"mean_ratio", t.mean_ratio()}, {"mean_expanded", t.mean_expanded()}};
  if (timing) {
    j["mean_us"] = t.mean_us();
    j["p95_us"] = t.p95_us();
  }
  return j;
}

nlohmann::json summary_json(const experiments::CampaignSummary& s, bool timing) {
  if (s.tally) return tally_json(s, timing);
  if (s.paths) return smooth_tally_json(*s.paths);  // as bench smooth --json prints it
  auto outcome = [&](const report::OutcomeSummary& o) {
    nlohmann::json j = outcome_json(o);
    if (!timing) {
      for (const char* k : {"cycle_mean_us", "cycle_p99_us", "cycle_max_us"}) j.erase(k);
    }
    return j;
  };
  nlohmann::json j = {{"suite", s.key.suite},
                      {"group", s.key.group},
                      {"dwa", s.key.evaluation},
                      {"seed", s.key.seed},
                      {"params", s.key.params}};
  j.update(outcome(s.summary));
  if (s.tuning) j["tuning"] = outcome(*s.tuning);
  if (s.held_out) j["held_out"] = outcome(*s.held_out);
  if (s.score) j["score"] = *s.score;
  j["failures"] = failures_json(s.failures);
  if (s.paired) j["paired"] = s.paired->text(s.paired_with, s.key.evaluation);
  return j;
}

void print_tally(const nlohmann::json& j) {
  fmt::print(
      "scen, {}, {} (parameters {}), {} queries: {} optimal, {} suboptimal, {} failed, {} invalid, {} "
      "shorter "
      "than the file's optimum, {} fallbacks, length ratio max {:.5f} mean {:.5f}, mean expanded {:.1f}",
      j["scen"].get<std::string>(), j["planner"].get<std::string>(), j["params"].get<std::string>(),
      j["queries"].get<int64_t>(), j["optimal"].get<int64_t>(), j["suboptimal"].get<int64_t>(),
      j["failed"].get<int64_t>(), j["invalid"].get<int64_t>(), j["optimum_wrong"].get<int64_t>(),
      j["fallbacks"].get<int64_t>(), j["max_ratio"].get<double>(), j["mean_ratio"].get<double>(),
      j["mean_expanded"].get<double>());
  if (j.contains("mean_us"))
    fmt::print(", search {:.2f} us mean, {:.2f} p95", j["mean_us"].get<double>(), j["p95_us"].get<double>());
  fmt::print("\n");
}

void print_paths(const nlohmann::json& j) {
  fmt::print(
      "smooth, {}: {} paths, radius {:.3f} cells, {} violations, {} fallbacks, {} repaired, length {:+.3f}% "
      "median "
      "{:+.3f}% max, margin {:.4f} cells, median max curvature {:.3f} / cell\n",
      j["suite"].get<std::string>(), j["paths"].get<int64_t>(), j["radius_cells"].get<double>(),
      j["violations"].get<int64_t>(), j["fallbacks"].get<int64_t>(), j["repaired"].get<int64_t>(),
      100 * j["median_increase"].get<double>(), 100 * j["max_increase"].get<double>(),
      j["least_margin_cells"].get<double>(), j["median_max_curvature"].get<double>());
}

void print_text(const nlohmann::json& j) {
  if (j.contains("scen")) return print_tally(j);
  if (j.contains("paths")) return print_paths(j);
  fmt::print("{}, {}, {} DWA (seed {}, parameters {}), {} episodes: {}, mean time {:.1f} s\n",
             j["suite"].get<std::string>(), j["group"].get<std::string>(), j["dwa"].get<std::string>(),
             j["seed"].get<uint64_t>(), j["params"].get<std::string>(), j["worlds"].get<int>(),
             outcome_text(j), j["mean_time_s"].get<double>());
  for (const char* split : {"tuning", "held_out"}) {
    if (j.contains(split)) fmt::print("  {}: {}\n", split, outcome_text(j[split]));
  }
  if (j.contains("score")) fmt::print("  score {:.4f}\n", j["score"].get<double>());
  if (j.contains("paired")) fmt::print("  {}\n", j["paired"].get<std::string>());
}

int run_merge(const MergeArgs& a) {
  std::vector<experiments::Record> records;
  for (const std::string& f : a.files) {
    std::vector<experiments::Record> more = experiments::read_records(f);
    records.insert(records.end(), std::make_move_iterator(more.begin()), std::make_move_iterator(more.end()));
  }
  for (const experiments::CampaignSummary& s : experiments::merge_records(records)) {
    const nlohmann::json j = summary_json(s, a.timing);
    if (a.json) {
      fmt::print("{}\n", j.dump());
    } else {
      print_text(j);
    }
  }
  return kExitOk;
}

}  // namespace

void add_bench_merge_command(CLI::App& bench, Action& run) {
  auto args = std::make_shared<MergeArgs>();
  CLI::App* sub = bench.add_subcommand(
      "merge",
      "The summaries of a campaign from the --jsonl record files of its runs (shards, resumed runs)");
  sub->add_option("files", args->files, "Record files (JSONL), shard 1 first")->required();
  sub->add_flag("--json", args->json, "One JSON object per suite, set of worlds and evaluation");
  sub->add_flag("--timing", args->timing,
                "Also the control-cycle times (they differ from run to run: without them the summaries of "
                "the same episodes are byte-identical)");
  sub->callback([args, &run] { run = [args] { return run_merge(*args); }; });
}

}  // namespace gridnav::app
