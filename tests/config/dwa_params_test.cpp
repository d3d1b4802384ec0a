#include "gridnav/config/dwa_params.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "../io/error_of.hpp"

namespace gridnav::config {

using io::error_of;
using io::ParseError;
namespace {

TEST(DwaParamsYaml, PresetsAndOverrides) {
  const control::DwaParams p = parse_dwa_params(
      "preset: paper\nrobot:\n  radius: 0.25\n  accel: 0.5\npredict_time: 2.0\n"
      "normalization: minmax\nsafety_penalty: false\nv_samples: 20\n",
      "p.yaml");
  EXPECT_DOUBLE_EQ(p.robot.v_max, 0.3);  // from the preset
  EXPECT_DOUBLE_EQ(p.robot.omega_max, 0.3);
  EXPECT_TRUE(p.subgoal_heading);
  EXPECT_DOUBLE_EQ(p.robot.radius, 0.25);
  EXPECT_DOUBLE_EQ(p.robot.accel, 0.5);
  EXPECT_DOUBLE_EQ(p.predict_time, 2.0);
  EXPECT_EQ(p.normalization, control::Normalization::MinMax);
  EXPECT_FALSE(p.safety_penalty);
  EXPECT_EQ(p.v_samples, 20);
  const control::DwaParams c = parse_dwa_params("", "empty.yaml");
  EXPECT_TRUE(c.subgoal_heading);  // classic too: Algorithm 1 hands it the sub-goal
  EXPECT_FALSE(c.safety_penalty);
  EXPECT_FALSE(c.safe_stop);
  // Over a base: the suites' --dwa-set.
  const control::DwaParams o = override_dwa_params(p, "{stand_time: 2, robot: {v_max: 0.5}}", "--dwa-set");
  EXPECT_DOUBLE_EQ(o.stand_time, 2.0);
  EXPECT_DOUBLE_EQ(o.robot.v_max, 0.5);
  EXPECT_DOUBLE_EQ(o.robot.radius, 0.25);  // kept from the base
  EXPECT_THROW(override_dwa_params(p, "{stand_time: -1}", "--dwa-set"), ParseError);
  EXPECT_THROW(dwa_preset("fancy"), std::invalid_argument);
}

TEST(DwaParamsYaml, ClearErrors) {
  auto err = [](const std::string& y) { return error_of([&] { parse_dwa_params(y, "p.yaml"); }); };
  EXPECT_NE(err("dt: 0.1\nrobot:\n  accel: -0.2\n").find("p.yaml:3: DWA parameter 'robot.accel' must be > 0"),
            std::string::npos);
  EXPECT_NE(err("v_res: .nan\n").find("p.yaml:1: 'v_res' must be a finite number"), std::string::npos);
  EXPECT_NE(err("v_res: 0\n").find("p.yaml:1: DWA parameter 'v_res' must be > 0"), std::string::npos);
  EXPECT_NE(err("dtt: 0.1\n").find("p.yaml:1: unknown key 'dtt'"), std::string::npos);
  EXPECT_NE(err("robot:\n  speed: 1\n").find("p.yaml:2: unknown key 'robot.speed'"), std::string::npos);
  EXPECT_NE(err("preset: fast\n").find("p.yaml:1: unknown DWA preset 'fast'"), std::string::npos);
  EXPECT_NE(err("safety_penalty: maybe\n").find("'safety_penalty' must be true or false"), std::string::npos);
  EXPECT_NE(err("v_samples: 2.5\n").find("'v_samples' must be an integer"), std::string::npos);
  EXPECT_NE(err("[1, 2]\n").find("expected a YAML mapping"), std::string::npos);
  EXPECT_NE(err("dt: [\n").find("invalid YAML"), std::string::npos);
  EXPECT_NE(err("predict_time: 0.05\n").find("'predict_time' must be in [dt, 100]"), std::string::npos);
  EXPECT_EQ(err("predict_time: 1e-300\n"),
            "p.yaml:1: DWA parameter 'predict_time' must be in [dt, 100] [s], got 1e-300");  // not 0.000000
}

TEST(DwaParamsYaml, AFootprintPolygon) {
  const control::DwaParams p = parse_dwa_params(
      "robot:\n  footprint: [[0.254, 0.215], [-0.254, 0.215], [-0.254, -0.215], [0.254, -0.215]]\n",
      "p.yaml");
  ASSERT_EQ(p.robot.footprint.size(), 4u);
  EXPECT_NEAR(p.robot.inscribed_radius(), 0.215, 1e-12);
  EXPECT_NEAR(p.robot.bounding_radius(), std::hypot(0.254, 0.215), 1e-12);
  auto err = [](const std::string& y) { return error_of([&] { parse_dwa_params(y, "p.yaml"); }); };
  EXPECT_EQ(err("robot:\n  footprint: [[1, 0], [0, 1]]\n"),
            "p.yaml:2: 'robot.footprint' is not a usable polygon: footprint: a polygon needs at least 3 "
            "vertices, got 2");
  EXPECT_EQ(err("robot:\n  footprint: [[1, 0], [0, 1], [x, 1]]\n")
                .find("p.yaml:2: 'robot.footprint' must be a finite number"),
            0u);
  EXPECT_EQ(err("robot:\n  footprint: 0.3\n"),
            "p.yaml:2: 'robot.footprint' must be a list of [x, y] points in metres, e.g. [[0.25, 0.2], "
            "[-0.25, 0.2], "
            "...]");
  EXPECT_EQ(err("robot:\n  footprint: [[1, 0, 2], [0, 1], [-1, -1]]\n"),
            "p.yaml:2: 'robot.footprint' point 0 must be a pair [x, y]");
}

TEST(DwaParamsYaml, TheWorkOfACycleIsBounded) {
  // Values that passed every range but hung the tool or exhausted memory (issue 13).
  auto err = [](const std::string& y) { return error_of([&] { parse_dwa_params(y, "p.yaml"); }); };
  EXPECT_EQ(err("dt: 1e-300\n"),
            "p.yaml:1: DWA parameters: predict_time / dt = 3e+300 rollout steps; at most 10000");
  EXPECT_NE(err("dt: 0.001\nstand_time: 100\n").find("stand_time / dt = 100000 steps; at most 10000"),
            std::string::npos);
  // The window spans 2 accel dt = 0.04 m/s: 4e7 + 1 speeds; 2 alpha dt / omega_res + 1 = 11 turn rates.
  EXPECT_NE(err("v_res: 1e-9\n").find("the dynamic window holds up to 4e+07 x 11 velocity samples"),
            std::string::npos);
  EXPECT_NE(err("v_samples: 10000\nomega_samples: 10000\n").find("10000 x 10000 velocity samples"),
            std::string::npos);
  EXPECT_NE(err("v_samples: 1000\nomega_samples: 100\npredict_time: 30\n").find("poses to check"),
            std::string::npos);
  EXPECT_EQ(err("v_samples: 300\nomega_samples: 300\n"), "");  // 90,000 samples x 60 steps: allowed
}

}  // namespace
}  // namespace gridnav::config
