#include "gridnav/control/dwa.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "../support/dwa_loop.hpp"
#include "../support/test_maps.hpp"

namespace gridnav::control {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// An empty 20 x 20 m map of 0.5 m cells with its origin at (-5, -5).
struct Open {
  Grid grid{40, 40};
  ClearanceMap map{grid, 0.5, {-5.0, -5.0}};
};

TEST(Dwa, WindowIsTheIntersection) {
  Open o;
  DwaParams p;  // v in [0, 1], |omega| <= 20 deg/s, a 0.2, alpha 50 deg/s^2, dt 0.1
  DwaPlanner dwa(o.map, p);
  auto bounds = [&](Twist2D now) {
    const DwaResult r = dwa.plan({{0, 0, 0}, now, {5, 0}, {5, 0}, {}});
    double vlo = 1e9, vhi = -1e9, wlo = 1e9, whi = -1e9;
    for (const Twist2D& s : r.samples) {
      vlo = std::min(vlo, s.v);
      vhi = std::max(vhi, s.v);
      wlo = std::min(wlo, s.omega);
      whi = std::max(whi, s.omega);
    }
    return std::array<double, 4>{vlo, vhi, wlo, whi};
  };
  auto b = bounds({0.5, 0.0});  // Vd inside Vs
  EXPECT_NEAR(b[0], 0.48, 1e-9);
  EXPECT_NEAR(b[1], 0.52, 1e-9);
  EXPECT_NEAR(b[2], -5 * kDeg, 1e-9);
  EXPECT_NEAR(b[3], 5 * kDeg, 1e-9);
  b = bounds({0.99, 18 * kDeg});  // clipped by v_max and omega_max
  EXPECT_NEAR(b[1], 1.0, 1e-9);
  EXPECT_NEAR(b[3], 20 * kDeg, 1e-9);
  EXPECT_NEAR(b[2], 13 * kDeg, 1e-9);
  b = bounds({0.0, 0.0});  // clipped by v_min
  EXPECT_NEAR(b[0], 0.0, 1e-12);
  EXPECT_NEAR(b[1], 0.02, 1e-9);
  p.v_samples = 20;
  p.omega_samples = 50;
  DwaPlanner fixed(o.map, p);
  EXPECT_EQ(fixed.plan({{0, 0, 0}, {0.5, 0.0}, {5, 0}, {5, 0}, {}}).samples.size(), 1000u);
}

// A wall ahead-left: with the costmap read, rollouts nearer the wall score lower in clearance by
// nav2's exponential (not the linear gap), and bad inflation parameters are refused.
TEST(Dwa, ClearanceCriticReadsACostmap) {
  Grid grid{40, 40};
  for (int32_t x = 0; x < 40; ++x) grid.set_blocked(x, 14, true);  // y = 2.0 .. 2.5 m
  ClearanceMap map{grid, 0.5, {-5.0, -5.0}};
  DwaParams p = DwaParams::improved();
  DwaPlanner plain(map, p), costed(map, p);
  CostmapParams cm;
  cm.inscribed_radius = 0.5;
  cm.inflation_radius = 3.0;
  cm.cost_scaling_factor = 2.0;
  costed.read_costmap(cm);
  const DwaInput in{{0, 0, 0}, {0.3, 0}, {10, 0}, {3, 0}, {}};
  const DwaResult a = plain.plan(in), b = costed.plan(in);
  auto clearance = [](const DwaResult& r) {
    for (const CriticScores& c : r.critics) {
      if (c.name == "clearance") return c.raw;
    }
    return std::vector<double>{};
  };
  const std::vector<double> ca = clearance(a), cb = clearance(b);
  ASSERT_EQ(ca.size(), cb.size());
  int differ = 0;
  for (size_t i = 0; i < ca.size(); ++i) {
    if (!b.admissible[i]) continue;
    EXPECT_GE(cb[i], 0.0);
    EXPECT_LE(cb[i], p.clearance_cap);
    differ += std::abs(ca[i] - cb[i]) > 1e-9;
  }
  EXPECT_GT(differ, 0);
  cm.cost_scaling_factor = -1.0;
  EXPECT_THROW(costed.read_costmap(cm), std::invalid_argument);
}

TEST(Dwa, RolloutFollowsTheModel) {
  Open o;
  DwaPlanner dwa(o.map, {});
  const auto poses = dwa.rollout({1, 2, 0.3}, {0.5, 0.2});
  ASSERT_EQ(poses.size(), 30u);
  Pose2D p{1, 2, 0.3};
  for (int k = 0; k < 30; ++k) p = step_pose(p, {0.5, 0.2}, 0.1);
  EXPECT_NEAR(poses.back().x, p.x, 1e-12);
  EXPECT_NEAR(poses.back().y, p.y, 1e-12);
}

TEST(Dwa, NormalizedScoresOfAHandBuiltCase) {
  // Open field, three v samples and one omega: heading and clearance are equal for all, the
  // velocity term decides. Robot at the origin facing the goal on +x.
  Open o;
  DwaParams p;
  p.v_samples = 3;
  p.omega_samples = 1;
  p.braking_constraint = false;
  DwaPlanner dwa(o.map, p);
  const DwaResult r = dwa.plan({{0, 0, 0}, {0.5, 0.0}, {8, 0}, {8, 0}, {}});
  ASSERT_EQ(r.samples.size(), 3u);
  ASSERT_EQ(r.critics.size(), 3u);
  const auto& vel = r.critics[2];
  EXPECT_EQ(vel.name, "velocity");
  // Sum normalization: v / (0.48 + 0.5 + 0.52).
  EXPECT_NEAR(vel.normalized[0], 0.48 / 1.5, 1e-12);
  EXPECT_NEAR(vel.normalized[2], 0.52 / 1.5, 1e-12);
  const auto& head = r.critics[0];
  EXPECT_NEAR(head.raw[1], kPi, 1e-9);  // facing the goal exactly
  EXPECT_NEAR(head.normalized[1], 1.0 / 3.0, 1e-9);
  const auto& clear = r.critics[1];
  EXPECT_NEAR(clear.raw[0], p.clearance_cap, 1e-12);  // no obstacle: capped
  // Score = a h + b d + c v on the normalized terms; the fastest wins.
  EXPECT_NEAR(r.score[2], 0.05 / 3 + 0.2 / 3 + 0.1 * 0.52 / 1.5, 1e-12);
  EXPECT_EQ(r.best, 2);
  EXPECT_NEAR(r.command.v, 0.52, 1e-12);

  // MinMax: the extremes map to 0 and 1; equal terms to 0.
  p.normalization = Normalization::MinMax;
  DwaPlanner mm(o.map, p);
  const DwaResult q = mm.plan({{0, 0, 0}, {0.5, 0.0}, {8, 0}, {8, 0}, {}});
  EXPECT_NEAR(q.critics[2].normalized[0], 0.0, 1e-12);
  EXPECT_NEAR(q.critics[2].normalized[1], 0.5, 1e-9);
  EXPECT_NEAR(q.critics[2].normalized[2], 1.0, 1e-12);
  EXPECT_NEAR(q.critics[1].normalized[1], 0.0, 1e-12);
}

TEST(Dwa, SafetyPenaltyAndDynamicWeight) {
  // A wall 1.2 m ahead; robot radius 0.3, cells of 0.5 m (obstacle discs of 0.25 m).
  Grid g{40, 40};
  for (int32_t y = 0; y < 40; ++y) g.set_blocked(14, y, true);  // centre x = -5 + 7.25 = 2.25
  const ClearanceMap map(g, 0.5, {-5.0, -5.0});
  DwaParams p = DwaParams::improved();
  DwaPlanner dwa(map, p);
  // y = 0.25 is a row of cell centres: the nearest wall centre is straight ahead.
  const DwaResult r = dwa.plan({{0.5, 0.25, 0.0}, {0.3, 0.0}, {8, 0.25}, {8, 0.25}, {}});
  ASSERT_EQ(r.critics.size(), 5u);  // and time_to_collision
  EXPECT_EQ(r.critics[3].name, "safety_penalty");
  EXPECT_EQ(r.critics[4].name, "time_to_collision");
  // d_near = 2.25 - 0.5 - 0.25 - 0.3 = 1.2 >= d_far = 1.0: lambda = lambda_max.
  EXPECT_NEAR(r.d_near, 1.2, 1e-9);
  EXPECT_NEAR(r.lambda, 1.5, 1e-12);
  for (size_t i = 0; i < r.samples.size(); ++i) {
    if (!r.admissible[i]) continue;
    EXPECT_NEAR(r.critics[3].raw[i], 1.2 * std::max(0.0, 0.5 - r.min_gap[i]), 1e-12);
  }
  // Closer: d_near 0.7, between d_safe 0.5 and d_far 1.0.
  const DwaResult near = dwa.plan({{1.0, 0.25, 0.0}, {0.1, 0.0}, {8, 0.25}, {8, 0.25}, {}});
  EXPECT_NEAR(near.d_near, 0.7, 1e-9);
  EXPECT_NEAR(near.lambda, 0.5 + 1.0 * (0.7 - 0.5) / 0.5, 1e-9);
}

TEST(Dwa, PenaltyIsScaledLikeTheClearanceTerm) {
  // Sum: penalty_i / sum of the clearance term's raw values (both metres), not its own sum.
  Grid g{40, 40};
  for (int32_t y = 0; y < 40; ++y) g.set_blocked(14, y, true);
  const ClearanceMap map(g, 0.5, {-5.0, -5.0});
  DwaPlanner dwa(map, DwaParams::improved());
  const DwaResult r = dwa.plan({{1.0, 0.25, 0.0}, {0.1, 0.0}, {8, 0.25}, {8, 0.25}, {}});
  double clearance_sum = 0.0;
  for (size_t i = 0; i < r.samples.size(); ++i) clearance_sum += r.admissible[i] ? r.critics[1].raw[i] : 0.0;
  int penalised = 0;
  for (size_t i = 0; i < r.samples.size(); ++i) {
    if (!r.admissible[i]) continue;
    EXPECT_NEAR(r.critics[3].normalized[i], r.critics[3].raw[i] / clearance_sum, 1e-12);
    penalised += r.critics[3].raw[i] > 0.0;
  }
  EXPECT_GT(penalised, 0);
}

TEST(Dwa, PenaltyAsksNoMoreThanThePathKeeps) {
  // A corridor 0.7 m wide (0.1 m cells, walls at y <= 0 and y >= 0.8 m) for a robot of radius
  // 0.25 m, 0.3 m before its mouth with the heading 4 degrees off: every rollout towards it
  // keeps ~0.1 m, standing still keeps 0.2 m. With d_safe 0.2 m the penalty of every forward
  // rollout makes standing still win; with d_safe capped at what the path keeps (0.08 m), it
  // goes in. (Found on MRPB's track, where the robot stood at such a mouth for 240 s.)
  Grid g{60, 9};
  for (int32_t x = 0; x < 60; ++x) {
    g.set_blocked(x, 0, true);
    g.set_blocked(x, 8, true);
  }
  for (int32_t x = 0; x < 20; ++x) {  // an open hall before the mouth at x = 2 m
    for (int32_t y : {0, 8}) g.set_blocked(x, y, false);
  }
  const ClearanceMap map(g, 0.1, {0.0, 0.0});
  DwaParams p = DwaParams::improved();
  p.robot.radius = 0.25;
  p.robot.v_max = 0.55;
  p.robot.accel = 1.0;
  p.d_safe = 0.2;
  p.obstacle_cell_radius = 0.1 * std::sqrt(0.5);
  p.clearance_to_path = true;  // as the MRPB suite: the clearance term is capped the same way
  DwaInput in{{1.7, 0.45, 4.0 * kDeg}, {0.0, 0.0}, {5.0, 0.45}, {3.0, 0.45}, {}};
  in.path_clearance = 0.08;
  DwaPlanner with(map, p);
  const DwaResult a = with.plan(in);
  p.penalty_to_path = false;
  DwaPlanner without(map, p);
  const DwaResult b = without.plan(in);
  std::printf("corridor mouth: v = %.2f with penalty_to_path, %.2f without\n", a.command.v, b.command.v);
  EXPECT_GT(a.command.v, 0.0);
  EXPECT_LE(b.command.v, 1e-12);
  // A navigator's stall recovery: among the admissible rollouts, only those that move forward.
  in.require_motion = true;
  const DwaResult c = without.plan(in);
  EXPECT_GT(c.command.v, 1e-6);
  EXPECT_TRUE(c.admissible[size_t(c.best)]);
}

TEST(Dwa, APolygonRobotFitsWhereItsCircumscribedDiscDoesNot) {
  // A corridor whose free band is y in (0.1, 0.7) m (walls on rows 0 and 7 of 0.1 m cells,
  // cells as discs of 0.05 m): a 0.8 x 0.3 m robot along it keeps 0.15 m either side; its
  // circumscribed disc (0.43 m) cannot be there at all, its inscribed one (0.15 m) could turn.
  Grid g{80, 8};
  for (int32_t x = 0; x < 80; ++x) {
    g.set_blocked(x, 0, true);
    g.set_blocked(x, 7, true);
  }
  const ClearanceMap map(g, 0.1, {0.0, 0.0});
  DwaParams p = DwaParams::improved();
  p.robot.footprint = {{0.4, 0.15}, {-0.4, 0.15}, {-0.4, -0.15}, {0.4, -0.15}};
  p.robot.accel = 1.0;
  p.robot.omega_max = 1.5;
  p.robot.alpha = 3.0;
  p.obstacle_cell_radius = 0.05;
  p.predict_time = 2.0;
  DwaPlanner dwa(map, p);
  EXPECT_NEAR(dwa.static_gap(Pose2D{2.0, 0.4, 0.0}), 0.15, 1e-9);
  // Turned 30 degrees its corners reach 0.4 sin 30 + 0.15 cos 30 = 0.33 m from the axis: in the walls.
  EXPECT_LT(dwa.static_gap(Pose2D{2.0, 0.4, 0.5236}), 0.0);
  const DwaResult r = dwa.plan({{2.0, 0.4, 0.0}, {0.5, 0.0}, {7.0, 0.4}, {4.0, 0.4}, {}});
  ASSERT_EQ(r.status, DwaResult::Status::Ok);
  EXPECT_GT(r.command.v, 0.3);  // driving on along it
  // Every admissible rollout keeps the polygon clear at every pose (checked against the exact
  // polygon distance to each wall cell, at a finer step than the rollout's own).
  for (size_t i = 0; i < r.samples.size(); ++i) {
    if (!r.admissible[i]) continue;
    for (const Pose2D q : dwa.rollout({2.0, 0.4, 0.0}, r.samples[i])) {
      std::vector<Point2D> placed;
      p.robot.outline().place(q, placed);
      for (int32_t x = 0; x < 80; ++x) {
        for (const int32_t y : {0, 7}) {
          EXPECT_GT(polygon_point_distance(placed, {0.1 * x + 0.05, 0.1 * y + 0.05}) - 0.05, 0.0);
        }
      }
    }
  }
  // The same robot as a disc of its circumscribed radius is refused at once.
  DwaParams disc = p;
  disc.robot.footprint.clear();
  disc.robot.radius = p.robot.bounding_radius();
  DwaPlanner round(map, disc);
  EXPECT_LT(round.static_gap(Point2D{2.0, 0.4}), 0.0);
}

TEST(Dwa, CollidingRolloutsAreInadmissibleAndNoneMeansBrake) {
  // A wall right in front of a fast robot: the straight rollouts collide.
  Grid g{40, 40};
  for (int32_t y = 0; y < 40; ++y) g.set_blocked(12, y, true);  // centre x = 1.25
  const ClearanceMap map(g, 0.5, {-5.0, -5.0});
  DwaParams p;
  p.braking_constraint = false;
  DwaPlanner dwa(map, p);
  const DwaResult r = dwa.plan({{0.0, 0.0, 0.0}, {0.8, 0.0}, {8, 0}, {8, 0}, {}});
  EXPECT_EQ(r.status, DwaResult::Status::NoAdmissible);
  EXPECT_EQ(r.admissible_count, 0);
  EXPECT_NEAR(r.command.v, 0.78, 1e-12);  // braking at a = 0.2
  for (const double m : r.min_gap) EXPECT_LE(m, 0.0);
  // Slow and turning away there is a way out.
  const DwaResult slow = dwa.plan({{0.0, 0.0, kPi / 2}, {0.1, 0.0}, {8, 0}, {8, 0}, {}});
  EXPECT_EQ(slow.status, DwaResult::Status::Ok);
}

TEST(Dwa, PredictedMoversBlockRollouts) {
  Open o;
  DwaParams p;
  p.braking_constraint = false;
  DwaPlanner dwa(o.map, p);
  // A disc crossing the robot's straight line 1.5 m ahead, arriving in about 1.5 s.
  MovingObstacle m;
  m.position = {1.5, -1.5};
  m.velocity = {0.0, 1.0};
  m.radius = 0.3;
  const DwaResult with = dwa.plan({{0, 0, 0}, {1.0, 0.0}, {8, 0}, {8, 0}, {m}});
  const DwaResult without = dwa.plan({{0, 0, 0}, {1.0, 0.0}, {8, 0}, {8, 0}, {}});
  EXPECT_LT(with.admissible_count, without.admissible_count);
  EXPECT_EQ(without.admissible_count, int(without.samples.size()));
}

TEST(Dwa, GapToDiscsAndBoxes) {
  MovingObstacle d;
  d.position = {0, 0};
  d.velocity = {1, 0};
  d.radius = 0.5;
  EXPECT_NEAR(gap(d, {3, 0}, 1.0, 0.2), 3 - 1 - 0.5 - 0.2, 1e-12);
  MovingObstacle b;
  b.box = true;
  b.position = {0, 0};
  b.half_extent = {1.0, 0.5};
  EXPECT_NEAR(gap(b, {2, 0}, 0.0, 0.1), 0.9, 1e-12);
  EXPECT_NEAR(gap(b, {4, 4.5}, 0.0, 0.0), 5.0, 1e-12);  // from the corner (1, 0.5)
  EXPECT_LT(gap(b, {0.2, 0.1}, 0.0, 0.0), 0.0);         // inside
}

TEST(Dwa, ParametersAreRangeChecked) {
  Open o;
  DwaParams p;
  p.robot.accel = -1.0;
  try {
    DwaPlanner bad(o.map, p);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("robot.accel"), std::string::npos);
  }
  p = {};
  p.v_res = NAN;
  EXPECT_THROW(DwaPlanner(o.map, p), std::invalid_argument);
  p = {};
  p.predict_time = 0.01;
  EXPECT_THROW(DwaPlanner(o.map, p), std::invalid_argument);
  EXPECT_NO_THROW(DwaPlanner(o.map, DwaParams::paper()));
}

