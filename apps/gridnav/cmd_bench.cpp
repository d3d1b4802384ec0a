// gridnav bench scen: run Moving AI scenario files and compare with their optimal lengths
// (experiments/movingai.hpp runs them; this prints them).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "campaign.hpp"
#include "commands.hpp"
#include "common.hpp"
#include "gridnav/core/atomic_file.hpp"
#include "gridnav/experiments/movingai.hpp"
#include "gridnav/io/error.hpp"

namespace gridnav::app {
namespace {

namespace fs = std::filesystem;
using experiments::PlannerEntry;
using experiments::Tally;

struct ScenArgs {
  std::string path;
  std::string map;
  std::string planners = "dijkstra,astar,jps,jps-improved,bijps";
  bool json = false;
  CampaignFlags campaign;  // --jsonl (one record a query), --shard, --resume
  int64_t every = 1;
  bool ablation = false;
  PlannerFlags flags;
};

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

/// The planners to run: --planners, and with --ablation the improved JPS with each improvement
/// alone and with neither (SPEC 2.2, 2.3).
std::vector<PlannerEntry> entries(const ScenArgs& a) {
  std::vector<PlannerEntry> out;
  const plan::PlannerOptions base = a.flags.options();
  const auto& known = plan::planner_names();
  for (const std::string& p : split_list(a.planners)) {
    if (std::find(known.begin(), known.end(), p) == known.end()) {
      throw std::invalid_argument("--planners: unknown planner '" + p + "'");
    }
    out.push_back({p, p, base});
  }
  if (a.ablation) {
    for (PlannerEntry& e : experiments::ablation_entries(base)) out.push_back(std::move(e));
  }
  if (out.empty()) throw std::invalid_argument("--planners: no planner named");
  return out;
}

std::string json_line(const std::string& scen, const Tally& t) {
  nlohmann::json j;
  j["scen"] = scen;
  j["planner"] = t.planner;
  j["queries"] = t.queries;
  j["optimal"] = t.optimal;
  j["suboptimal"] = t.suboptimal;
  j["failed"] = t.failed;
  j["invalid"] = t.invalid;
  j["optimum_wrong"] = t.optimum_wrong;
  j["fallbacks"] = t.fallbacks;
  j["max_ratio"] = t.max_ratio;
  j["mean_ratio"] = t.mean_ratio();
  j["mean_us"] = t.mean_us();
  j["p95_us"] = t.p95_us();
  j["mean_expanded"] = t.mean_expanded();
  return j.dump();
}

void print_table(const std::string& title, const std::vector<Tally>& tallies) {
  fmt::print("\n{}\n", title);
  fmt::print("{:<15} {:>7} {:>7} {:>6} {:>6} {:>5} {:>9} {:>10} {:>10} {:>10} {:>9} {:>12}\n", "planner",
             "queries", "optimal", "subopt", "failed", "inval", "fallbacks", "max_ratio", "mean_ratio",
             "mean_us", "p95_us", "mean_expand");
  for (const Tally& t : tallies) {
    fmt::print(
        "{:<15} {:>7} {:>7} {:>6} {:>6} {:>5} {:>9} {:>10.5f} {:>10.5f} {:>10.2f} {:>9.2f} "
        "{:>12.1f}\n",
        t.planner, t.queries, t.optimal, t.suboptimal, t.failed, t.invalid, t.fallbacks, t.max_ratio,
        t.mean_ratio(), t.mean_us(), t.p95_us(), t.mean_expanded());
  }
  for (const Tally& t : tallies) {
    if (t.builds == 0) continue;
    fmt::print("{}: its {} built {} time{} in {:.1f} ms, {:.1f} MiB (not in the query times)\n", t.planner,
               preprocessing_name(t.planner), t.builds, t.builds == 1 ? "" : "s", t.preprocess_us / 1000.0,
               double(t.preprocess_bytes) / (1 << 20));
  }
  for (const Tally& t : tallies) {
    if (t.optimum_wrong == 0) continue;
    std::string lines;  // the first few (a total over files has none: see each file's table)
    for (const int64_t l : t.optimum_wrong_lines)
      lines += (lines.empty() ? "; lines " : ", ") + std::to_string(l);
    if (!lines.empty() && t.optimum_wrong > int64_t(t.optimum_wrong_lines.size())) lines += ", ...";
    fmt::print("{}: {} valid paths shorter than the file's optimum (the optimum in the file is wrong{})\n",
               t.planner, t.optimum_wrong, lines);
  }
  const Tally* astar = nullptr;
  const Tally* jps = nullptr;
  const Tally* improved = nullptr;
  for (const Tally& t : tallies) {
    if (t.planner == "astar") astar = &t;
    if (t.planner == "jps") jps = &t;
    if (t.planner == "jps-improved") improved = &t;
  }
  for (const Tally& t : tallies) {
    const bool exact_fast = t.planner == "jps" || t.planner == "jps-plus" || t.planner == "jps2" ||
                            t.planner == "jps2-plus" || t.planner == "subgoal";
    if (astar == nullptr || !exact_fast || !(t.mean_us() > 0.0)) continue;
    fmt::print("{} vs astar: {:.1f}x faster in mean search time\n", t.planner,
               astar->mean_us() / t.mean_us());
  }
  if (jps != nullptr && improved != nullptr && jps->mean_expanded() > 0.0 && jps->mean_us() > 0.0) {
    fmt::print(
        "jps-improved vs jps: {:+.1f}% expanded nodes, {:+.1f}% mean search time, mean "
        "length ratio {:.5f} (paper: -60.9% nodes, -36.7% time)\n",
        100.0 * (improved->mean_expanded() / jps->mean_expanded() - 1.0),
        100.0 * (improved->mean_us() / jps->mean_us() - 1.0), improved->mean_ratio());
  }
}

int run_scen(const ScenArgs& a) {
  if (a.every < 1) throw std::invalid_argument("--every must be >= 1");
  const std::vector<std::string> files = experiments::scen_files(a.path);
  if (fs::is_directory(a.path) && !a.map.empty())
    throw std::invalid_argument("--map needs a single .scen file");
  const std::vector<PlannerEntry> planners = entries(a);
  CampaignOutput campaign(a.campaign);  // written whole at the end unless --resume
  experiments::CampaignHooks hooks;
  campaign.attach(hooks);
  auto emit = [&](const std::string& scen, const Tally& t) {
    if (a.json) fmt::print("{}\n", json_line(scen, t));
  };
  std::vector<Tally> totals(planners.size());
  for (size_t i = 0; i < planners.size(); ++i) totals[i].planner = planners[i].label;
  bool bad = false;
  std::vector<std::string> skipped;  // a directory goes on after a bad file, and says so
  for (const std::string& file : files) {
    experiments::ScenFileResult r;
    try {
      r = experiments::run_scen_file(file, a.map, planners, a.every, a.flags.timeout_ms, hooks);
    } catch (const io::ParseError& e) {
      if (files.size() == 1) throw;
      fmt::print(stderr, "gridnav bench scen: skipped: {}\n", e.what());
      skipped.push_back(file);
      continue;
    }
    for (size_t i = 0; i < planners.size(); ++i) {
      totals[i].add(r.tallies[i]);
      bad = bad || r.tallies[i].invalid > 0;
    }
    for (const Tally& t : r.tallies) emit(fs::path(file).filename().string(), t);
    if (!a.json) {
      print_table(fmt::format("{} ({} x {}, {} queries)", fs::path(file).filename().string(), r.width,
                              r.height, r.queries),
                  r.tallies);
    }
    std::fflush(stdout);
  }
  if (files.size() > 1) {
    for (const Tally& t : totals) emit("all", t);
    if (!a.json) print_table(fmt::format("all {} scenario files", files.size() - skipped.size()), totals);
  }
  campaign.finish();
  print_campaign_note(campaign.summary_note());
  if (!a.json) fmt::print("\npeak memory: {:.1f} MiB\n", peak_rss_mib());
  if (!skipped.empty()) {
    fmt::print(
        stderr,
        "gridnav bench scen: {} of {} files skipped as unreadable (above); the totals leave them out\n",
        skipped.size(), files.size());
    return kExitBadInput;
  }
  return bad ? kExitNoAnswer : kExitOk;
}

}  // namespace

void add_bench_command(CLI::App& root, Action& run) {
  CLI::App* bench = root.add_subcommand("bench", "Benchmark suites");
  bench->require_subcommand(1);
  auto args = std::make_shared<ScenArgs>();
  CLI::App* scen =
      bench->add_subcommand("scen", "Run Moving AI .scen queries (a file, or every .scen under a directory)");
  scen->add_option("path", args->path, "A .scen file or a directory")->required();
  scen->add_option("--map", args->map, "The map (default: found by the .scen's map column)");
  scen->add_option("--planners", args->planners, "Comma-separated planners")->capture_default_str();
  scen->add_option("--every", args->every, "Run every Nth query only (1 = all)")->capture_default_str();
  scen->add_flag("--ablation", args->ablation,
                 "Add jps-improved with pruning only, the weighted heuristic only, and neither");
  scen->add_flag("--json", args->json, "One JSON object per planner per file per line");
  args->campaign.add_to(*scen);
  args->flags.add_to(*scen, false);
  scen->callback([args, &run] { run = [args] { return run_scen(*args); }; });
  add_bench_smooth_command(*bench, run);
  add_bench_barn_command(*bench, run);
  add_bench_mrpb_command(*bench, run);
  add_bench_dynamic_command(*bench, run);
  add_bench_phases_command(*bench, run);
  add_bench_merge_command(*bench, run);
}

}  // namespace gridnav::app
