#include "gridnav/experiments/movingai.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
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

Tally run_planner(const PlannerEntry& entry, const Grid& grid, const std::vector<io::ScenQuery>& queries,
                  int64_t every, double timeout_ms) {
  if (every < 1) throw std::invalid_argument("--every must be >= 1");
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
                             const std::vector<PlannerEntry>& planners, int64_t every, double timeout_ms) {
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
    out.tallies.push_back(run_planner(p, grid, queries, every, timeout_ms));
  return out;
}

}  // namespace gridnav::experiments
