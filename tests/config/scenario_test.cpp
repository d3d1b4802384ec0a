#include "gridnav/config/scenario.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../io/error_of.hpp"

namespace gridnav::config {
namespace {

// A 6 x 4 m free ASCII map, in a directory of this process's own (ctest runs the tests in
// parallel processes: a shared file was read half written).
std::string room_map() {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("gridnav_scenario_test-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "room.txt") << "......\n......\n......\n......\n";
  return (dir / "room.txt").string();
}

// A scenario on that map, with `extra` appended.
std::string error_of_scenario(const std::string& extra, Scenario* out = nullptr) {
  const std::string yaml =
      "map: " + room_map() + "\nresolution: 1.0\nstart: [0.5, 0.5, 0]\ngoal: [5.5, 3.5]\n" + extra;
  return io::error_of([&] {
    Scenario s = parse_scenario(yaml, "s.yaml");
    if (out) *out = s;
  });
}

TEST(ScenarioNames, EnumKeysNameFileLineAndChoices) {
  EXPECT_EQ(error_of_scenario("planner: {weight: cosine}\n"),
            "s.yaml:5: 'planner.weight' must be one-plus-sine, sine, linear or none, got 'cosine'");
  EXPECT_EQ(error_of_scenario("planner: {heuristic: manhattan}\n"),
            "s.yaml:5: 'planner.heuristic' must be euclidean or octile, got 'manhattan'");
  EXPECT_EQ(error_of_scenario("planner: {weight_scale: -0.5}\n"),
            "s.yaml:5: planner.weight_scale must be in [0, 10], got -0.5");
  EXPECT_EQ(error_of_scenario("cell_shape: hexagon\n"),
            "s.yaml:5: 'cell_shape' must be square or disc, got 'hexagon'");
  EXPECT_EQ(error_of_scenario("dwa: {normalization: max}\n"),
            "s.yaml:5: 'normalization' must be none, sum or minmax, got 'max'");
}

TEST(NavigatorOverride, APlannerMappingAsAScenarioSpellsIt) {
  // --navigator-set takes the planner as a name or as a scenario's planner: mapping.
  const sim::NavigatorParams base;
  const sim::NavigatorParams named = override_navigator_params(base, "{planner: astar}", "--navigator-set");
  EXPECT_EQ(named.planner, "astar");
  const sim::NavigatorParams mapped = override_navigator_params(
      base, "{planner: {name: jps-improved, weight_scale: 0.4}, spacetime: true}", "--navigator-set");
  EXPECT_EQ(mapped.planner, "jps-improved");
  EXPECT_DOUBLE_EQ(mapped.planner_options.improved.weight_scale, 0.4);
  EXPECT_TRUE(mapped.spacetime);
  const std::string e = io::error_of(
      [&] { override_navigator_params(base, "{planner: {weight_scale: -1}}", "--navigator-set"); });
  EXPECT_NE(e.find("--navigator-set:1"), std::string::npos) << e;
  EXPECT_NE(e.find("weight_scale"), std::string::npos) << e;
}

TEST(ScenarioNames, ASeedBeyondTheExactIntegersIsRefused) {
  // 1e20 does not fit the 64-bit seed (it became 0); 2^53 is the last exactly read integer.
  EXPECT_EQ(error_of_scenario("seed: 1e20\n"), "s.yaml:5: 'seed' must be an integer in 0..2^53");
  EXPECT_EQ(error_of_scenario("seed: -1\n"), "s.yaml:5: 'seed' must be an integer in 0..2^53");
  Scenario s;
  ASSERT_EQ(error_of_scenario("seed: 9007199254740992\n", &s), "");
  EXPECT_EQ(s.seed, uint64_t(1) << 53);
}

TEST(ScenarioNames, AnUnknownCellFarOutsideIsRefused) {
  // 1e300 used to be cast to an integer (undefined behaviour) before the bounds check.
  EXPECT_EQ(error_of_scenario("unknown: {cells: [[1e300, 1]]}\n"),
            "s.yaml:5: 'unknown' cells are integers (cell indices)");
  EXPECT_NE(error_of_scenario("unknown: {cells: [[9, 1]]}\n").find("outside the 6 x 4 map"),
            std::string::npos);
}

TEST(ScenarioLimits, EpisodesAndGoalsThatCannotWorkAreRefused) {
  // time_limit / dt is the episode's cycles (and its trace): bounded.
  EXPECT_EQ(error_of_scenario("time_limit: 1e9\n"),
            "s.yaml:5: time_limit 1e+09 s at dt 0.1 s is 1e+10 control cycles; at most 1e+06");
  EXPECT_EQ(error_of_scenario("time_limit: 100000\n"), "");
  EXPECT_EQ(error_of_scenario("d_safe: -1\n"), "s.yaml:5: 'd_safe' must be >= 0 [m]");
  EXPECT_EQ(error_of_scenario("navigator: {sample_spacing: 1e-300}\n"),
            "s.yaml:5: 'navigator.sample_spacing' must be >= 0.001 [m]");
}

TEST(ScenarioLimits, AGoalTheRobotCannotReachIsRefused) {
  // A 6 x 4 m room: a goal 0.1 m from its edge, for a robot of radius 0.5 m and goal_tolerance
  // 0.3 m, can be come no closer to than 0.1 m; one 0.3 m from the edge can be reached.
  auto with_goal = [](const std::string& goal) {
    return io::error_of([&] {
      parse_scenario("map: " + room_map() + "\nresolution: 1.0\nstart: [1.0, 2.0, 0]\ngoal: " + goal +
                         "\ndwa: {robot: {radius: 0.5}}\n",
                     "s.yaml");
    });
  };
  EXPECT_EQ(with_goal("[5.9, 2.0]"),
            "s.yaml:4: the goal is closer to an obstacle than the robot's radius (0.5 m) less goal_tolerance "
            "(0.3 m)");
  EXPECT_EQ(with_goal("[5.7, 2.0]"), "");
}

TEST(ScenarioLimits, ARobotOfNoSizeIsRefused) {
  // Found by fuzz_scenario: radius 0 passed the range check and threw from the footprint.
  const std::string e = io::error_of([&] {
    parse_scenario("map: " + room_map() + "\nresolution: 1.0\nstart: [1.0, 2.0, 0]\ngoal: [4.0, 2.0]\n" +
                       "dwa: {robot: {radius: 0}}\n",
                   "s.yaml");
  });
  EXPECT_NE(e.find("s.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("robot.radius"), std::string::npos) << e;
  EXPECT_NE(e.find("> 0"), std::string::npos) << e;
}

TEST(ScenarioTracker, TheTrackersKeysAreReadAndCheckedWithFileAndLine) {
  Scenario s;
  EXPECT_EQ(error_of_scenario(
                "navigator:\n  tracker: {alpha: 0.5, beta: 0.1, maneuver_gate: 0, process_noise: 1}\n", &s),
            "");
  EXPECT_DOUBLE_EQ(s.navigator.tracker.alpha, 0.5);
  EXPECT_DOUBLE_EQ(s.navigator.tracker.beta, 0.1);
  EXPECT_DOUBLE_EQ(s.navigator.tracker.maneuver_gate, 0.0);
  EXPECT_DOUBLE_EQ(s.navigator.tracker.process_noise, 1.0);
  EXPECT_EQ(error_of_scenario("navigator:\n  tracker: {gain: 1}\n"),
            "s.yaml:6: unknown key 'navigator.tracker.gain'");
  EXPECT_EQ(error_of_scenario("navigator:\n  tracker: {measurement_noise: -1}\n"),
            "s.yaml:6: 'navigator.tracker.measurement_noise' must be >= 0 [m]");
  EXPECT_EQ(error_of_scenario("navigator:\n  tracker: 3\n"),
            "s.yaml:6: 'navigator.tracker' must be a mapping");
  // The pair's stability is the tracker's own rule.
  EXPECT_NE(error_of_scenario("navigator:\n  tracker: {beta: 3}\n").find("4 - 2 alpha"), std::string::npos);
}

TEST(ScenarioFootprint, AStartThePolygonDoesNotFitIsRefused) {
  // The room's start (0.5, 0.5): a 1.2 m long robot facing +x reaches 0.1 m off the map.
  const std::string fp = "dwa:\n  robot: {footprint: [[0.6, 0.2], [-0.6, 0.2], [-0.6, -0.2], [0.6, -0.2]]}\n";
  EXPECT_EQ(
      error_of_scenario(fp),
      "s.yaml:3: the start (at its yaw) is inside an obstacle or the map edge for the robot's footprint "
      "(polygon of 4 vertices (inscribed 0.2 m, circumscribed 0.6325 m))");
  Scenario s;
  EXPECT_EQ(error_of_scenario(
                "dwa:\n  robot: {footprint: [[0.3, 0.2], [-0.3, 0.2], [-0.3, -0.2], [0.3, -0.2]]}\n", &s),
            "");
  EXPECT_EQ(s.navigator.dwa.robot.footprint.size(), 4u);
}

TEST(ScenarioNames, EnumKeysAreRead) {
  Scenario s;
  ASSERT_EQ(error_of_scenario("cell_shape: disc\nplanner: {weight: linear, heuristic: octile}\n"
                              "dwa: {normalization: minmax}\n",
                              &s),
            "");
  EXPECT_EQ(s.world.cell_shape, sim::CellShape::Disc);
  EXPECT_EQ(s.navigator.planner_options.improved.weight, plan::WeightForm::Linear);
  EXPECT_EQ(s.navigator.planner_options.improved.heuristic, plan::BaseHeuristic::Octile);
  EXPECT_EQ(s.navigator.dwa.normalization, control::Normalization::MinMax);
  ASSERT_EQ(error_of_scenario("planner: {weight_scale: 0.4}\n", &s), "");
  EXPECT_DOUBLE_EQ(s.navigator.planner_options.improved.weight_scale, 0.4);
}

}  // namespace
}  // namespace gridnav::config
