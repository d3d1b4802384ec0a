#include "gridnav/plan/planner.hpp"

#include <gtest/gtest.h>

#include <malloc.h>

#include <atomic>
#include <cmath>
#include <cstdio>

#include "../support/test_maps.hpp"

namespace gridnav::plan {
namespace {

const double kSqrt2 = std::sqrt(2.0);

PlanResult run(const std::string& name, const Grid& g, Cell s, Cell t, const PlannerOptions& o = {}) {
  auto p = make_planner(name, g, o);
  return p->plan({s, t, {}, {}});
}

class EveryPlanner : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPlanner, ReportsBadEndpoints) {
  const Grid g = test::grid_from_rows({"....", ".#..", "...."});
  EXPECT_EQ(run(GetParam(), g, {-1, 0}, {3, 0}).status, PlanStatus::StartOutOfBounds);
  EXPECT_EQ(run(GetParam(), g, {0, 0}, {4, 0}).status, PlanStatus::GoalOutOfBounds);
  EXPECT_EQ(run(GetParam(), g, {1, 1}, {3, 0}).status, PlanStatus::StartOccupied);
  EXPECT_EQ(run(GetParam(), g, {0, 0}, {1, 1}).status, PlanStatus::GoalOccupied);
}

// [bytes] the heap in use (glibc's arena and its mmapped blocks; 0 where the allocator is not
// glibc's, e.g. under a sanitizer).
size_t heap_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

TEST_P(EveryPlanner, AllocatesNothingPerCellForAQueryThatFailsItsEndpointChecks) {
  // 1000 x 1000 cells: per-cell records would be megabytes (A*'s are 24 MB).
  Grid g{1000, 1000};
  g.set_blocked({0, 0}, true);
  if (heap_in_use() == 0) GTEST_SKIP() << "the allocator reports no figures (a sanitizer)";
  const size_t before = heap_in_use();
  auto p = make_planner(GetParam(), g);
  EXPECT_EQ(p->plan({{0, 0}, {999, 999}, {}, {}}).status, PlanStatus::StartOccupied);
  EXPECT_EQ(p->plan({{5, 5}, {0, 0}, {}, {}}).status, PlanStatus::GoalOccupied);
  EXPECT_EQ(p->plan({{-1, 5}, {9, 9}, {}, {}}).status, PlanStatus::StartOutOfBounds);
  const size_t failed = heap_in_use();
  EXPECT_LT(failed - std::min(failed, before), size_t(256) << 10) << GetParam();
  // A query that searches may allocate: the figure is measured.
  EXPECT_TRUE(p->plan({{5, 5}, {990, 990}, {}, {}}).ok());
  std::printf("%s: %zu bytes after the failed queries, %zu after one search\n", GetParam().c_str(),
              failed - std::min(failed, before), heap_in_use() - std::min(heap_in_use(), before));
}

TEST_P(EveryPlanner, StartEqualsGoal) {
  const Grid g{5, 5};
  const PlanResult r = run(GetParam(), g, {2, 2}, {2, 2});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.cells, (std::vector<Cell>{{2, 2}}));
  EXPECT_EQ(r.stats.length, 0.0);
}

TEST_P(EveryPlanner, NoPathAcrossAWall) {
  const Grid g = test::grid_from_rows({"..#..", "..#..", "..#.."});
  const PlanResult r = run(GetParam(), g, {0, 0}, {4, 2});
  EXPECT_EQ(r.status, PlanStatus::NoPath);
  EXPECT_TRUE(r.cells.empty());
}

TEST_P(EveryPlanner, NeverCutsACorner) {
  // The only diagonal gap is a corner pinch: the path must go around.
  const Grid g = test::grid_from_rows({
      "...#",
      "..#.",
      "....",
  });
  const PlanResult r = run(GetParam(), g, {1, 2}, {3, 1});
  ASSERT_TRUE(r.ok());
  std::string why;
  EXPECT_TRUE(path_is_valid(g, r.cells, {1, 2}, {3, 1}, &why)) << why;
  // Cutting (2,2)->(3,1) would cost 1 + sqrt 2; the legal route is 2 + 2 sqrt 2 at best.
  EXPECT_GE(r.stats.length, 2.0 + kSqrt2 - 1e-9);
}

