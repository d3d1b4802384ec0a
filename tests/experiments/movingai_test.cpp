// The Moving AI suite, MRPB's cases and the paper's measurements as a library: what `gridnav
// bench scen`, `bench mrpb` and `gridnav paper` print is made from these.
#include "gridnav/experiments/movingai.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <mutex>

#include "gridnav/experiments/mrpb.hpp"
#include "gridnav/experiments/paper.hpp"
#include "gridnav/io/error.hpp"

namespace gridnav::experiments {
namespace {

namespace fs = std::filesystem;

const std::string kArena = std::string(GRIDNAV_TEST_DATA) + "/movingai/arena.map.scen";

std::vector<PlannerEntry> planners(std::initializer_list<const char*> names) {
  std::vector<PlannerEntry> out;
  for (const char* n : names) out.push_back({n, n, {}});
  return out;
}

TEST(MovingAi, TheExactPlannersAreExactOnTheArena) {
  const ScenFileResult r =
      run_scen_file(kArena, "", planners({"dijkstra", "astar", "jps", "jps-improved"}), 1, 0);
  EXPECT_EQ(r.map, std::string(GRIDNAV_TEST_DATA) + "/movingai/arena.map");  // beside the .scen
  EXPECT_EQ(r.width, 49);
  EXPECT_EQ(r.height, 49);
  EXPECT_EQ(r.queries, 160u);
  ASSERT_EQ(r.tallies.size(), 4u);
  for (const Tally& t : r.tallies) {
    SCOPED_TRACE(t.planner);
    EXPECT_EQ(t.queries, 160);
    EXPECT_EQ(t.invalid + t.failed + t.optimum_wrong, 0);
    EXPECT_EQ(t.times_us.size(), 160u);
    EXPECT_GE(t.mean_ratio(), 1.0 - 1e-4);  // the file rounds its optima to 5 digits
    EXPECT_LE(t.mean_us(), *std::max_element(t.times_us.begin(), t.times_us.end()));
    if (t.planner == "jps-improved") continue;  // its sine-weighted heuristic gives up optimality
    EXPECT_EQ(t.optimal, 160);
    EXPECT_NEAR(t.mean_ratio(), 1.0, 1e-4);
  }
  EXPECT_GT(r.tallies[3].suboptimal, 0);
  // Every other query: the first, the third, ...
  EXPECT_EQ(run_scen_file(kArena, "", planners({"astar"}), 2, 0).tallies[0].queries, 80);
  EXPECT_THROW(run_scen_file(kArena, "", planners({"astar"}), 0, 0), std::invalid_argument);
}

TEST(MovingAi, TheAblationNamesWhatItTurnsOff) {
  const std::vector<PlannerEntry> a = ablation_entries({});
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].label, "jps-imp:prune");
  EXPECT_EQ(a[0].options.improved.weight, plan::WeightForm::None);
  EXPECT_TRUE(a[0].options.improved.quadrant_pruning);
  EXPECT_EQ(a[1].label, "jps-imp:weight");
  EXPECT_FALSE(a[1].options.improved.quadrant_pruning);
  EXPECT_NE(a[1].options.improved.weight, plan::WeightForm::None);
  EXPECT_EQ(a[2].label, "jps-imp:none");
  for (const PlannerEntry& e : a) EXPECT_EQ(e.planner, "jps-improved");
}

TEST(MovingAi, TalliesAddUp) {
  Tally a, b;
  a.queries = 2;
  a.failed = 1;
  a.ratio_sum = 1.5;
  a.max_ratio = 1.5;
  a.times_us = {1, 3};
  b.queries = 2;
  b.ratio_sum = 2.0;
  b.max_ratio = 1.0;
  b.times_us = {2, 10};
  a.add(b);
  EXPECT_EQ(a.queries, 4);
  EXPECT_EQ(a.answered(), 3);
  EXPECT_DOUBLE_EQ(a.mean_ratio(), 3.5 / 3.0);
  EXPECT_DOUBLE_EQ(a.max_ratio, 1.5);
  EXPECT_DOUBLE_EQ(a.mean_us(), 4.0);
  EXPECT_DOUBLE_EQ(a.p95_us(), 10.0);  // the 4th of 4
  EXPECT_DOUBLE_EQ(Tally{}.p95_us(), 0.0);
}

TEST(MovingAi, AQueryForAnotherMapSizeNamesItsLine) {
  const fs::path dir = fs::temp_directory_path() / "gridnav_movingai_test";
  fs::create_directories(dir);
  const fs::path scen = dir / "arena.map.scen";
  std::ofstream(scen)
      << "version 1\n0\tarena.map\t49\t49\t1\t11\t1\t12\t1\n0\tarena.map\t50\t49\t1\t11\t1\t12\t1\n";
  try {
    run_scen_file(scen.string(), std::string(GRIDNAV_TEST_DATA) + "/movingai/arena.map", planners({"astar"}),
                  1, 0);
    FAIL() << "accepted a query for a 50 x 49 map";
  } catch (const io::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find(scen.string() + ":3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("50 x 49"), std::string::npos) << e.what();
  }
  // No map beside it: the error says where it looked.
  try {
    run_scen_file(scen.string(), "", planners({"astar"}), 1, 0);
    FAIL() << "found a map that is not there";
  } catch (const io::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot find its map"), std::string::npos) << e.what();
  }
  EXPECT_EQ(scen_files(dir.string()), std::vector<std::string>{scen.string()});
  fs::remove(scen);
  EXPECT_THROW(scen_files(dir.string()), std::invalid_argument);  // a directory without one
  fs::remove_all(dir);
}

TEST(PaperMeasurements, TableTwoOnTheSimpleMap) {
  const MapTable t = map_table(GRIDNAV_EXPERIMENTS, "simple", 1);
  std::vector<std::string> labels;
  for (const PlannerRun& p : t.planners) labels.push_back(p.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"astar", "jps", "bijps", "jps-improved", kLiteralLabel,
                                              "jps-imp:prune", "jps-imp:weight", "jps-imp:none"}));
  EXPECT_GT(t.optimal_m, 0.0);
  for (const PlannerRun& p : t.planners) {
    SCOPED_TRACE(p.label);
    EXPECT_TRUE(p.result.ok());
    EXPECT_GE(p.ratio, 1.0 - 1e-9);  // none shorter than Dijkstra's
    EXPECT_GE(p.repeats, 1);
    EXPECT_LE(p.time_min_us, p.time_us + 1e-9);
  }
  EXPECT_NEAR(t.run("astar").ratio, 1.0, 1e-9);  // A* with an admissible heuristic is exact
  EXPECT_THROW(t.run("no-such-planner"), std::logic_error);
  EXPECT_FALSE(t.curve.samples.empty());
  EXPECT_GE(t.curve.min_clearance, t.curve_radius_m - 1e-9);  // never in a wall
  EXPECT_THROW(map_table(GRIDNAV_EXPERIMENTS, "no_such_map", 1), std::exception);
}

