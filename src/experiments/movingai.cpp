#include "gridnav/experiments/movingai.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "gridnav/io/error.hpp"

namespace gridnav::experiments {
namespace {

namespace fs = std::filesystem;

}  // namespace

std::vector<PlannerEntry> ablation_entries(const plan::PlannerOptions& base) {
  plan::PlannerOptions prune = base, weight = base, none = base;
  prune.improved.weight = plan::WeightForm::None;
  weight.improved.quadrant_pruning = false;
  none.improved.weight = plan::WeightForm::None;
  none.improved.quadrant_pruning = false;
  return {{"jps-imp:prune", "jps-improved", prune},
          {"jps-imp:weight", "jps-improved", weight},
          {"jps-imp:none", "jps-improved", none}};
}

PlannerEntry literal_weight_entry(const plan::PlannerOptions& base) {
  static_assert(plan::kLiteralWeightScale == 1.0, "kLiteralLabel names the literal k");
  plan::PlannerOptions literal = base;
  literal.improved.weight_scale = plan::kLiteralWeightScale;
  return {kLiteralLabel, "jps-improved", literal};
}

void Tally::add(const Tally& o) {
  queries += o.queries;
  optimal += o.optimal;
  suboptimal += o.suboptimal;
  failed += o.failed;
  invalid += o.invalid;
  fallbacks += o.fallbacks;
  optimum_wrong += o.optimum_wrong;
  max_ratio = std::max(max_ratio, o.max_ratio);
  ratio_sum += o.ratio_sum;
  expanded_sum += o.expanded_sum;
  times_us.insert(times_us.end(), o.times_us.begin(), o.times_us.end());
  builds += o.builds;
  preprocess_us += o.preprocess_us;
  preprocess_bytes = std::max(preprocess_bytes, o.preprocess_bytes);
}

double Tally::mean_us() const {
  double s = 0.0;
  for (const double t : times_us) s += t;
  return times_us.empty() ? 0.0 : s / double(times_us.size());
}

double Tally::p95_us() const {
  if (times_us.empty()) return 0.0;
  std::vector<double> t = times_us;
  const size_t k = size_t(std::ceil(0.95 * double(t.size()))) - 1;
  std::nth_element(t.begin(), t.begin() + std::ptrdiff_t(k), t.end());
  return t[k];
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

void Tally::add(const QueryOutcome& q) {
  ++queries;
  times_us.push_back(q.time_us);
  expanded_sum += q.expanded;
  fallbacks += q.fallback ? 1 : 0;
  if (q.status == "failed") {
    ++failed;
    return;
  }
  if (q.status == "invalid") ++invalid;
  if (q.status == "optimum_wrong") {
    ++optimum_wrong;
    if (optimum_wrong_lines.size() < 5) optimum_wrong_lines.push_back(q.line);
  }
  if (q.status == "suboptimal") ++suboptimal;
  if (q.status == "optimal") ++optimal;
  const double ratio = q.optimal > 0.0 ? q.length / q.optimal : 1.0;
  max_ratio = std::max(max_ratio, ratio);
  ratio_sum += ratio;
}

std::string planner_digest(const PlannerEntry& e) {
  const plan::PlannerOptions& o = e.options;
  char text[512];
  std::snprintf(
      text, sizeof text,
      "planner=%s\npruning=%d\nweight=%s\nweight_scale=%.17g\nheuristic=%s\nreopen=%d\nfallback=%d\n"
      "defer_pruned=%d\nturn_penalty=%.17g\nbijps_fallback=%d\ntravel_multiplier=%.17g\ncostmap=%d\n",
      e.planner.c_str(), o.improved.quadrant_pruning, plan::to_string(o.improved.weight),
      o.improved.weight_scale, plan::to_string(o.improved.heuristic), o.improved.reopen, o.improved.fallback,
      o.improved.defer_pruned, o.bijps.turn_penalty, o.bijps.fallback, o.cost.travel_multiplier,
      o.cost.costmap != nullptr);
  return hex_digest(text);
}

namespace {

/// One query planned and judged: valid, and its length against the file's optimum.
QueryOutcome plan_query(plan::GlobalPlanner& planner, const Grid& grid, const io::ScenQuery& q,
                        double timeout_ms) {
  plan::PlanQuery query;
  query.start = io::from_movingai(q.start, grid.height());
  query.goal = io::from_movingai(q.goal, grid.height());
  query.time_budget = std::chrono::microseconds(int64_t(timeout_ms * 1000.0));
  const plan::PlanResult r = planner.plan(query);
  QueryOutcome o;
  o.line = q.line;
  o.optimal = q.optimal;
  o.time_us = r.stats.search_us;
  o.expanded = double(r.stats.expanded);
  o.fallback = r.stats.fallback;
  if (!r.ok()) {
    o.status = "failed";
    return o;
  }
  o.length = r.stats.length;
  const double tol = std::max(1e-4, 1e-4 * q.optimal);
  if (!plan::path_is_valid(grid, r.cells, query.start, query.goal)) {
    o.status = "invalid";
  } else if (r.stats.length < q.optimal - tol) {
    o.status = "optimum_wrong";  // a valid path can be no shorter than the true optimum
  } else if (r.stats.length > q.optimal + tol) {
    o.status = "suboptimal";
  } else {
    o.status = "optimal";
  }
  return o;
}

}  // namespace

Tally run_planner(const PlannerEntry& entry, const Grid& grid, const std::vector<io::ScenQuery>& queries,
                  int64_t every, double timeout_ms, const CampaignHooks& hooks, const std::string& group) {
  if (every < 1) throw std::invalid_argument("--every must be >= 1");
  auto planner = plan::make_planner(entry.planner, grid, entry.options);
  Tally t;
  t.planner = entry.label;
  t.times_us.reserve(queries.size());
  Record r;
  r.key = {"scen", group, entry.label, 0, 0, hooks.on_record || hooks.recorded ? planner_digest(entry) : ""};
  size_t k = 0;  // the queries run so far, for the shard
  for (size_t i = 0; i < queries.size(); i += size_t(every), ++k) {
    r.key.index = size_t(queries[i].line);
    if (!hooks.shard.has(k) || (hooks.recorded && hooks.recorded(r.key))) continue;
    r.query = plan_query(*planner, grid, queries[i], timeout_ms);
    t.add(*r.query);
    if (hooks.on_record) hooks.on_record(r);
  }
  const plan::Preprocessing pre = planner->preprocessing();  // one grid: built once at most
  t.builds = pre.builds;
  t.preprocess_us = pre.last_us;  // 0 when nothing was built
  t.preprocess_bytes = pre.bytes;
  return t;
}

std::vector<std::string> scen_files(const std::string& path) {
  if (!fs::is_directory(path)) return {path};
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(path)) {
    if (e.is_regular_file() && e.path().extension() == ".scen") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw std::invalid_argument("no .scen file under " + path);
  return files;
}

ScenFileResult run_scen_file(const std::string& file, const std::string& map,
                             const std::vector<PlannerEntry>& planners, int64_t every, double timeout_ms,
                             const CampaignHooks& hooks) {
  if (every < 1) throw std::invalid_argument("--every must be >= 1");
  const std::vector<io::ScenQuery> queries = io::read_scen(file);
  ScenFileResult out;
  out.file = file;
  out.map = map.empty() ? find_map(file, queries) : map;
  const Grid grid = io::read_movingai_map(out.map).grid;
  for (const io::ScenQuery& q : queries) {
    if (q.map_width != grid.width() || q.map_height != grid.height()) {
      throw io::ParseError(file, q.line,
                           "query is for a " + std::to_string(q.map_width) + " x " +
                               std::to_string(q.map_height) + " map, " + out.map + " is " +
                               std::to_string(grid.width()) + " x " + std::to_string(grid.height()));
    }
  }
  out.width = grid.width();
  out.height = grid.height();
  out.queries = queries.size();
  for (const PlannerEntry& p : planners)
    out.tallies.push_back(
        run_planner(p, grid, queries, every, timeout_ms, hooks, fs::path(file).filename().string()));
  return out;
}

}  // namespace gridnav::experiments