TEST_P(EveryPlanner, OpenFieldOctileLength) {
  const Grid g{20, 12};
  const PlanResult r = run(GetParam(), g, {1, 1}, {18, 7});
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r.stats.length, 11.0 + 6.0 * kSqrt2, 1e-9);  // optimal in open space for all
  EXPECT_TRUE(path_is_valid(g, r.cells, {1, 1}, {18, 7}));
  EXPECT_EQ(r.waypoints.front(), (Cell{1, 1}));
  EXPECT_EQ(r.waypoints.back(), (Cell{18, 7}));
}

TEST_P(EveryPlanner, SameQuerySameAnswer) {
  std::mt19937_64 rng(3);
  const Grid g = test::random_grid(rng, 60, 60, 0.3);
  auto p = make_planner(GetParam(), g);
  const Cell s = test::random_free_cell(rng, g), t = test::random_free_cell(rng, g);
  const PlanResult a = p->plan({s, t, {}, {}});
  for (int i = 0; i < 3; ++i) {
    const PlanResult b = p->plan({s, t, {}, {}});  // reused working memory
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.cells, b.cells);
    EXPECT_EQ(a.stats.expanded, b.stats.expanded);
  }
  const PlanResult c = make_planner(GetParam(), g)->plan({s, t, {}, {}});
  EXPECT_EQ(a.cells, c.cells);
}

TEST_P(EveryPlanner, RecordsItsExpandedNodes) {
  const Grid g = test::grid_from_rows({
      "..........",
      "....#.....",
      "....#..#..",
      "....#..#..",
      ".......#..",
  });
  auto p = make_planner(GetParam(), g);
  PlanQuery q{{0, 0}, {9, 4}, {}, {}};
  const PlanResult plain = p->plan(q);
  q.record_expanded = true;
  const PlanResult r = p->plan(q);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(plain.expanded_cells.empty());
  EXPECT_EQ(r.cells, plain.cells);  // recording changes nothing else
  EXPECT_EQ(r.stats.expanded, plain.stats.expanded);
  EXPECT_EQ(int64_t(r.expanded_cells.size()), r.stats.expanded);
  EXPECT_EQ(r.expanded_cells.front(), (Cell{0, 0}));
  for (const Cell c : r.expanded_cells) EXPECT_FALSE(g.blocked(c));
  if (GetParam() != "bijps") {  // bijps ends where its fronts meet
    EXPECT_EQ(r.expanded_cells.back(), (Cell{9, 4}));
  }
}

TEST_P(EveryPlanner, CancelStopsTheSearch) {
  // A long maze-like map so the search runs past the first poll (jps2 expands a few nodes a wall).
  std::mt19937_64 rng(9);
  const int32_t side = 1200;
  Grid g{side, side};
  for (int32_t x = 2; x < side; x += 4) {
    for (int32_t y = 0; y < side - 1; ++y) g.set_blocked(x, (x / 4) % 2 == 0 ? y : y + 1, true);
  }
  auto p = make_planner(GetParam(), g);
  std::atomic<int> polls{0};
  PlanQuery q{{0, 0}, {side - 1, 0}, {}, [&] { return ++polls > 1; }};
  const PlanResult r = p->plan(q);
  EXPECT_EQ(r.status, PlanStatus::Cancelled);
  EXPECT_GE(polls.load(), 2);
  q.cancel = {};
  q.time_budget = std::chrono::microseconds(1);
  EXPECT_EQ(p->plan(q).status, PlanStatus::Timeout);
  q.time_budget = std::chrono::microseconds(0);
  EXPECT_TRUE(p->plan(q).ok());  // and the planner still works afterwards
}

INSTANTIATE_TEST_SUITE_P(Planners, EveryPlanner, ::testing::ValuesIn(planner_names()), [](const auto& info) {
  std::string n = info.param;
  for (char& c : n) c = c == '-' ? '_' : c;
  return n;
});

TEST(MakePlanner, UnknownNameListsTheKnownOnes) {
  const Grid g{3, 3};
  try {
    make_planner("rrt", g);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("jps-improved"), std::string::npos);
  }
}

TEST(Statistics, JpsExpandsOnlyJumpPoints) {
  const Grid g{50, 50};
  const PlanResult a = run("astar", g, {0, 0}, {49, 30});
  const PlanResult j = run("jps", g, {0, 0}, {49, 30});
  ASSERT_TRUE(a.ok() && j.ok());
  EXPECT_NEAR(a.stats.length, j.stats.length, 1e-9);
  EXPECT_LT(j.stats.expanded, 5);
  EXPECT_GT(a.stats.expanded, 30);
  EXPECT_GT(j.stats.scanned, 0);
  EXPECT_EQ(a.stats.scanned, 0);
  EXPECT_EQ(j.stats.turns, 1);
}