TEST(Mrpb, CasesAndTheirHiddenTruth) {
  const std::string data = std::string(GRIDNAV_SHARED_DATA) + "/mrpb";
  if (!fs::is_directory(data)) GTEST_SKIP() << "no MRPB data at " << data;
  const std::vector<MrpbCase> cases = mrpb_cases(data);
  EXPECT_EQ(cases.size(), 25u);
  int partial = 0;
  for (const MrpbCase& c : cases) {
    SCOPED_TRACE(c.scene + " " + std::to_string(c.test));
    EXPECT_GE(c.test, 1);
    EXPECT_LE(c.test, 3);
    EXPECT_TRUE(c.config.ends_with(c.scene + "/config.txt"));
    const bool unknown = c.scene.ends_with("_partially_unknown");
    partial += unknown;
    // The truth holds every known obstacle; a partially unknown scene's hides more.
    int64_t known = 0, truth = 0;
    for (int32_t y = 0; y < c.world.truth.height(); ++y) {
      for (int32_t x = 0; x < c.world.truth.width(); ++x) {
        known += c.world.known.blocked(x, y);
        truth += c.world.truth.blocked(x, y);
        if (c.world.known.blocked(x, y)) {
          ASSERT_TRUE(c.world.truth.blocked(x, y));
        }
      }
    }
    if (unknown) {
      EXPECT_GT(truth, known);
    } else {
      EXPECT_EQ(truth, known);
    }
    const sim::EpisodeSpec spec = mrpb_episode(c);
    EXPECT_DOUBLE_EQ(spec.time_limit, 300.0);
    EXPECT_DOUBLE_EQ(spec.d_safe, 0.2);
  }
  EXPECT_GT(partial, 0);
  EXPECT_THROW(mrpb_cases(std::string(GRIDNAV_TEST_DATA)), std::invalid_argument);
  // Some scenes only, by name; a name that is not there is refused, naming those that are.
  const std::vector<MrpbCase> room = mrpb_cases(data, {"room02"});
  ASSERT_FALSE(room.empty());
  for (const MrpbCase& c : room) EXPECT_EQ(c.scene, "room02");
  try {
    mrpb_cases(data, {"room03"});
    FAIL() << "ran a scene that is not there";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no MRPB scene 'room03'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("room02"), std::string::npos) << e.what();
  }
  const sim::NavigatorParams p = mrpb_navigator(true);
  EXPECT_DOUBLE_EQ(p.dwa.robot.radius, 0.25);
  EXPECT_DOUBLE_EQ(p.dwa.robot.v_max, 0.55);
  EXPECT_TRUE(p.dwa.clearance_to_path);
  EXPECT_FALSE(mrpb_navigator(false).dwa.clearance_to_path);
}

TEST(Mrpb, ASuiteNamesEveryCaseItKeeps) {
  const std::string data = std::string(GRIDNAV_SHARED_DATA) + "/mrpb";
  if (!fs::is_directory(data)) GTEST_SKIP() << "no MRPB data at " << data;
  std::vector<MrpbCase> cases = mrpb_cases(data);
  cases.resize(2);  // the first scene's first two
  RunOptions o;
  o.jobs = 2;
  o.all_episodes = true;
  std::vector<std::string> names;
  std::mutex lock;
  o.on_miss = [&](const SuiteMiss& m) {
    const std::lock_guard<std::mutex> g(lock);
    names.push_back(m.name);
  };
  const auto runs = mrpb_suite(cases, {{"improved", mrpb_navigator(true)}}, o);
  ASSERT_EQ(runs.size(), 1u);
  const MrpbResult& r = runs[0];
  EXPECT_EQ(r.results.size(), 2u);
  EXPECT_EQ(r.summary.reached.size(), 2u);
  EXPECT_EQ(r.tuning.reached.size() + r.held_out.reached.size(), 2u);
  EXPECT_EQ(r.success, int(r.summary.reached[0]) + int(r.summary.reached[1]));
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names,
            (std::vector<std::string>{cases[0].scene + "_1_improved", cases[1].scene + "_2_improved"}));
  // A start off the map is refused naming the config and the test.
  cases.resize(1);
  cases[0].start = {-1e6, -1e6, 0.0};
  try {
    mrpb_suite(cases, {{"improved", mrpb_navigator(true)}}, {});
    FAIL() << "ran a start off the map";
  } catch (const io::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("config.txt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("test 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gridnav::experiments
