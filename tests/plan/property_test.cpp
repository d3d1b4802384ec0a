// Invariants on thousands of random maps: every path valid, the optimal planners equal Dijkstra,
// the others complete (they answer whenever Dijkstra does) and never shorter than optimal.
#include <gtest/gtest.h>

#include <random>

#include "../support/test_maps.hpp"
#include "gridnav/plan/planner.hpp"

namespace gridnav::plan {
namespace {

struct Variant {
  std::string name;
  std::string planner;
  PlannerOptions options;
  bool optimal;
};

std::vector<Variant> variants() {
  std::vector<Variant> v;
  v.push_back({"astar", "astar", {}, true});
  v.push_back({"jps", "jps", {}, true});
  v.push_back({"jps-plus", "jps-plus", {}, true});
  v.push_back({"jps2", "jps2", {}, true});
  v.push_back({"jps2-plus", "jps2-plus", {}, true});
  v.push_back({"subgoal", "subgoal", {}, true});
  v.push_back({"jps-improved", "jps-improved", {}, false});
  PlannerOptions pruning_only;
  pruning_only.improved.weight = WeightForm::None;
  v.push_back({"jps-improved pruning only", "jps-improved", pruning_only, false});
  PlannerOptions heuristic_only;
  heuristic_only.improved.quadrant_pruning = false;
  v.push_back({"jps-improved heuristic only", "jps-improved", heuristic_only, false});
  PlannerOptions neither;
  neither.improved.quadrant_pruning = false;
  neither.improved.weight = WeightForm::None;
  neither.improved.heuristic = BaseHeuristic::Octile;
  v.push_back({"jps-improved neither", "jps-improved", neither, true});
  PlannerOptions no_reopen;
  no_reopen.improved.reopen = false;
  v.push_back({"jps-improved no reopen", "jps-improved", no_reopen, false});
  v.push_back({"bijps", "bijps", {}, false});
  return v;
}

// Flips `n` random cells of g (never leaving it without a free cell).
void flip_random_cells(Grid& g, std::mt19937_64& rng, int n) {
  for (int k = 0; k < n; ++k) {
    const Cell c{std::uniform_int_distribution<int32_t>(0, g.width() - 1)(rng),
                 std::uniform_int_distribution<int32_t>(0, g.height() - 1)(rng)};
    if (!g.blocked(c) && g.count_blocked() + 1 >= g.cell_count()) continue;
    g.set_blocked(c, !g.blocked(c));
  }
}

TEST(Property, RandomMapsAgreeWithDijkstra) {
  std::mt19937_64 rng(20261213);
  const auto vs = variants();
  int64_t queries = 0, with_path = 0;
  for (int map = 0; map < 3000; ++map) {
    std::uniform_int_distribution<int32_t> side(2, 48);
    const double density = 0.45 * double(map % 10) / 9.0;  // 0 .. 0.45
    const Grid g = test::random_grid(rng, side(rng), side(rng), density, map % 3 == 0);
    if (g.count_blocked() == g.cell_count()) continue;
    auto dijkstra = make_planner("dijkstra", g);
    std::vector<std::unique_ptr<GlobalPlanner>> planners;
    planners.reserve(vs.size());
    for (const auto& v : vs) planners.push_back(make_planner(v.planner, g, v.options));
    for (int q = 0; q < 3; ++q) {
      const Cell s = test::random_free_cell(rng, g), t = test::random_free_cell(rng, g);
      const PlanResult ref = dijkstra->plan({s, t, {}, {}});
      ++queries;
      ASSERT_TRUE(ref.ok() || ref.status == PlanStatus::NoPath);
      std::string why;
      if (ref.ok()) {
        ++with_path;
        ASSERT_TRUE(path_is_valid(g, ref.cells, s, t, &why)) << why;
      }
      for (size_t i = 0; i < vs.size(); ++i) {
        const PlanResult r = planners[i]->plan({s, t, {}, {}});
        const auto where = [&] {
          return vs[i].name + " on map " + std::to_string(map) + " from (" + std::to_string(s.x) + "," +
                 std::to_string(s.y) + ") to (" + std::to_string(t.x) + "," + std::to_string(t.y) + ")";
        };
        ASSERT_EQ(r.status, ref.status) << where();
        if (!ref.ok()) continue;
        ASSERT_TRUE(path_is_valid(g, r.cells, s, t, &why)) << where() << ": " << why;
        ASSERT_NEAR(r.stats.length, path_length(r.cells), 1e-9) << where();
        ASSERT_GE(r.stats.length, ref.stats.length - 1e-9) << where();
        if (vs[i].optimal) {
          ASSERT_NEAR(r.stats.length, ref.stats.length, 1e-9) << where();
        }
      }
    }
  }
  EXPECT_GT(queries, 8000);
  EXPECT_GT(with_path, queries / 2);
}

TEST(Property, JpsPlusIsJpsSearchedFromATable) {
  // The same search as jps node for node (waypoints, expanded, generated), on random maps and on
  // the same grid after random cells changed (the table rebuilt once for each change, not between).
  std::mt19937_64 rng(20261222);
  int64_t queries = 0, rebuilt = 0;
  for (int map = 0; map < 400; ++map) {
    std::uniform_int_distribution<int32_t> side(2, 64);
    const double density = 0.4 * double(map % 9) / 8.0;
    Grid g = test::random_grid(rng, side(rng), side(rng), density, map % 3 == 0);
    if (g.count_blocked() == g.cell_count()) continue;
    auto jps = make_planner("jps", g);
    auto plus = make_planner("jps-plus", g);
    EXPECT_EQ(plus->preprocessing().builds, 0);  // nothing before a query
    EXPECT_EQ(plus->preprocessing().bytes, 0u);
    for (int change = 0; change < 3; ++change) {
      for (int q = 0; q < 4; ++q) {
        const Cell s = test::random_free_cell(rng, g), t = test::random_free_cell(rng, g);
        const PlanResult a = jps->plan({s, t, {}, {}}), b = plus->plan({s, t, {}, {}});
        const std::string where = "map " + std::to_string(map) + " change " + std::to_string(change);
        ASSERT_EQ(b.status, a.status) << where;
        ASSERT_EQ(b.waypoints, a.waypoints) << where;
        ASSERT_EQ(b.stats.expanded, a.stats.expanded) << where;
        ASSERT_EQ(b.stats.generated, a.stats.generated) << where;
        ASSERT_EQ(b.stats.scanned, 0) << where;
        ASSERT_TRUE(plus->preprocessing().current) << where;
        ++queries;
      }
      const int builds = plus->preprocessing().builds;
      EXPECT_EQ(builds, change + 1);
      EXPECT_GT(plus->preprocessing().bytes, size_t(16 * g.cell_count() - 1));
      flip_random_cells(g, rng, 3);
      rebuilt += !plus->preprocessing().current;
    }
  }
  EXPECT_GT(queries, 3000);
  EXPECT_GT(rebuilt, 900);  // the changes made the table out of date (a flip and back may not)
}

TEST(Property, SubgoalGraphFollowsTheGrid) {
  // On random maps whose cells change between queries, subgoal finds Dijkstra's lengths with
  // the graph rebuilt once for each change (not between queries); nothing is built before a query
  // or for one refused at its endpoints.
  std::mt19937_64 rng(20261225);
  int64_t queries = 0;
  for (int map = 0; map < 300; ++map) {
    std::uniform_int_distribution<int32_t> side(2, 56);
    Grid g = test::random_grid(rng, side(rng), side(rng), 0.4 * double(map % 9) / 8.0, map % 2 == 0);
    if (g.count_blocked() == g.cell_count()) continue;
    auto dijkstra = make_planner("dijkstra", g);
    auto subgoal = make_planner("subgoal", g);
    const Cell outside{g.width(), 0};
    EXPECT_EQ(subgoal->plan({outside, outside, {}, {}}).status, PlanStatus::StartOutOfBounds);
    EXPECT_EQ(subgoal->preprocessing().builds, 0);
    for (int change = 0; change < 3; ++change) {
      for (int q = 0; q < 4; ++q) {
        const Cell s = test::random_free_cell(rng, g), t = test::random_free_cell(rng, g);
        const PlanResult a = dijkstra->plan({s, t, {}, {}}), b = subgoal->plan({s, t, {}, {}});
        const std::string where = "map " + std::to_string(map) + " change " + std::to_string(change);
        ASSERT_EQ(b.status, a.status) << where;
        if (a.ok()) {
          ASSERT_NEAR(b.stats.length, a.stats.length, 1e-9) << where;
        }
        ASSERT_TRUE(subgoal->preprocessing().current) << where;
        ++queries;
      }
      EXPECT_EQ(subgoal->preprocessing().builds, change + 1);
      flip_random_cells(g, rng, 3);
      if (subgoal->preprocessing().current) break;  // a flip and back: the graph holds
    }
  }
  EXPECT_GT(queries, 2000);
}

TEST(Property, GridRevisionNamesTheCells) {
  Grid a{4, 3};
  const uint64_t r0 = a.revision();
  a.set_blocked(1, 1, false);  // no change: the same revision
  EXPECT_EQ(a.revision(), r0);
  a.set_blocked(1, 1, true);
  EXPECT_NE(a.revision(), r0);
  const Grid copy = a;
  EXPECT_EQ(copy.revision(), a.revision());
  Grid b{4, 3};
  EXPECT_NE(b.revision(), a.revision());
  b.set_blocked(1, 1, true);  // the same cells by another way: a revision never given before
  EXPECT_NE(b.revision(), a.revision());
  EXPECT_NE(b.revision(), r0);
}

}  // namespace
}  // namespace gridnav::plan