TEST(ImprovedJps, QuadrantPruningGeneratesFewerNodes) {
  // Scattered obstacles give every direction jump points to find; pruning skips those behind.
  std::mt19937_64 rng(23);
  const Grid g = test::random_grid(rng, 120, 120, 0.08);
  PlannerOptions pruned_opts, full_opts;
  pruned_opts.improved.weight = full_opts.improved.weight = WeightForm::None;
  full_opts.improved.quadrant_pruning = false;
  auto pruned = make_planner("jps-improved", g, pruned_opts);
  auto full = make_planner("jps-improved", g, full_opts);
  int64_t gen_pruned = 0, gen_full = 0;
  for (int q = 0; q < 50; ++q) {
    const Cell s = test::random_free_cell(rng, g), t = test::random_free_cell(rng, g);
    const PlanResult a = pruned->plan({s, t, {}, {}});
    const PlanResult b = full->plan({s, t, {}, {}});
    ASSERT_EQ(a.ok(), b.ok());
    gen_pruned += a.stats.generated;
    gen_full += b.stats.generated;
  }
  EXPECT_LT(gen_pruned, gen_full);
}

// A corridor open to the west only, the start (3, 2) in it; the goal (8, 2) lies east, behind
// its end wall: the pruned search removes W at the start and dies out.
Grid corridor_open_to_the_west() {
  return test::grid_from_rows({
      "..........",
      ".#######..",
      "...S...#G.",
      ".#######..",
      "..........",
  });
}

TEST(ImprovedJps, FallsBackWhenPruningBlocksTheOnlyRoute) {
  // A corridor open to the west only; the goal lies east, behind its end wall. Pruning removes
  // W at the start, so the pruned search dies out and only the fallback finds the route.
  const Grid g = corridor_open_to_the_west();
  PlannerOptions o;
  const PlanResult r = run("jps-improved", g, {3, 2}, {8, 2}, o);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.stats.fallback);
  EXPECT_EQ(r.stats.searches, 2);
  EXPECT_TRUE(path_is_valid(g, r.cells, {3, 2}, {8, 2}));
  o.improved.fallback = false;
  EXPECT_EQ(run("jps-improved", g, {3, 2}, {8, 2}, o).status, PlanStatus::NoPath);
}