// The PythonRobotics DWA demo: start (0, 0, pi/8), goal (10, 10), point obstacles, a 1 m robot
// radius, 1 m/s, 40 deg/s, predict 3 s.
TEST(DwaClosedLoop, PythonRoboticsDemoReachesTheGoal) {
  const int pts[][2] = {{-1, -1}, {0, 2},  {4, 2},  {5, 4},   {5, 5},   {5, 6},   {5, 9},  {8, 9},
                        {7, 9},   {8, 10}, {9, 11}, {12, 13}, {12, 12}, {15, 15}, {13, 13}};
  Grid g{41, 41};  // cell (i, j) has its centre at (i - 10, j - 10)
  for (const auto& q : pts) g.set_blocked(q[0] + 10, q[1] + 10, true);
  const ClearanceMap map(g, 1.0, {-10.5, -10.5});
  for (const bool improved : {false, true}) {
    DwaParams p = improved ? DwaParams::improved() : DwaParams::classic();
    p.robot.radius = 1.0;
    p.robot.v_max = 1.0;
    p.robot.v_min = -0.5;
    p.robot.omega_max = 40 * kDeg;
    p.robot.alpha = 40 * kDeg;
    p.omega_res = 0.1 * kDeg;
    p.obstacle_cell_radius = 0.0;  // point obstacles
    DwaPlanner dwa(map, p);
    const test::LoopResult r = test::drive(dwa, map, {0, 0, kPi / 8}, {10, 10}, 1.0, 1000, 0.0);
    std::printf("%s DWA: reached %d in %d steps (%.1f s), least gap %.3f m\n",
                improved ? "improved" : "classic", r.reached, r.steps, r.steps * p.dt, r.least_gap);
    EXPECT_FALSE(r.collided);
    EXPECT_TRUE(r.reached);
  }
}

