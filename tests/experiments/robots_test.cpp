// The suites' robots as data files (experiments/robots/*.yaml, compiled in) and the reader of a
// robot preset.
#include "gridnav/experiments/robots.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "gridnav/config/scenario.hpp"
#include "gridnav/experiments/barn.hpp"
#include "gridnav/experiments/dynamic.hpp"
#include "gridnav/experiments/mrpb.hpp"
#include "gridnav/io/error.hpp"

namespace gridnav::experiments {
namespace {

TEST(RobotPresets, EverySuiteHasItsFile) {
  EXPECT_EQ(robot_preset_names(), (std::vector<std::string>{"barn", "dynamic", "mrpb", "suite"}));
  for (const std::string& name : robot_preset_names()) {
    EXPECT_NE(robot_preset_text(name).find('#'), std::string::npos) << name << ": its reasons, as comments";
    for (const bool improved : {false, true})
      EXPECT_NO_THROW(robot_preset(name, improved).validate()) << name;
  }
  try {
    robot_preset("turtlebot", true);
    FAIL() << "made a preset that is not there";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "no robot preset 'turtlebot' (there are barn, dynamic, mrpb, suite)");
  }
}

TEST(RobotPresets, TheFilesGiveTheSuitesRobots) {
  const sim::NavigatorParams suite = suite_navigator(true);
  EXPECT_DOUBLE_EQ(suite.dwa.robot.accel, 1.0);
  EXPECT_DOUBLE_EQ(suite.dwa.robot.omega_max, 1.5);
  EXPECT_DOUBLE_EQ(suite.dwa.predict_time, 2.0);
  EXPECT_DOUBLE_EQ(suite.sensor_range, 6.0);
  EXPECT_TRUE(suite.dwa.safe_stop);  // the improved preset underneath
  EXPECT_FALSE(suite_navigator(false).dwa.safe_stop);
  // Each suite's robot on the shared settings (base: suite).
  const sim::NavigatorParams barn = barn_navigator(true);
  EXPECT_DOUBLE_EQ(barn.dwa.robot.radius, 0.225);
  EXPECT_DOUBLE_EQ(barn.dwa.robot.v_min, -0.3);
  EXPECT_TRUE(barn.square_inflation);
  EXPECT_DOUBLE_EQ(barn.dwa.heading_weight, 0.1);  // from the base
  const sim::NavigatorParams dyn = dynamic_navigator(true);
  EXPECT_TRUE(dyn.adaptive_lookahead);
  EXPECT_DOUBLE_EQ(dyn.goal_tolerance, 0.5);
  // The improved evaluation's own block: MRPB keeps the clearance term within the path's.
  EXPECT_TRUE(mrpb_navigator(true).dwa.clearance_to_path);
  EXPECT_FALSE(mrpb_navigator(false).dwa.clearance_to_path);
  EXPECT_DOUBLE_EQ(mrpb_navigator(false).dwa.robot.v_max, 0.55);
}

std::string error_of(const std::string& yaml, bool improved = true) {
  try {
    config::apply_robot_preset({}, yaml, "robot.yaml", improved);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(RobotPresets, ABadPresetIsRefusedNamingTheLineAndKey) {
  EXPECT_EQ(error_of("dwa: {d_safe: 0.2}\nnavigatr: {}\n"), "robot.yaml:2: unknown key 'navigatr'");
  EXPECT_NE(error_of("dwa:\n  preset: paper\n").find("robot.yaml:2"), std::string::npos);
  EXPECT_NE(error_of("dwa:\n  preset: paper\n").find("the evaluation's preset"), std::string::npos);
  EXPECT_NE(error_of("improved:\n  planner: astar\n").find("unknown key 'improved.planner'"),
            std::string::npos);
  // A bad value in the improved block is refused for the classic evaluation too.
  EXPECT_NE(error_of("improved:\n  dwa: {d_safe: .nan}\n", false).find("robot.yaml:2"), std::string::npos);
  EXPECT_NE(error_of("improved:\n  dwa: {d_safe: .nan}\n", false).find("d_safe"), std::string::npos);
  EXPECT_NE(error_of("navigator:\n  goal_tolerance: -1\n").find("robot.yaml:2"), std::string::npos);
  EXPECT_NE(error_of("dwa: {robot: {radius: .nan}}\n").find("radius"), std::string::npos);
  EXPECT_EQ(error_of("- 1\n"), "robot.yaml: expected a YAML mapping (base, dwa, navigator, improved)");
  EXPECT_EQ(config::robot_preset_base("base: suite\n", "robot.yaml"), "suite");
  EXPECT_EQ(config::robot_preset_base("dwa: {}\n", "robot.yaml"), "");
  const sim::NavigatorParams p =
      config::apply_robot_preset({}, "improved: {dwa: {d_safe: 0.25}}\n", "r", false);
  EXPECT_DOUBLE_EQ(p.dwa.d_safe, sim::NavigatorParams{}.dwa.d_safe);  // the classic evaluation leaves it
}

}  // namespace
}  // namespace gridnav::experiments
