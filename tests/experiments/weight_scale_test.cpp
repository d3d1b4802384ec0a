// The sine weight's scale k swept: the rule that picks a default, and the sweep on a paper map and
// a small Moving AI set.
#include "gridnav/experiments/weight_scale.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace gridnav::experiments {
namespace {

namespace fs = std::filesystem;

WeightScaleCurve curve(std::initializer_list<std::pair<double, double>> k_ratio) {
  WeightScaleCurve c{"all", true, {}};
  for (const auto& [k, ratio] : k_ratio) c.points.push_back({k, ratio, 0.0, 0.0});
  return c;
}

TEST(WeightScale, TheScalesRunFromZeroToOneInTenths) {
  const std::vector<double> ks = sweep_scales();
  ASSERT_EQ(ks.size(), 11u);
  EXPECT_EQ(ks.front(), 0.0);
  EXPECT_EQ(ks[3], 0.3);  // exactly the literal, not 3 x 0.1
  EXPECT_EQ(ks.back(), 1.0);
}

TEST(WeightScale, TheRulePicksTheLargestScaleBelowTheLimit) {
  EXPECT_EQ(largest_scale_within(curve({{0.0, 1.002}, {0.4, 1.008}, {0.5, 1.01}, {1.0, 1.02}}), 1.01), 0.4);
  // Not monotone: a larger k that comes back below the limit is the pick.
  EXPECT_EQ(largest_scale_within(curve({{0.0, 1.0}, {0.5, 1.02}, {0.9, 1.005}}), 1.01), 0.9);
  EXPECT_EQ(largest_scale_within(curve({{0.0, 1.02}}), 1.01), -1.0);
  EXPECT_EQ(largest_scale_within(curve({}), 1.01), -1.0);
}

TEST(WeightScale, TheSweepOnASmallSet) {
  // The simple map and a Moving AI "set" of the arena's queries (a directory holding its .scen).
  const fs::path dir = fs::path(::testing::TempDir()) / "gridnav_weight_scale_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "arena");
  for (const char* f : {"arena.map", "arena.map.scen"})
    fs::copy_file(fs::path(GRIDNAV_TEST_DATA) / "movingai" / f, dir / "arena" / f);
  const std::vector<MapTable> maps{map_table(GRIDNAV_EXPERIMENTS, "simple", 1)};
  const WeightScaleSweep s = weight_scale_sweep(maps, dir.string(), 4, 1, {0.0, plan::kRuleWeightScale, 1.0});
  ASSERT_EQ(s.curves.size(), 3u);  // simple, arena, all
  EXPECT_EQ(s.curves[0].set, "simple");
  EXPECT_FALSE(s.curves[0].movingai);
  EXPECT_EQ(s.curve("arena").points.size(), 3u);
  EXPECT_TRUE(s.curve("all").movingai);
  for (const WeightScaleCurve& c : s.curves) {
    SCOPED_TRACE(c.set);
    ASSERT_EQ(c.points.size(), 3u);
    for (const WeightScalePoint& p : c.points) {
      EXPECT_GE(p.ratio, 1.0 - 1e-6);  // never shorter than the optimum (the files round it)
      EXPECT_GT(p.expanded, 0.0);
      EXPECT_GT(p.time_us, 0.0);
    }
  }
  // k = 0 is the plain Euclidean heuristic with quadrant pruning: optimal on the simple map; the
  // default k (the rule's) and the literal k = 1 are the paths Table 2 gives the improved JPS.
  EXPECT_NEAR(s.curve("simple").points[0].ratio, 1.0, 1e-9);
  EXPECT_NEAR(s.curve("simple").points[1].ratio, maps[0].run("jps-improved").ratio, 1e-12);
  EXPECT_EQ(s.curve("simple").points[1].expanded, double(maps[0].run("jps-improved").result.stats.expanded));
  EXPECT_NEAR(s.curve("simple").points[2].ratio, maps[0].run(kLiteralLabel).ratio, 1e-12);
  EXPECT_EQ(s.curve("simple").points[2].expanded, double(maps[0].run(kLiteralLabel).result.stats.expanded));
  EXPECT_THROW(weight_scale_sweep(maps, dir.string(), 4, 1, {-0.1}), std::invalid_argument);
  // From sets already run: the same curves; a set run without a k's planner is a logic error.
  const std::vector<SetTable> sets = movingai_tables(dir.string(), 4, weight_scale_entries({0.0, 1.0}));
  const WeightScaleSweep again = weight_scale_sweep(maps, sets, 1, {0.0, 1.0});
  EXPECT_EQ(again.curve("arena").points[1].expanded, s.curve("arena").points[2].expanded);
  EXPECT_THROW(weight_scale_sweep(maps, sets, 1, {0.5}), std::logic_error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gridnav::experiments
