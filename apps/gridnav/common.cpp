#include "common.hpp"

#include "gridnav/config/dwa_params.hpp"
#include "gridnav/config/scenario.hpp"
#include "gridnav/core/atomic_file.hpp"
#include "gridnav/report/trace.hpp"

#include <fmt/core.h>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <thread>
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
  app.add_flag("--no-reopen", no_reopen, "jps-improved: never reopen closed nodes");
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
  o.improved.heuristic = plan::parse_base_heuristic(heuristic, "--heuristic");
  o.improved.reopen = !no_reopen;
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

unsigned thread_count(int jobs) {
  if (jobs < 0 || jobs > 1024)
    throw std::invalid_argument("--jobs must be 0 (all cores) .. 1024, got " + std::to_string(jobs));
  return jobs > 0 ? unsigned(jobs) : std::max(1u, std::thread::hardware_concurrency());
}

void parallel_for(size_t n, int jobs, const std::string& label, const std::function<void(size_t)>& task) {
  // The first exception of a task stops the others and is rethrown here (one escaping a thread
  // would end the process in std::terminate); so is a thread that cannot be started.
  const bool bar = isatty(fileno(stderr)) != 0;
  std::atomic<size_t> next{0}, done{0};
  std::mutex lock;
  std::exception_ptr failure;
  auto fail = [&](std::exception_ptr e) {
    const std::lock_guard<std::mutex> guard(lock);
    if (!failure) failure = e;
    next = n;  // no new task starts
  };
  auto worker = [&] {
    for (size_t i; (i = next++) < n;) {
      try {
        task(i);
      } catch (...) {
        fail(std::current_exception());
        return;
      }
      const size_t k = ++done;
      if (bar) {
        const std::lock_guard<std::mutex> guard(lock);
        fmt::print(stderr, "\r{}: {}/{}", label, k, n);
      }
    }
  };
  std::vector<std::thread> pool;
  try {
    for (unsigned k = 0; k < thread_count(jobs); ++k) pool.emplace_back(worker);
  } catch (const std::system_error& e) {
    fail(std::make_exception_ptr(std::runtime_error(
        fmt::format("cannot start {} threads ({}); try fewer --jobs", thread_count(jobs), e.what()))));
  }
  for (auto& t : pool) t.join();
  if (bar) fmt::print(stderr, "\n");
  if (failure) std::rethrow_exception(failure);
}

std::vector<Evaluation> dwa_evaluations(const std::string& which, bool ablation) {
  std::vector<Evaluation> out;
  if (which == "classic" || which == "both") out.push_back({"classic", false, {}});
  if (which == "improved" || which == "both") out.push_back({"improved", true, {}});
  if (out.empty()) throw std::invalid_argument("--dwa must be classic, improved or both");
  if (!ablation) return out;
  using N = sim::NavigatorParams;
  out.push_back({"classic-goal", false, [](N& p) { p.dwa.subgoal_heading = false; }});
  out.push_back({"improved-no-subgoal", true, [](N& p) { p.dwa.subgoal_heading = false; }});
  out.push_back({"improved-no-penalty", true, [](N& p) { p.dwa.safety_penalty = false; }});
  out.push_back(
      {"improved-no-normalization", true, [](N& p) { p.dwa.normalization = control::Normalization::None; }});
  out.push_back({"improved-no-lambda", true, [](N& p) { p.dwa.dynamic_velocity_weight = false; }});
  out.push_back({"improved-no-safe-stop", true, [](N& p) { p.dwa.safe_stop = false; }});
  out.push_back({"improved-no-ttc", true, [](N& p) { p.dwa.mover_time_critic = false; }});
  out.push_back({"improved-no-evasion", true, [](N& p) { p.dwa.evasion = false; }});
  out.push_back({"improved-no-mover-braking", true, [](N& p) { p.dwa.mover_braking = false; }});
  out.push_back({"improved-no-manoeuvres", true, [](N& p) { p.dwa.evasion_manoeuvres = false; }});
  out.push_back({"improved-no-contingency", true, [](N& p) { p.dwa.contingency = false; }});
  out.push_back({"improved-no-arrival", true, [](N& p) { p.dwa.goal_arrival = false; }});
  out.push_back({"improved-lane-gate", true, [](N& p) { p.lane_gate = true; }});  // a switch, off by default
  return out;
}

sim::NavigatorParams evaluation_navigator(const Evaluation& e,
                                          const std::function<sim::NavigatorParams(bool)>& make,
                                          const std::string& dwa_set, const std::string& navigator_set) {
  sim::NavigatorParams p = make(e.improved);
  if (e.ablate) e.ablate(p);
  if (!dwa_set.empty()) p.dwa = config::override_dwa_params(p.dwa, dwa_set, "--dwa-set");
  if (!navigator_set.empty()) p = config::override_navigator_params(p, navigator_set, "--navigator-set");
  return p;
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
  return fmt::format(
      "{}, {} ({} driving into it, {} hit), {}, control cycle {:.0f} / {:.0f} / {:.0f} us (mean / p99 / max)",
      rate("success"), rate("collision"), j["collisions_moving"].get<int>(), j["collisions_hit"].get<int>(),
      rate("timeout"), j["cycle_mean_us"].get<double>(), j["cycle_p99_us"].get<double>(),
      j["cycle_max_us"].get<double>());
}

std::string paired_text(const std::string& a, const std::vector<bool>& ra, const std::string& b,
                        const std::vector<bool>& rb) {
  return report::mcnemar(ra, rb).text(a, b);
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
