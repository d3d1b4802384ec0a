// Google Benchmark: one DWA control cycle of 1,000 rollouts x 30 steps (a 20 x 50 window, dt 0.1,
// predict 3 s) on a BARN-like map with two movers, the classic and the improved evaluation side by
// side. Reports rollouts per second.
#include <benchmark/benchmark.h>

#include <random>

#include "gridnav/control/dwa.hpp"

namespace {

using namespace gridnav;
using namespace gridnav::control;

// Random obstacles at 12% density, none within `clear` cells of the start: with clear = 6 most
// rollouts collide and stop early; with clear = 14 (farther than 3 s at 0.55 m/s) all 1,000 run
// their 30 steps, the worst case.
struct Scene {
  Grid grid{60, 60};  // 0.15 m cells: 9 x 9 m
  ClearanceMap map;
  DwaInput input;
  explicit Scene(int clear) {
    std::mt19937_64 rng(1);
    std::bernoulli_distribution b(0.12);
    for (int32_t y = 0; y < 60; ++y) {
      for (int32_t x = 0; x < 60; ++x) {
        const bool near_start = std::abs(x - 30) < clear && std::abs(y - 10) < clear;
        if (!near_start && b(rng)) grid.set_blocked(x, y, true);
      }
    }
    map = ClearanceMap(grid, 0.15);
    input.pose = {4.5, 1.5, 1.57};
    input.velocity = {0.5, 0.0};
    input.goal = {4.5, 8.5};
    input.subgoal = {4.6, 3.5};
    input.movers.push_back({{1.0, 3.0}, {0.3, 0.0}, 0.2, false, {}});
    input.movers.push_back({{8.0, 4.0}, {-0.2, -0.1}, 0.0, true, {0.3, 0.2}});
  }
};

void BM_DwaCycle(benchmark::State& state, bool improved, int clear) {
  const Scene scene(clear);
  DwaParams p = improved ? DwaParams::improved() : DwaParams::classic();
  p.robot.radius = 0.2;
  p.robot.omega_max = 1.5;
  p.robot.alpha = 3.0;
  p.v_samples = 20;
  p.omega_samples = 50;
  p.braking_constraint = false;  // keep all 1,000 rollouts full length where they do not collide
  DwaPlanner dwa(scene.map, p);
  int64_t rollouts = 0, admissible = 0;
  for (auto _ : state) {
    const DwaResult r = dwa.plan(scene.input);
    benchmark::DoNotOptimize(r.best);
    rollouts += int64_t(r.samples.size());
    admissible += r.admissible_count;
  }
  state.counters["rollouts/s"] = benchmark::Counter(double(rollouts), benchmark::Counter::kIsRate);
  state.counters["rollouts"] = double(rollouts) / double(state.iterations());
  state.counters["admissible"] = double(admissible) / double(state.iterations());
}

}  // namespace

BENCHMARK_CAPTURE(BM_DwaCycle, classic_cluttered, false, 6)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_DwaCycle, improved_cluttered, true, 6)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_DwaCycle, classic_all_full_length, false, 14)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_DwaCycle, improved_all_full_length, true, 14)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
