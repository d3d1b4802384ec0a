#include "common.hpp"

#include "gridnav/config/dwa_params.hpp"
#include "gridnav/config/scenario.hpp"
#include "gridnav/core/atomic_file.hpp"
#include "gridnav/report/trace.hpp"

#include <fmt/core.h>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace gridnav::app {
namespace {

template <class E, size_t N>
std::vector<std::string> names_of(const EnumNames<E, N>& names) {
  std::vector<std::string> out;
  for (const auto& [value, name] : names) out.emplace_back(name);
  return out;
}

}  // namespace

Cell parse_cell(const std::string& text, const std::string& what) {
  const size_t comma = text.find(',');
  auto parse = [&](std::string_view s, int32_t& out) {
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    return !s.empty() && ec == std::errc() && p == s.data() + s.size();
  };
  Cell c;
  if (comma == std::string::npos || !parse(std::string_view(text).substr(0, comma), c.x) ||
      !parse(std::string_view(text).substr(comma + 1), c.y)) {
    throw std::invalid_argument(what + " must be two integers X,Y (cells), got '" + text + "'");
  }
  return c;
}

Pose2D parse_pose(const std::string& text, const std::string& what, bool* has_yaw) {
  std::vector<double> v;
  size_t from = 0;
  while (from <= text.size() && v.size() < 4) {
    const size_t comma = std::min(text.find(',', from), text.size());
    const std::string_view part = std::string_view(text).substr(from, comma - from);
    double x = 0.0;
    const auto [p, ec] = std::from_chars(part.data(), part.data() + part.size(), x);
    if (part.empty() || ec != std::errc() || p != part.data() + part.size() || !std::isfinite(x))
      v.push_back(NAN);
    else
      v.push_back(x);
    from = comma + 1;
  }
  if ((v.size() != 2 && v.size() != 3) ||
      std::any_of(v.begin(), v.end(), [](double x) { return std::isnan(x); })) {
    throw std::invalid_argument(what +
                                " must be X,Y or X,Y,YAW (finite numbers: metres in the map frame, yaw in "
                                "radians), got '" +
                                text + "'");
  }
  if (has_yaw) *has_yaw = v.size() == 3;
  return {v[0], v[1], v.size() == 3 ? v[2] : 0.0};
}

void PlannerFlags::add_to(CLI::App& app, bool planner_flag) {
  if (planner_flag) {
    std::string names;
    for (const auto& n : plan::planner_names()) names += (names.empty() ? "" : ", ") + n;
    app.add_option("--planner", planner, "Global planner: " + names + " (jps-improved: the paper's)")
        ->capture_default_str()
        ->check(CLI::IsMember(plan::planner_names()));
  }
  app.add_flag("--no-pruning", no_pruning, "jps-improved: no quadrant pruning (ablation)");
  app.add_option("--weight", weight, "jps-improved heuristic weight")
      ->capture_default_str()
      ->check(CLI::IsMember(names_of(plan::kWeightFormNames)));
  app.add_option("--heuristic", heuristic, "jps-improved base heuristic")
      ->capture_default_str()
      ->check(CLI::IsMember(names_of(plan::kBaseHeuristicNames)));
  app.add_option("--weight-scale", weight_scale,
                 "jps-improved: k, the weight's scale (w = 1 + k sin(min(alpha / beta, pi / 2)))")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  app.add_flag("--no-reopen", no_reopen, "jps-improved: never reopen closed nodes");
  app.add_flag("--defer-pruned", defer_pruned,
               "jps-improved: defer the quadrant-pruned directions until the open list runs empty (complete "
               "without the fallback)");
  app.add_flag("--no-fallback", no_fallback,
               "jps-improved/bijps: no complete fallback search (report the failure)");
  app.add_option("--turn-penalty", turn_penalty, "bijps turn penalty [cells]")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--timeout-ms", timeout_ms, "Time budget per search [ms], 0 = none")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--cost-multiplier", cost_multiplier,
                 "astar/dijkstra on a costmap: a move costs its length (1 + this x cost / 252)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
}

