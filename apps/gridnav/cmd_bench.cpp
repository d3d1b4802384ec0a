// gridnav bench scen: run Moving AI scenario files and compare with their optimal lengths.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "common.hpp"
#include "gridnav/core/atomic_file.hpp"
#include "gridnav/io/error.hpp"
#include "gridnav/io/movingai.hpp"
#include "suites.hpp"

namespace gridnav::app {
namespace {

namespace fs = std::filesystem;

struct ScenArgs {
  std::string path;
  std::string map;
  std::string planners = "dijkstra,astar,jps,jps-improved,bijps";
  bool json = false;
  std::string jsonl;  // also write the JSON lines to this file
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
std::vector<Entry> entries(const ScenArgs& a) {
  std::vector<Entry> out;
  const plan::PlannerOptions base = a.flags.options();
  const auto& known = plan::planner_names();
  for (const std::string& p : split_list(a.planners)) {
    if (std::find(known.begin(), known.end(), p) == known.end()) {
      throw std::invalid_argument("--planners: unknown planner '" + p + "'");
    }
    out.push_back({p, p, base});
  }
  if (a.ablation) {
    for (Entry& e : ablation_entries(base)) out.push_back(std::move(e));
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
  if (astar != nullptr && jps != nullptr && jps->mean_us() > 0.0) {
    fmt::print("jps vs astar: {:.1f}x faster in mean search time\n", astar->mean_us() / jps->mean_us());
  }
  if (jps != nullptr && improved != nullptr && jps->mean_expanded() > 0.0 && jps->mean_us() > 0.0) {
    fmt::print(
        "jps-improved vs jps: {:+.1f}% expanded nodes, {:+.1f}% mean search time, mean "
        "length ratio {:.5f} (paper: -60.9% nodes, -36.7% time)\n",
        100.0 * (improved->mean_expanded() / jps->mean_expanded() - 1.0),
        100.0 * (improved->mean_us() / jps->mean_us() - 1.0), improved->mean_ratio());
  }
}

std::vector<std::string> scen_files(const ScenArgs& a) {
  std::vector<std::string> files;
  if (!fs::is_directory(a.path)) return {a.path};
  for (const auto& e : fs::recursive_directory_iterator(a.path)) {
    if (e.is_regular_file() && e.path().extension() == ".scen") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw std::invalid_argument("no .scen file under " + a.path);
  if (!a.map.empty()) throw std::invalid_argument("--map needs a single .scen file");
  return files;
}

// Every planner on every query of one file; throws ParseError for a bad file or a query that
// does not fit its map.
std::vector<Tally> run_file(const ScenArgs& a, const std::string& file, const std::vector<Entry>& planners,
                            std::string& title) {
  const std::vector<io::ScenQuery> queries = io::read_scen(file);
  const std::string map_path = a.map.empty() ? find_map(file, queries) : a.map;
  const Grid grid = io::read_movingai_map(map_path).grid;
  for (const io::ScenQuery& q : queries) {
    if (q.map_width != grid.width() || q.map_height != grid.height()) {
      throw io::ParseError(file, q.line,
                           fmt::format("query is for a {} x {} map, {} is {} x {}", q.map_width, q.map_height,
                                       map_path, grid.width(), grid.height()));
    }
  }
  std::vector<Tally> tallies;
  for (const Entry& p : planners)
    tallies.push_back(run_planner(p, grid, queries, a.every, a.flags.timeout_ms));
  title = fmt::format("{} ({} x {}, {} queries)", fs::path(file).filename().string(), grid.width(),
                      grid.height(), queries.size());
  return tallies;
}

int run_scen(const ScenArgs& a) {
  if (a.every < 1) throw std::invalid_argument("--every must be >= 1");
  const std::vector<std::string> files = scen_files(a);
  const std::vector<Entry> planners = entries(a);
  std::string jsonl;  // written at the end, whole (a failed run leaves the old file)
  auto emit = [&](const std::string& scen, const Tally& t) {
    const std::string line = json_line(scen, t);
    if (a.json) fmt::print("{}\n", line);
    jsonl += line + "\n";
  };
  std::vector<Tally> totals(planners.size());
  for (size_t i = 0; i < planners.size(); ++i) totals[i].planner = planners[i].label;
  bool bad = false;
  std::vector<std::string> skipped;  // a directory goes on after a bad file, and says so
  for (const std::string& file : files) {
    std::string title;
    std::vector<Tally> tallies;
    try {
      tallies = run_file(a, file, planners, title);
    } catch (const io::ParseError& e) {
      if (files.size() == 1) throw;
      fmt::print(stderr, "gridnav bench scen: skipped: {}\n", e.what());
      skipped.push_back(file);
      continue;
    }
    for (size_t i = 0; i < planners.size(); ++i) {
      totals[i].add(tallies[i]);
      bad = bad || tallies[i].invalid > 0;
    }
    for (const Tally& t : tallies) emit(fs::path(file).filename().string(), t);
    if (!a.json) print_table(title, tallies);
    std::fflush(stdout);
  }
  if (files.size() > 1) {
    for (const Tally& t : totals) emit("all", t);
    if (!a.json) print_table(fmt::format("all {} scenario files", files.size() - skipped.size()), totals);
  }
  if (!a.jsonl.empty()) write_file_atomic(a.jsonl, jsonl);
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

std::vector<Entry> ablation_entries(const plan::PlannerOptions& base) {
  plan::PlannerOptions prune = base, weight = base, none = base;
  prune.improved.weight = plan::WeightForm::None;
  weight.improved.quadrant_pruning = false;
  none.improved.weight = plan::WeightForm::None;
  none.improved.quadrant_pruning = false;
  return {{"jps-imp:prune", "jps-improved", prune},
          {"jps-imp:weight", "jps-improved", weight},
          {"jps-imp:none", "jps-improved", none}};
}

std::string find_map(const std::string& scen, const std::vector<io::ScenQuery>& queries) {
  const fs::path dir = fs::path(scen).parent_path();
  std::vector<fs::path> tried;
  if (!queries.empty()) {
    const std::string base = fs::path(queries.front().map).filename().string();
    tried.push_back(dir / base);
  }
  std::string stem = fs::path(scen).filename().string();
  if (stem.size() > 5 && stem.ends_with(".scen")) tried.push_back(dir / stem.substr(0, stem.size() - 5));
  for (const auto& p : tried) {
    if (fs::is_regular_file(p)) return p.string();
  }
  std::string list;
  for (const auto& p : tried) {
    list += ' ';  // not " " + p.string(): GCC 12 warns falsely on that (-Wstringop-overflow)
    list += p.string();
  }
  throw io::ParseError(scen, 0, "cannot find its map (looked for" + list + "); pass --map");
}

Tally run_planner(const Entry& entry, const Grid& grid, const std::vector<io::ScenQuery>& queries,
                  int64_t every, double timeout_ms) {
  auto planner = plan::make_planner(entry.planner, grid, entry.options);
  Tally t;
  t.planner = entry.label;
  t.times_us.reserve(queries.size());
  for (size_t i = 0; i < queries.size(); i += size_t(every)) {
    const io::ScenQuery& q = queries[i];
    plan::PlanQuery query;
    query.start = io::from_movingai(q.start, grid.height());
    query.goal = io::from_movingai(q.goal, grid.height());
    query.time_budget = std::chrono::microseconds(int64_t(timeout_ms * 1000.0));
    const plan::PlanResult r = planner->plan(query);
    ++t.queries;
    t.times_us.push_back(r.stats.search_us);
    t.expanded_sum += double(r.stats.expanded);
    t.fallbacks += r.stats.fallback ? 1 : 0;
    if (!r.ok()) {
      ++t.failed;
      continue;
    }
    const double tol = std::max(1e-4, 1e-4 * q.optimal);
    if (!plan::path_is_valid(grid, r.cells, query.start, query.goal)) {
      ++t.invalid;
    } else if (r.stats.length < q.optimal - tol) {
      ++t.optimum_wrong;  // a valid path can be no shorter than the true optimum
      if (t.optimum_wrong_lines.size() < 5) t.optimum_wrong_lines.push_back(q.line);
    } else if (r.stats.length > q.optimal + tol) {
      ++t.suboptimal;
    } else {
      ++t.optimal;
    }
    const double ratio = q.optimal > 0.0 ? r.stats.length / q.optimal : 1.0;
    t.max_ratio = std::max(t.max_ratio, ratio);
    t.ratio_sum += ratio;
  }
  return t;
}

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
  scen->add_option("--jsonl", args->jsonl, "Also write those JSON lines to this file");
  args->flags.add_to(*scen, false);
  scen->callback([args, &run] { run = [args] { return run_scen(*args); }; });
  add_bench_smooth_command(*bench, run);
  add_bench_barn_command(*bench, run);
  add_bench_mrpb_command(*bench, run);
  add_bench_dynamic_command(*bench, run);
  add_bench_phases_command(*bench, run);
}

}  // namespace gridnav::app
