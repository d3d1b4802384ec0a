// Uses the installed library as a robot's code would: a map, the improved JPS, the B-spline, one
// DWA cycle, a simulated episode. Exit 0 only when every step did what it should.
#include <gridnav/control/dwa.hpp>
#include <gridnav/core/clearance.hpp>
#include <gridnav/core/distance_field.hpp>
#include <gridnav/plan/planner.hpp>
#include <gridnav/sim/episode.hpp>
#include <gridnav/smooth/smoother.hpp>

#include <cstdio>

int main() {
  using namespace gridnav;
  Grid map{40, 20};
  for (int32_t y = 0; y < 15; ++y) map.set_blocked(20, y, true);  // a wall with a gap at the top
  const Grid planning = inflate(map, 1.0);
  auto planner = plan::make_planner("jps-improved", planning);
  const plan::PlanResult r = planner->plan({{2, 2}, {37, 2}, {}, {}});
  if (!r.ok() || !plan::path_is_valid(planning, r.cells, {2, 2}, {37, 2})) {
    std::printf("plan failed: %s\n", std::string(plan::to_string(r.status)).c_str());
    return 1;
  }
  const ClearanceMap clearance(map, 0.25);
  smooth::SmoothOptions o;
  o.radius = 0.2;
  const smooth::SmoothResult curve = smooth::smooth_path(r.waypoints, clearance, o);
  control::DwaPlanner dwa(clearance, control::DwaParams::improved());
  const control::DwaResult step = dwa.plan({{0.625, 0.625, 0.0}, {}, {9.4, 0.6}, {1.5, 1.5}, {}});
  sim::World world;
  world.truth = map;
  world.known = map;
  world.resolution = 0.25;
  const sim::EpisodeResult e =
      sim::run_episode(world, {{0.625, 0.625, 0.0}, {9.4, 0.625}, 120.0, 0.3, false}, {});
  std::printf(
      "path %.2f cells, %lld expanded; curve %.2f m, least clearance %.3f m; DWA v %.2f m/s; episode %s in "
      "%.1f s\n",
      r.stats.length, static_cast<long long>(r.stats.expanded), curve.length, curve.min_clearance,
      step.command.v, e.success ? "reached" : "FAILED", e.time_s);
  return curve.fallback || curve.min_clearance < 0.2 || step.status != control::DwaResult::Status::Ok ||
         !e.success;
}
