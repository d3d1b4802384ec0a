// gridnav bench dynamic: randomized worlds of moving obstacles at three densities.
#include <fmt/core.h>

#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "common.hpp"
#include "gridnav/sim/dynamic_worlds.hpp"
#include "suites.hpp"

namespace gridnav::app {
namespace {

sim::NavigatorParams dynamic_navigator(bool improved) {
  sim::NavigatorParams p = suite_navigator(improved);
  auto& r = p.dwa.robot;
  r.radius = 0.25;
  r.v_max = 1.0;
  r.v_min = -0.3;  // backing off is the only answer to a mover coming straight on
  p.dwa.d_safe = 0.3;
  p.goal_tolerance = 0.5;
  // In the open the sub-goal must stay ahead of the rollouts (improved, 100 worlds a level,
  // measured once with it off: easy 82% -> 94%, medium 46% -> 78%, hard 22% -> 42%).
  p.adaptive_lookahead = true;
  return p;
}

}  // namespace

std::vector<nlohmann::json> dynamic_suite(const DynamicArgs& a) {
  if (a.count < 1) throw std::invalid_argument("--count must be at least 1");
  struct Evaluation {
    std::string name;
    sim::NavigatorParams params;
  };
  std::vector<Evaluation> evaluations;
  for (const bool improved : dwa_evaluations(a.evaluation)) {
    evaluations.push_back({improved ? "improved" : "classic", dynamic_navigator(improved)});
  }
  if (a.ablation) {
    evaluations.push_back({"improved-no-subgoal", dynamic_navigator(true)});
    evaluations.back().params.dwa.subgoal_heading = false;
  }
  const auto& levels = sim::dynamic_levels();
  const unsigned jobs = thread_count(a.jobs);
  std::vector<nlohmann::json> out;
  for (const Evaluation& e : evaluations) {
    const sim::NavigatorParams& params = e.params;
    const char* dwa = e.name.c_str();
    for (size_t l = 0; l < levels.size(); ++l) {
      const sim::DynamicLevel& level = levels[l];
      std::vector<sim::EpisodeResult> results(size_t(a.count));
      const auto t0 = std::chrono::steady_clock::now();
      parallel_for(results.size(), a.jobs, fmt::format("{} DWA, {}", dwa, level.name), [&](size_t i) {
        // One world per (seed, level, index), the same for both evaluations.
        const uint64_t seed = a.seed * 1000003ULL + l * 10007ULL + i;
        const sim::DynamicCase c = sim::make_dynamic_case(level, seed);
        results[i] = sim::run_episode(c.world, c.spec, params);
      });
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      int success = 0, collision = 0, timeout = 0;
      double time = 0.0, cycle = 0.0, clearance = 0.0;
      for (const sim::EpisodeResult& r : results) {
        success += r.success;
        collision += r.collision;
        timeout += r.timeout || r.no_path;
        if (r.success) time += r.time_s;
        cycle += r.mean_cycle_us;
        clearance += r.min_clearance;
      }
      const double n = double(results.size());
      nlohmann::json j;
      j["dwa"] = dwa;
      j["level"] = level.name;
      j["movers"] = level.movers;
      j["speed_min"] = level.speed_min;
      j["speed_max"] = level.speed_max;
      j["worlds"] = results.size();
      j["seed"] = a.seed;
      j["success_rate"] = success / n;
      j["collision_rate"] = collision / n;
      j["timeout_rate"] = timeout / n;
      j["mean_time_s"] = success > 0 ? time / success : 0.0;
      j["mean_min_clearance"] = clearance / n;
      j["mean_cycle_us"] = cycle / n;
      j["wall_s"] = wall;
      j["threads"] = jobs;
      out.push_back(std::move(j));
    }
  }
  return out;
}

namespace {

int run_dynamic(const DynamicArgs& a) {
  for (const nlohmann::json& j : dynamic_suite(a)) {
    if (a.json) {
      fmt::print("{}\n", j.dump());
      continue;
    }
    fmt::print(
        "dynamic, {} DWA, {:6} ({:2} movers, {:.1f}-{:.1f} m/s), {} worlds: success {:5.1f}%, "
        "collision {:5.1f}%, timeout {:5.1f}%, mean time {:.1f} s, control cycle {:.0f} us, "
        "wall {:.1f} s on {} threads\n",
        j["dwa"].get<std::string>(), j["level"].get<std::string>(), j["movers"].get<int>(),
        j["speed_min"].get<double>(), j["speed_max"].get<double>(), j["worlds"].get<int>(),
        100.0 * j["success_rate"].get<double>(), 100.0 * j["collision_rate"].get<double>(),
        100.0 * j["timeout_rate"].get<double>(), j["mean_time_s"].get<double>(),
        j["mean_cycle_us"].get<double>(), j["wall_s"].get<double>(), j["threads"].get<unsigned>());
  }
  if (!a.json) {
    fmt::print(
        "(the movers do not give way: a collision may be a mover running into a robot that "
        "has stopped or cannot back off fast enough)\n");
  }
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
  sub->add_option("--dwa", args->evaluation, "classic, improved or both")->capture_default_str();
  sub->add_option("--jobs", args->jobs, "Threads (0: all cores)")->capture_default_str();
  sub->add_flag("--json", args->json, "One JSON object per evaluation and level");
  sub->add_flag("--ablation", args->ablation,
                "Also run the improved evaluation without the sub-goal heading (improved-no-subgoal)");
  sub->callback([args, &run] { run = [args] { return run_dynamic(*args); }; });
}

}  // namespace gridnav::app
