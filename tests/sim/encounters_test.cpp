#include "gridnav/sim/encounters.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../support/room.hpp"
#include "gridnav/report/encounters.hpp"
#include "gridnav/report/trace.hpp"

namespace gridnav::sim {
namespace {

TEST(Encounters, OneStretchWhileTheMoverIsNear) {
  // The robot drives along y = 0 at 0.5 m/s, slowing to 0.2 while a disc of 0.3 m stands 1 m
  // above its path at x = 2 (surface distance 1 - 0.3 - 0.2 = 0.5 m at the closest).
  std::vector<TraceStep> trace;
  for (int i = 0; i <= 40; ++i) {
    TraceStep s;
    s.t = 0.1 * i;
    s.pose = {0.1 * i, 0.0, 0.0};
    s.command = {std::abs(s.pose.x - 2.0) < 0.5 ? 0.2 : 0.5, 0.0};
    s.movers = {{2.0, 1.0}};
    trace.push_back(s);
  }
  const control::MovingObstacle disc{{0, 0}, {0, 0}, 0.3, false, {}};
  const std::vector<Encounter> e = mover_encounters({disc}, trace, 0.2, 0.6);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NEAR(e[0].min_distance, 0.5, 1e-12);
  EXPECT_NEAR(e[0].t_begin, 1.6, 1e-9);  // within 0.6 m when |x - 2| < 0.458
  EXPECT_TRUE(e[0].slowed);
  EXPECT_FALSE(e[0].steered);
  EXPECT_TRUE(mover_encounters({disc}, trace, 0.2, 0.4).empty());
  EXPECT_THROW(mover_encounters({disc}, trace, 0.2, 0.0), std::invalid_argument);
  EXPECT_THROW(mover_encounters({}, trace, 0.2), std::invalid_argument);  // a step with a mover too many
}

// The robot along y = 0 at 0.5 m/s but v(x) near x = 2, omega w(x); a disc 1 m above x = 2.
std::vector<TraceStep> drive(double v_near, double w_near, bool mover) {
  std::vector<TraceStep> trace;
  for (int i = 0; i <= 40; ++i) {
    TraceStep s;
    s.t = 0.1 * i;
    s.pose = {0.1 * i, 0.0, 0.0};
    const bool near = std::abs(s.pose.x - 2.0) < 0.5;
    s.command = {near ? v_near : 0.5, near ? w_near : 0.0};
    if (mover) s.movers = {{2.0, 1.0}};
    trace.push_back(s);
  }
  return trace;
}

TEST(Encounters, AttributedOnlyWhereTheRunWithoutMoversDiffers) {
  const control::MovingObstacle disc{{0, 0}, {0, 0}, 0.3, false, {}};
  const std::vector<TraceStep> run = drive(0.2, 0.1, true);
  // Without movers the robot drives on at 0.5 m/s straight: the slowing and turning are the mover's.
  const std::vector<TraceStep> open = drive(0.5, 0.0, false);
  std::vector<Encounter> e = mover_encounters({disc}, run, 0.2, 0.6, &open);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_TRUE(e[0].attributed);
  EXPECT_TRUE(e[0].slowed);
  EXPECT_TRUE(e[0].steered);
  EXPECT_NEAR(e[0].v_alone, 0.5, 1e-12);
  EXPECT_NEAR(e[0].omega_difference, 0.1, 1e-12);
  // Without movers it slows and turns there too (a corner): nothing to attribute to the mover.
  const std::vector<TraceStep> corner = drive(0.19, 0.08, false);
  e = mover_encounters({disc}, run, 0.2, 0.6, &corner);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_FALSE(e[0].slowed);
  EXPECT_FALSE(e[0].steered);  // 0.02 rad/s apart
  // Without the run, the old reading: against its own speed on entry.
  e = mover_encounters({disc}, run, 0.2, 0.6);
  EXPECT_FALSE(e[0].attributed);
  EXPECT_TRUE(e[0].slowed);
}

TEST(Encounters, ChatterCountsTheAngularAccelerationsSignChanges) {
  std::vector<TraceStep> trace(11);
  const double omega[] = {0.0, 0.1, 0.0, 0.1, 0.1, 0.0,
                          0.0, 0.0, 0.2, 0.3, 0.4};  // up down up (flat) down (flat) up
  for (int i = 0; i <= 10; ++i) {
    trace[size_t(i)].t = 0.1 * i;
    trace[size_t(i)].command.omega = omega[i];
  }
  EXPECT_NEAR(angular_chatter(trace), 4.0 / 1.0, 1e-9);  // 4 changes in 1 s
  EXPECT_EQ(angular_chatter({}), 0.0);
  trace.resize(2);
  EXPECT_EQ(angular_chatter(trace), 0.0);
}

TEST(Encounters, TheTraceReadBackGivesTheSame) {
  config::Scenario s = test::room_scenario();
  Mover m;
  m.waypoints = {{15.0, 1.0}, {15.0, 9.0}};
  m.speed = 0.4;
  m.radius = 0.4;
  s.world.movers.push_back(m);
  s.navigator.sensor_range = 5.0;
  const EpisodeResult r = run_episode(s.world, s.episode, s.navigator);
  const std::vector<Encounter> direct = mover_encounters(s.world, r, s.navigator.dwa.robot.radius);
  const std::vector<Encounter> read = report::mover_encounters(report::trace_json(s, r));
  ASSERT_FALSE(direct.empty()) << r.steps << " steps, success " << r.success << ", trace " << r.trace.size();
  ASSERT_EQ(direct.size(), read.size());
  for (size_t i = 0; i < direct.size(); ++i) {
    EXPECT_EQ(direct[i].mover, read[i].mover);
    EXPECT_DOUBLE_EQ(direct[i].t_begin, read[i].t_begin);
    EXPECT_DOUBLE_EQ(direct[i].min_distance, read[i].min_distance);
    EXPECT_EQ(direct[i].slowed, read[i].slowed);
  }
  // One rule for the robot's radius of a read trace (the pictures' too): without the key, the
  // default robot's; a radius that is no number > 0 is refused by name.
  nlohmann::json j = nlohmann::json::parse(report::trace_json(s, r));
  ASSERT_DOUBLE_EQ(j.at("robot_radius").get<double>(), control::RobotParams{}.radius);  // the room's robot
  j.erase("robot_radius");
  const std::vector<Encounter> unsized = report::mover_encounters(j.dump());
  ASSERT_EQ(unsized.size(), direct.size());
  EXPECT_DOUBLE_EQ(unsized[0].min_distance, direct[0].min_distance);
  j["robot_radius"] = -1.0;
  try {
    report::mover_encounters(j.dump());
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "not a gridnav trace: robot_radius: a number > 0 [m]");
  }
}

}  // namespace
}  // namespace gridnav::sim
