// Smoothing on real data: every sampled jump-point path of the Moving AI sets and the path of
// every BARN world keeps the required clearance, keeps its endpoints, and adds little length.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "gridnav/core/distance_field.hpp"
#include "gridnav/io/movingai.hpp"
#include "gridnav/io/npy.hpp"
#include "gridnav/plan/planner.hpp"
#include "gridnav/smooth/smoother.hpp"

namespace gridnav::smooth {
namespace {

namespace fs = std::filesystem;

bool have_data() {
  if (fs::is_directory(GRIDNAV_SHARED_DATA)) return true;
  if (std::getenv("CI") != nullptr) ADD_FAILURE() << "no shared data at " GRIDNAV_SHARED_DATA;
  return false;
}

struct Tally {
  std::vector<double> increase;
  int fallbacks = 0, repaired = 0;
  double least_margin = 1e300;  // min over paths of (min clearance - radius)
  void report(const char* what) {
    std::sort(increase.begin(), increase.end());
    const double median = increase[increase.size() / 2];
    std::printf(
        "%s: %zu paths, length increase median %.4f%% max %.4f%%, %d repaired, "
        "%d polyline fallbacks, least clearance margin %.6f\n",
        what, increase.size(), 100 * median, 100 * increase.back(), repaired, fallbacks, least_margin);
    EXPECT_LT(median, 0.02);
  }
};

void check(const SmoothResult& r, const ClearanceMap& m, Cell s, Cell t, double radius, Tally& tally,
           const std::string& where) {
  ASSERT_GE(r.min_clearance, radius) << where;
  ASSERT_NEAR(r.samples.front().pose.x, m.centre(s).x, 1e-9) << where;
  ASSERT_NEAR(r.samples.front().pose.y, m.centre(s).y, 1e-9) << where;
  ASSERT_NEAR(r.samples.back().pose.x, m.centre(t).x, 1e-9) << where;
  ASSERT_NEAR(r.samples.back().pose.y, m.centre(t).y, 1e-9) << where;
  tally.increase.push_back(r.length_increase);
  tally.fallbacks += r.fallback;
  tally.repaired += r.repaired > 0;
  tally.least_margin = std::min(tally.least_margin, r.min_clearance - radius);
}

TEST(SmoothingSuite, MovingAiJumpPointPaths) {
  if (!have_data()) GTEST_SKIP();
  Tally tally;
  // Paths on the raw maps; the curve must keep more than sqrt(2)/2 cell from every blocked cell
  // centre, which is to say it never enters a blocked cell (the polyline keeps >= 1 cell).
  const double radius = std::sqrt(0.5) + 1e-9;
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(GRIDNAV_SHARED_DATA "/movingai")) {
    if (e.path().extension() == ".scen") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  for (const std::string& file : files) {
    const auto queries = io::read_scen(file);
    const Grid grid = io::read_movingai_map(
                          (fs::path(file).parent_path() / fs::path(queries.front().map).filename()).string())
                          .grid;
    const ClearanceMap map(grid, 1.0);
    auto planner = plan::make_planner("jps-improved", grid);
    SmoothOptions o;
    o.radius = radius;
    for (size_t i = 0; i < queries.size(); i += 20) {
      const Cell s = io::from_movingai(queries[i].start, grid.height());
      const Cell t = io::from_movingai(queries[i].goal, grid.height());
      const plan::PlanResult p = planner->plan({s, t, {}, {}});
      ASSERT_TRUE(p.ok());
      check(smooth_path(p.waypoints, map, o), map, s, t, radius, tally,
            file + ":" + std::to_string(queries[i].line));
    }
  }
  tally.report("Moving AI (every 20th query, radius sqrt(2)/2 cell)");
}

TEST(SmoothingSuite, BarnWorldsWithTheCspaceRadius) {
  if (!have_data()) GTEST_SKIP();
  const auto grids = io::read_npy_grids(GRIDNAV_SHARED_DATA "/barn/all_300_grids.npy");
  ASSERT_EQ(grids.size(), 300u);
  std::ifstream in(GRIDNAV_SHARED_DATA "/barn/metadata.json");
  const nlohmann::json meta = nlohmann::json::parse(in);
  const double res = 0.15, radius_cells = 2.0;  // BARN: 0.15 m cells, Jackal c-space 2 cells
  Tally tally;
  int planned = 0;
  for (size_t w = 0; w < 300; ++w) {
    const Grid planning = inflate(grids[w], radius_cells);
    const auto& m = meta[w];
    const Cell s{m["path_start_rc"][1].get<int>(), 29 - m["path_start_rc"][0].get<int>()};
    const Cell t{m["path_goal_rc"][1].get<int>(), 29 - m["path_goal_rc"][0].get<int>()};
    auto planner = plan::make_planner("jps-improved", planning);
    const plan::PlanResult p = planner->plan({s, t, {}, {}});
    if (!p.ok()) continue;  // the disc c-space can close a gap the original path used
    ++planned;
    const ClearanceMap map(grids[w], res);
    SmoothOptions o;
    o.radius = radius_cells * res;
    check(smooth_path(p.waypoints, map, o), map, s, t, o.radius, tally, "world " + std::to_string(w));
  }
  std::printf("BARN: %d of 300 worlds have a path in the radius-2 c-space\n", planned);
  EXPECT_GT(planned, 250);
  tally.report("BARN (radius 2 cells = 0.30 m)");
}

}  // namespace
}  // namespace gridnav::smooth