plan::PlannerOptions PlannerFlags::options() const {
  plan::PlannerOptions o;
  o.improved.quadrant_pruning = !no_pruning;
  o.improved.weight = plan::parse_weight_form(weight, "--weight");
  o.improved.weight_scale = weight_scale;
  o.improved.heuristic = plan::parse_base_heuristic(heuristic, "--heuristic");
  o.improved.reopen = !no_reopen;
  o.improved.defer_pruned = defer_pruned;
  o.improved.fallback = !no_fallback;
  o.bijps.fallback = !no_fallback;
  o.bijps.turn_penalty = turn_penalty;
  o.cost.travel_multiplier = cost_multiplier;
  return o;
}

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0;
}

void progress_line(const std::string& label, size_t done, size_t n) {
  if (isatty(fileno(stderr)) == 0) return;
  fmt::print(stderr, "\r{}: {}/{}{}", label, done, n, done == n ? "\n" : "");
}

experiments::RunOptions run_options(int jobs, const std::string& traces) {
  experiments::RunOptions o;
  o.jobs = jobs;
  o.progress = progress_line;
  if (!traces.empty()) {
    o.record_traces = true;
    o.on_miss = [traces](const experiments::SuiteMiss& m) {
      std::filesystem::create_directories(traces);  // at the first miss: a refused run makes none
      write_case_trace(traces, m.name, *m.world, *m.spec, *m.navigator, *m.result);
    };
  }
  return o;
}

void add_evaluation_flags(CLI::App& sub, std::string& dwa, bool& ablation, std::string& dwa_set,
                          std::string& navigator_set) {
  sub.add_option("--dwa", dwa, "classic, improved or both")->capture_default_str();
  sub.add_flag("--ablation", ablation,
               "Also classic-goal and the improved evaluation without each term and safety mechanism");
  sub.add_option("--dwa-set", dwa_set, "DWA parameters over the suite's, as YAML: \"{stand_time: 2}\"");
  sub.add_option("--navigator-set", navigator_set,
                 "Navigator parameters over the suite's, as YAML (a scenario's navigator: keys and planner): "
                 "\"{planner: astar, costmap: true}\"");
}

nlohmann::json outcome_json(const report::OutcomeSummary& s) {
  nlohmann::json j;
  auto rate = [&](const char* key, const report::Rate& r) {
    j[std::string(key) + "_rate"] = r.value;
    j[std::string(key) + "_ci"] = {r.lo, r.hi};
  };
  j["worlds"] = s.success.n;
  rate("success", s.success);
  rate("collision", s.collision);
  rate("timeout", s.timeout);
  j["collisions_moving"] = s.collisions_moving;
  j["collisions_hit"] = s.collisions_hit;
  j["mean_time_s"] = s.mean_time_s;
  j["mean_min_clearance"] = s.mean_min_clearance;
  j["mean_time_below_safe_s"] = s.mean_time_below_safe;
  j["cycle_mean_us"] = s.cycle.mean;
  j["cycle_p99_us"] = s.cycle.p99;
  j["cycle_max_us"] = s.cycle.max;
  return j;
}

std::string outcome_text(const nlohmann::json& j) {
  auto rate = [&](const char* key) {
    const std::string k(key);
    return fmt::format("{} {:.1f}% [{:.1f}, {:.1f}]", k, 100 * j[k + "_rate"].get<double>(),
                       100 * j[k + "_ci"][0].get<double>(), 100 * j[k + "_ci"][1].get<double>());
  };
  const std::string outcome =
      fmt::format("{}, {} ({} driving into it, {} hit), {}", rate("success"), rate("collision"),
                  j["collisions_moving"].get<int>(), j["collisions_hit"].get<int>(), rate("timeout"));
  if (!j.contains("cycle_mean_us")) return outcome;
  return fmt::format("{}, control cycle {:.0f} / {:.0f} / {:.0f} us (mean / p99 / max)", outcome,
                     j["cycle_mean_us"].get<double>(), j["cycle_p99_us"].get<double>(),
                     j["cycle_max_us"].get<double>());
}

void write_case_trace(const std::string& dir, const std::string& name, const sim::World& world,
                      const sim::EpisodeSpec& spec, const sim::NavigatorParams& params,
                      const sim::EpisodeResult& result) {
  namespace fs = std::filesystem;
  config::Scenario s;
  s.name = name;
  s.world = world;
  s.episode = spec;
  s.navigator = params;
  write_file_atomic((fs::path(dir) / (name + ".json")).string(), report::trace_json(s, result));
}

}  // namespace gridnav::app
