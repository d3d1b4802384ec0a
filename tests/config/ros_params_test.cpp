#include "gridnav/config/ros_params.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "../io/error_of.hpp"

namespace gridnav::config {
namespace {

namespace fs = std::filesystem;
using io::error_of;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// A parameter file in the temp directory, removed at the end of the test.
struct YamlFile {
  explicit YamlFile(const std::string& text)
      : path((fs::temp_directory_path() /
              ("gridnav-ros-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".yaml"))
                 .string()) {
    std::ofstream(path) << text;
  }
  ~YamlFile() { fs::remove(path); }
  std::string path;
  static inline int counter = 0;
};

bool any_contains(const std::vector<std::string>& lines, const std::string& part) {
  for (const std::string& l : lines)
    if (contains(l, part)) return true;
  return false;
}

TEST(RosParams, MoveBaseDwaAndCostmapFiles) {
  const YamlFile dwa(
      "DWAPlannerROS:\n  max_vel_x: 0.55\n  min_vel_x: 0.0\n  max_rot_vel: 1.0\n  acc_lim_x: 2.5\n"
      "  acc_lim_theta: 3.2\n  sim_time: 1.7\n  vx_samples: 3\n  vth_samples: 20\n"
      "  controller_frequency: 20.0\n  xy_goal_tolerance: 0.2\n  path_distance_bias: 32.0\n"
      "  odom_topic: odom\n");
  const YamlFile costmap(
      "robot_radius: 0.25\nfootprint: [[-0.3, -0.2], [0.3, -0.2], [0.3, 0.2], [-0.3, 0.2]]\n"
      "inflation_layer:\n  cost_scaling_factor: 5.0\n  inflation_radius: 0.6\n");
  sim::NavigatorParams p;
  const RosParamReport r = apply_ros_params({dwa.path, costmap.path}, p);
  EXPECT_DOUBLE_EQ(p.dwa.robot.v_max, 0.55);
  EXPECT_DOUBLE_EQ(p.dwa.robot.v_min, 0.0);
  EXPECT_DOUBLE_EQ(p.dwa.robot.omega_max, 1.0);
  EXPECT_DOUBLE_EQ(p.dwa.robot.accel, 2.5);
  EXPECT_DOUBLE_EQ(p.dwa.robot.alpha, 3.2);
  EXPECT_DOUBLE_EQ(p.dwa.predict_time, 1.7);
  EXPECT_EQ(p.dwa.v_samples, 3);
  EXPECT_EQ(p.dwa.omega_samples, 20);
  EXPECT_DOUBLE_EQ(p.dwa.dt, 0.05);
  EXPECT_DOUBLE_EQ(p.goal_tolerance, 0.2);
  EXPECT_DOUBLE_EQ(p.dwa.robot.radius, 0.25);
  EXPECT_DOUBLE_EQ(p.cost_scaling_factor, 5.0);
  EXPECT_DOUBLE_EQ(p.cost_inflation_radius, 0.6);
  ASSERT_EQ(p.dwa.robot.footprint.size(), 4u);
  EXPECT_NEAR(p.dwa.robot.outline().inscribed_radius(), 0.2, 1e-12);
  EXPECT_EQ(r.applied.size(), 14u);
  EXPECT_TRUE(any_contains(
      r.applied, costmap.path + ":2: footprint -> robot.footprint = polygon of 4 vertices (inscribed 0.2 m, "
                                "circumscribed 0.3606 m)"));
  EXPECT_TRUE(any_contains(r.applied,
                           dwa.path + ":10: controller_frequency -> dt (1 / controller_frequency) = 0.05"));
  EXPECT_TRUE(any_contains(r.unmatched, dwa.path + ":12: path_distance_bias: scoring bias"));
  EXPECT_TRUE(any_contains(r.unmatched, dwa.path + ":13: odom_topic: no counterpart"));
  EXPECT_EQ(r.unmatched.size(), 2u);
}

TEST(RosParams, Nav2sFootprintStringAndABadPolygon) {
  sim::NavigatorParams p;
  const YamlFile good(
      "local_costmap:\n  ros__parameters:\n    footprint: \"[[0.3, 0.2], [-0.3, 0.2], [-0.3, -0.2], [0.3, "
      "-0.2]]\"\n");
  apply_ros_params({good.path}, p);
  EXPECT_EQ(p.dwa.robot.footprint.size(), 4u);
  const YamlFile bowtie("footprint: [[1, 1], [-1, -1], [1, -1], [-1, 1]]\n");
  try {
    apply_ros_params({bowtie.path}, p);
    ADD_FAILURE() << "a crossing polygon was read";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(bowtie.path +
                                         ":1: 'footprint' is not a usable polygon: footprint: edges 0"),
              std::string::npos)
        << e.what();
  }
  const YamlFile two("footprint: [[1, 1], [-1, -1]]\n");
  EXPECT_THROW(apply_ros_params({two.path}, p), std::exception);
}

TEST(RosParams, Nav2DwbNamespaces) {
  const YamlFile f(
      "controller_server:\n  ros__parameters:\n    controller_frequency: 10.0\n    FollowPath:\n"
      "      plugin: dwb_core::DWBLocalPlanner\n      max_vel_x: 0.26\n      max_vel_theta: 1.0\n"
      "      vtheta_samples: 20\n");
  sim::NavigatorParams p;
  const RosParamReport r = apply_ros_params({f.path}, p);
  EXPECT_DOUBLE_EQ(p.dwa.dt, 0.1);
  EXPECT_DOUBLE_EQ(p.dwa.robot.v_max, 0.26);
  EXPECT_EQ(p.dwa.omega_samples, 20);
  EXPECT_TRUE(any_contains(r.unmatched, ":5: plugin: no counterpart"));
}

TEST(RosParams, BadValuesNameFileLineAndKey) {
  const YamlFile text("DWAPlannerROS:\n  max_vel_x: fast\n");
  sim::NavigatorParams p;
  EXPECT_TRUE(contains(error_of([&] { apply_ros_params({text.path}, p); }), text.path + ":2:"));
  EXPECT_TRUE(contains(error_of([&] { apply_ros_params({text.path}, p); }), "max_vel_x"));
  const YamlFile negative("sim_time: -1\n");
  EXPECT_TRUE(contains(error_of([&] { apply_ros_params({negative.path}, p); }),
                       negative.path + ":1: 'sim_time' must be a number > 0"));
  const YamlFile fraction("vx_samples: 2.5\n");
  EXPECT_TRUE(contains(error_of([&] { apply_ros_params({fraction.path}, p); }), "a whole number 1..10000"));
  const YamlFile list("- 1\n- 2\n");
  EXPECT_TRUE(contains(error_of([&] { apply_ros_params({list.path}, p); }), "expected a YAML mapping"));
  EXPECT_FALSE(error_of([&] { apply_ros_params({"/nonexistent/dwa.yaml"}, p); }).empty());
  // A key that is a list (YAML's "? [a, b]") escaped as yaml-cpp's bad conversion (the fuzzer).
  const YamlFile complex_key("DWAPlannerROS:\n  max_vel_x: 0.5\n  ? [a, b]\n  : 1\n");
  EXPECT_TRUE(contains(error_of([&] { apply_ros_params({complex_key.path}, p); }),
                       complex_key.path + ":3: a parameter's name must be a plain word"));
  // Consistent values only: v_min above v_max is refused by the navigator's own check.
  const YamlFile crossed("max_vel_x: 0.2\nmin_vel_x: 0.5\n");
  EXPECT_THROW(apply_ros_params({crossed.path}, p), std::invalid_argument);
}

}  // namespace
}  // namespace gridnav::config
