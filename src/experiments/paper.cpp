#include "gridnav/experiments/paper.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "gridnav/core/clearance.hpp"
#include "gridnav/io/error.hpp"
#include "gridnav/io/movingai.hpp"
#include "gridnav/report/trace.hpp"
#include "gridnav/sim/encounters.hpp"

namespace gridnav::experiments {
namespace {

namespace fs = std::filesystem;

}  // namespace

std::vector<PlannerEntry> table2_entries() {
  std::vector<PlannerEntry> out;
  for (const char* name : {"astar", "jps", "bijps", "jps-improved"}) out.push_back({name, name, {}});
  out.push_back(literal_weight_entry({}));
  for (PlannerEntry& e : ablation_entries({})) out.push_back(std::move(e));
  return out;
}

void time_planner(plan::GlobalPlanner& planner, const plan::PlanQuery& query, int runs, PlannerRun& out) {
  const double one = std::max(0.05, planner.plan(query).stats.search_us);  // also warms the caches
  out.repeats = int(std::clamp(std::ceil(2000.0 / one), 1.0, 100000.0));
  double sum = 0.0, best = INFINITY;
  for (int r = 0; r < runs; ++r) {
    double us = 0.0;
    for (int k = 0; k < out.repeats; ++k) us += planner.plan(query).stats.search_us;
    us /= out.repeats;
    out.run_us.push_back(us);
    sum += us;
    best = std::min(best, us);
  }
  out.time_us = sum / runs;
  out.time_min_us = best;
}

const PlannerRun& MapTable::run(const std::string& label) const {
  for (const PlannerRun& p : planners) {
    if (p.label == label) return p;
  }
  throw std::logic_error("no planner " + label + " in the table of " + name);
}

const Tally& SetTable::tally(const std::string& label) const {
  for (const Tally& t : tallies) {
    if (t.planner == label) return t;
  }
  throw std::logic_error("no planner " + label + " in the table of " + name);
}

MapTable map_table(const std::string& experiments, const std::string& name, int runs) {
  MapTable t;
  t.name = name;
  const std::string path = (fs::path(experiments) / "scenarios" / (name + "_static.yaml")).string();
  t.scenario = config::read_scenario(path);
  const sim::World& w = t.scenario.world;
  const Grid& grid = w.truth;
  t.start = w.cell_at({t.scenario.episode.start.x, t.scenario.episode.start.y});
  t.goal = w.cell_at(t.scenario.episode.goal);
  const plan::PlanResult optimum = plan::make_planner("dijkstra", grid)->plan({t.start, t.goal, {}, {}});
  if (!optimum.ok()) {
    throw io::ParseError(path, 0,
                         "no path between its start and goal cells on the map (" +
                             std::string(plan::to_string(optimum.status)) + ")");
  }
  t.optimal_m = optimum.stats.length * w.resolution;
  for (const PlannerEntry& e : table2_entries()) {
    auto planner = plan::make_planner(e.planner, grid, e.options);
    PlannerRun run;
    run.label = e.label;
    plan::PlanQuery query{t.start, t.goal, {}, {}};
    query.record_expanded = true;
    run.result = planner->plan(query);
    run.length_m = run.result.stats.length * w.resolution;
    run.ratio = optimum.stats.length > 0.0 ? run.result.stats.length / optimum.stats.length : 1.0;
    query.record_expanded = false;
    time_planner(*planner, query, runs, run);
    t.planners.push_back(std::move(run));
  }
  // The curve as a point robot's: kept sqrt(2)/2 cell from every blocked cell's centre, so it
  // never enters a blocked cell.
  const ClearanceMap clearance(grid, w.resolution, w.origin);
  smooth::SmoothOptions o;
  o.radius = t.curve_radius_m = std::sqrt(0.5) * w.resolution;
  t.curve = smooth::smooth_path(t.run("jps-improved").result.waypoints, clearance, o);
  for (const char* label : {"astar", "jps", "bijps", "jps-improved"}) {
    for (const smooth::SplineKind kind : {smooth::SplineKind::Approximate, smooth::SplineKind::Interpolate}) {
      o.spline = kind;
      const smooth::SmoothResult r = smooth::smooth_path(t.run(label).result.waypoints, clearance, o);
      t.splines.push_back({label, kind, r.length_increase, r.fallback});
    }
  }
  return t;
}

std::vector<SetTable> movingai_tables(const std::string& movingai, int64_t every) {
  return movingai_tables(movingai, every, table2_entries());
}

std::vector<SetTable> movingai_tables(const std::string& movingai, int64_t every,
                                      const std::vector<PlannerEntry>& entries) {
  if (!fs::is_directory(movingai)) {
    throw std::invalid_argument(movingai + ": no such directory (the Moving AI data; pass --data)");
  }
  // The sets: the subdirectories, and the directory itself when it holds .scen files.
  std::vector<fs::path> sets{movingai};
  for (const auto& e : fs::directory_iterator(movingai)) {
    if (e.is_directory()) sets.push_back(e.path());
  }
  std::sort(sets.begin() + 1, sets.end());
  std::vector<SetTable> out;
  SetTable all{"all", 0, {}};
  auto named = [](const std::string& label) {
    Tally t;
    t.planner = label;
    return t;
  };
  for (const PlannerEntry& e : entries) all.tallies.push_back(named(e.label));
  for (const fs::path& set : sets) {
    std::vector<std::string> files;
    for (const auto& e : fs::directory_iterator(set)) {
      if (e.is_regular_file() && e.path().extension() == ".scen") files.push_back(e.path().string());
    }
    if (files.empty()) continue;
    std::sort(files.begin(), files.end());
    SetTable table{fs::path(set).lexically_normal().filename().string(), int(files.size()), {}};
    if (table.name.empty()) table.name = fs::path(set).lexically_normal().parent_path().filename().string();
    for (const PlannerEntry& e : entries) table.tallies.push_back(named(e.label));
    for (const std::string& file : files) {
      const std::vector<io::ScenQuery> queries = io::read_scen(file);
      const Grid grid = io::read_movingai_map(find_map(file, queries)).grid;
      for (size_t i = 0; i < entries.size(); ++i) {
        const Tally one = run_planner(entries[i], grid, queries, every, 0.0);
        table.tallies[i].add(one);
        all.tallies[i].add(one);
      }
    }
    all.maps += table.maps;
    out.push_back(std::move(table));
  }
  if (out.empty()) throw std::invalid_argument(movingai + ": no directory of .scen files under it");
  out.push_back(std::move(all));
  return out;
}

DynamicRun dynamic_run(const std::string& experiments, const std::string& name, bool improved, int runs) {
  config::Scenario s =
      config::read_scenario((fs::path(experiments) / "scenarios" / (name + ".yaml")).string());
  if (!improved) {
    s.navigator.dwa = control::DwaParams::classic_for(s.navigator.dwa);
  }
  DynamicRun out;
  out.scenario = name;
  out.dwa = improved ? "improved" : "classic";
  double cycle = 0.0, run_ms = 0.0;
  for (int r = 0; r < runs; ++r) {
    sim::EpisodeSpec spec = s.episode;
    spec.record_trace = r == 0;
    spec.record_search = r == 0;  // the replay page's expanded nodes and rollouts
    const sim::EpisodeResult result = sim::run_episode(s.world, spec, s.navigator);
    cycle += result.mean_cycle_us;
    run_ms += result.mean_cycle_us * result.steps / 1000.0;
    if (r == 0) out.result = result;
  }
  out.cycle_us = cycle / runs;
  out.run_ms = run_ms / runs;
  const sim::EpisodeResult alone = report::run_without_movers(s);
  out.trace_json = report::trace_json(s, out.result, &alone);
  if (!out.result.plans.empty() && out.result.plans.front().found) {
    const auto& ref = out.result.plans.front().reference;
    out.reference_points = ref.size();
    for (size_t i = 1; i < ref.size(); ++i) {
      out.reference_length += std::hypot(ref[i].x - ref[i - 1].x, ref[i].y - ref[i - 1].y);
    }
  }
  out.encounters =
      sim::mover_encounters(s.world, out.result, s.navigator.dwa.robot.radius, 2.0, &alone.trace);
  out.chatter = sim::angular_chatter(out.result.trace);
  out.chatter_alone = sim::angular_chatter(alone.trace);
  return out;
}

}  // namespace gridnav::experiments