// A U-shaped trap open towards the robot, the goal behind its closed end: DWA alone drives into
// the U and stays there (the navigator's replanning is what gets out).
TEST(DwaClosedLoop, UTrapHoldsDwaAlone) {
  Grid g{40, 40};  // 0.5 m cells, 20 x 20 m, origin (0, 0)
  for (int32_t x = 8; x <= 24; ++x) {
    g.set_blocked(x, 12, true);  // lower arm, y = 6.25
    g.set_blocked(x, 27, true);  // upper arm, y = 13.75
  }
  for (int32_t y = 12; y <= 27; ++y) g.set_blocked(24, y, true);  // closed end, x = 12.25
  const ClearanceMap map(g, 0.5, {0.0, 0.0});
  for (const bool improved : {false, true}) {
    DwaParams p = improved ? DwaParams::improved() : DwaParams::classic();
    DwaPlanner dwa(map, p);
    const Point2D goal{17.0, 10.0};
    const test::LoopResult r = test::drive(dwa, map, {6.0, 10.0, 0.0}, goal, 0.5, 1200, 0.25);
    const Pose2D end = r.trajectory.back();
    std::printf(
        "%s DWA in the U-trap: reached %d, collided %d, after %.0f s at (%.2f, %.2f), "
        "%.2f m from the goal\n",
        improved ? "improved" : "classic", r.reached, r.collided, r.steps * p.dt, end.x, end.y,
        r.final_distance);
    EXPECT_FALSE(r.reached);
    EXPECT_FALSE(r.collided);
    EXPECT_LT(end.x, 12.25);  // still inside the U
    EXPECT_GT(end.y, 6.25);
    EXPECT_LT(end.y, 13.75);
  }
}

}  // namespace
}  // namespace gridnav::control