TEST(ImprovedJps, DeferredPruningIsCompleteInOneSearch) {
  // The same corridor: the deferred reading keeps W waiting and jumps it once the open list runs
  // empty, so the one search finds the route, with the fallback off.
  const Grid g = corridor_open_to_the_west();
  PlannerOptions o;
  o.improved.defer_pruned = true;
  o.improved.fallback = false;
  const PlanResult r = run("jps-improved", g, {3, 2}, {8, 2}, o);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r.stats.fallback);
  EXPECT_EQ(r.stats.searches, 1);
  EXPECT_TRUE(path_is_valid(g, r.cells, {3, 2}, {8, 2}));
  // On random maps it answers whenever Dijkstra does, never shorter, always in one search; where
  // the pruning loses nothing it expands what the pruned search does.
  std::mt19937_64 rng(23);
  int compared = 0;
  for (int map = 0; map < 6; ++map) {
    const Grid rg = test::random_grid(rng, 60, 60, 0.3);
    for (int q = 0; q < 25; ++q) {
      const Cell s = test::random_free_cell(rng, rg), t = test::random_free_cell(rng, rg);
      const PlanResult d = run("dijkstra", rg, s, t);
      const PlanResult deferred = run("jps-improved", rg, s, t, o);
      ASSERT_EQ(d.ok(), deferred.ok());
      if (!d.ok()) continue;
      EXPECT_EQ(deferred.stats.searches, 1);
      EXPECT_TRUE(path_is_valid(rg, deferred.cells, s, t));
      EXPECT_GE(deferred.stats.length, d.stats.length - 1e-9);
      PlannerOptions dropped;
      const PlanResult pruned = run("jps-improved", rg, s, t, dropped);
      if (!pruned.stats.fallback) {
        EXPECT_EQ(deferred.stats.expanded, pruned.stats.expanded);
        EXPECT_NEAR(deferred.stats.length, pruned.stats.length, 1e-9);
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 20);
}

TEST(ImprovedJps, AllWeightFormsFindValidPaths) {
  std::mt19937_64 rng(17);
  const Grid g = test::random_grid(rng, 80, 80, 0.25);
  for (const WeightForm w :
       {WeightForm::OnePlusSine, WeightForm::Sine, WeightForm::Linear, WeightForm::None}) {
    for (const BaseHeuristic h : {BaseHeuristic::Euclidean, BaseHeuristic::Octile}) {
      PlannerOptions o;
      o.improved.weight = w;
      o.improved.heuristic = h;
      for (int q = 0; q < 20; ++q) {
        const Cell s = test::random_free_cell(rng, g), t = test::random_free_cell(rng, g);
        const PlanResult d = run("dijkstra", g, s, t);
        const PlanResult r = run("jps-improved", g, s, t, o);
        ASSERT_EQ(d.ok(), r.ok());
        if (!r.ok()) continue;
        EXPECT_TRUE(path_is_valid(g, r.cells, s, t));
        EXPECT_GE(r.stats.length, d.stats.length - 1e-9);
      }
    }
  }
}

TEST(ImprovedJps, WeightScaleZeroIsOptimalAndTheScaleIsChecked) {
  // k = 0 leaves the Euclidean heuristic alone (admissible): without the quadrant pruning (which
  // alone can lose the optimum) optimal on every query, as Dijkstra; a larger k can only lengthen
  // the path and expands no more nodes than k = 0 on the sum of the queries.
  std::mt19937_64 rng(23);
  const Grid g = test::random_grid(rng, 80, 80, 0.2);
  PlannerOptions zero, half;
  zero.improved.weight_scale = 0.0;
  zero.improved.quadrant_pruning = false;
  half.improved.weight_scale = 0.5;
  int64_t expanded_zero = 0, expanded_one = 0;
  for (int q = 0; q < 30; ++q) {
    const Cell s = test::random_free_cell(rng, g), t = test::random_free_cell(rng, g);
    const PlanResult d = run("dijkstra", g, s, t);
    const PlanResult r0 = run("jps-improved", g, s, t, zero);
    const PlanResult r5 = run("jps-improved", g, s, t, half);
    const PlanResult r1 = run("jps-improved", g, s, t);
    ASSERT_EQ(d.ok(), r0.ok());
    if (!d.ok()) continue;
    EXPECT_NEAR(r0.stats.length, d.stats.length, 1e-9);
    EXPECT_TRUE(path_is_valid(g, r5.cells, s, t));
    EXPECT_GE(r5.stats.length, d.stats.length - 1e-9);
    expanded_zero += r0.stats.expanded;
    expanded_one += r1.stats.expanded;
  }
  EXPECT_LE(expanded_one, expanded_zero);
  for (const double bad : {-0.1, 10.5, double(NAN), double(INFINITY)}) {
    PlannerOptions o;
    o.improved.weight_scale = bad;
    EXPECT_THROW(make_planner("jps-improved", g, o), std::invalid_argument) << bad;
    EXPECT_NO_THROW(make_planner("jps", g, o));  // only jps-improved reads it
  }
}

TEST(PathHelpers, LengthAndValidity) {
  const Grid g = test::grid_from_rows({"...", ".#.", "..."});
  const std::vector<Cell> p{{0, 0}, {1, 0}, {2, 1}, {2, 2}};
  EXPECT_NEAR(path_length(p), 2.0 + kSqrt2, 1e-12);
  std::string why;
  EXPECT_FALSE(path_is_valid(g, p, {0, 0}, {2, 2}, &why));  // (1,0)->(2,1) passes (1,1)
  EXPECT_NE(why.find("corner"), std::string::npos);
  EXPECT_FALSE(path_is_valid(g, {{0, 0}, {2, 0}}, {0, 0}, {2, 0}, &why));
  EXPECT_TRUE(path_is_valid(g, {{0, 0}, {1, 0}, {2, 0}}, {0, 0}, {2, 0}, &why));
  EXPECT_FALSE(path_is_valid(g, {{0, 0}, {1, 1}}, {0, 0}, {1, 1}, &why));  // blocked cell
}

}  // namespace
}  // namespace gridnav::plan
