// Evasion manoeuvres and the contingency against a mover's unseen turn (control/contingency.hpp).
#include "gridnav/control/contingency.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>

#include "gridnav/control/dwa.hpp"

namespace gridnav::control {
namespace {

struct Open {
  Grid grid{80, 80};
  ClearanceMap map{grid, 0.25, {-10.0, -10.0}};
};

// The dynamic suite's robot: agile, reversing at 0.3 m/s.
DwaParams agile() {
  DwaParams p = DwaParams::improved();
  p.robot.radius = 0.25;
  p.robot.v_min = -0.3;
  p.robot.accel = 1.0;
  p.robot.omega_max = 1.5;
  p.robot.alpha = 3.0;
  p.v_res = 0.05;
  p.omega_res = 0.1;
  p.predict_time = 2.0;
  return p;
}

TEST(EscapeStep, KeepsToTheAccelerations) {
  const DwaParams p = agile();
  Pose2D pose{0, 0, 0};
  Twist2D speed{1.0, 0.0};
  escape_step(pose, speed, {-0.3, 1.5}, p.robot, 0.1);
  EXPECT_NEAR(speed.v, 0.9, 1e-12);
  EXPECT_NEAR(speed.omega, 0.3, 1e-12);
  EXPECT_NEAR(pose.yaw, 0.03, 1e-12);
  for (int k = 0; k < 30; ++k) escape_step(pose, speed, {-0.3, 1.5}, p.robot, 0.1);
  EXPECT_NEAR(speed.v, -0.3, 1e-12);  // reached, and held
  EXPECT_NEAR(speed.omega, 1.5, 1e-12);
}

TEST(EscapeTargets, EachOnceWithinTheLimits) {
  const DwaParams p = agile();
  EXPECT_EQ(escape_targets(p.robot, 0.0).size(), 9u);  // the speed now is 0: {-0.3, 0, 1} x 3
  const std::vector<Twist2D> t = escape_targets(p.robot, 0.5);
  EXPECT_EQ(t.size(), 12u);
  for (const Twist2D& e : t) {
    EXPECT_GE(e.v, p.robot.v_min);
    EXPECT_LE(e.v, p.robot.v_max);
    EXPECT_LE(std::abs(e.omega), p.robot.omega_max);
  }
}

TEST(TurnHypotheses, OnlyMoversWithoutAForecastWithinReach) {
  MovingObstacle near{{2.0, 0.0}, {0.5, 0.0}, 0.3};
  MovingObstacle replayed = near;
  replayed.future =
      std::make_shared<const std::vector<Point2D>>(std::vector<Point2D>{{2.0, 0.0}, {2.05, 0.0}});
  const MovingObstacle far{{30.0, 0.0}, {0.5, 0.0}, 0.3};
  const MovingObstacle standing{{1.0, 1.0}, {0.0, 0.0}, 0.3};
  const auto h = turn_hypotheses({near, replayed, far, standing}, {0, 0}, 0.25, 1.0, 3.0);
  ASSERT_EQ(h.size(), 3u);  // the near one: back, and a quarter either way
  for (const TurnHypothesis& t : h) EXPECT_EQ(t.mover, 0);
  EXPECT_NEAR(h[0].obstacle.velocity.x, -0.5, 1e-12);
  EXPECT_NEAR(h[1].obstacle.velocity.y, 0.5, 1e-12);
  EXPECT_NEAR(h[2].obstacle.velocity.y, -0.5, 1e-12);
  for (const TurnHypothesis& t : h) EXPECT_DOUBLE_EQ(t.obstacle.position.x, 2.0);
}

// Closed loop among several movers, `movers(t)` the truth: the planner each cycle sees them at
// constant velocity (no forecast) and drives its command. Returns the least free distance met.
double drive_among(const DwaParams& p, Pose2D pose, Twist2D speed, Point2D goal, double seconds,
                   const std::function<std::vector<MovingObstacle>(double)>& movers) {
  Open o;
  DwaPlanner dwa(o.map, p);
  double least = INFINITY;
  for (double t = 0.0; t < seconds; t += p.dt) {
    const std::vector<MovingObstacle> now = movers(t);
    for (const MovingObstacle& m : now)
      least = std::min(least, gap(m, {pose.x, pose.y}, 0.0, p.robot.radius));
    if (least <= 0.0) break;
    speed = dwa.plan({pose, speed, goal, goal, now}).command;
    pose = step_pose(pose, speed, p.dt);
  }
  return least;
}

// The same with one mover, `mover(t)` the truth.
double drive(const DwaParams& p, Pose2D pose, Twist2D speed, Point2D goal, double seconds,
             const std::function<MovingObstacle(double)>& mover) {
  return drive_among(p, pose, speed, goal, seconds,
                     [&](double t) { return std::vector<MovingObstacle>{mover(t)}; });
}

}  // namespace
}  // namespace gridnav::control
namespace gridnav::control {
namespace {

// Encounters round a robot driving at 1 m/s along +x: a disc mover at 0.8 m/s from each point of
// a grid ahead and beside it, in each of 8 directions, turning back after `turn` seconds (never
// when turn is infinite). Counts the encounters that end in contact.
int contacts(const DwaParams& p, double turn, double speed = 0.8) {
  int hits = 0;
  for (double x = 0.8; x <= 2.4; x += 0.5) {
    for (double y = -1.5; y <= 1.5; y += 0.5) {
      for (int a = 0; a < 8; ++a) {
        const Point2D v{speed * std::cos(a * M_PI / 4), speed * std::sin(a * M_PI / 4)};
        auto mover = [&](double t) {
          const double ahead = std::min(t, turn), back = std::max(0.0, t - turn);
          const double sign = t < turn ? 1.0 : -1.0;
          return MovingObstacle{
              {x + v.x * (ahead - back), y + v.y * (ahead - back)}, {sign * v.x, sign * v.y}, 0.3};
        };
        if (gap(mover(0.0), {0, 0}, 0.0, p.robot.radius) < 0.2) continue;
        hits += drive(p, {0, 0, 0}, {1.0, 0.0}, {8, 0}, 4.0, mover) <= 0.0;
      }
    }
  }
  return hits;
}

TEST(Evasion, LeavesTheLineOfAFasterOncomingMover) {
  // The paper's robot (backing at 0.15 m/s) and a box mover at 0.2 m/s coming straight at it
  // down its line, never turning: backing straight, the robot is caught after the horizon;
  // ending its evasion out of the mover's course, it lets the mover pass (narrowly: the stop
  // after the evasion needs no more than no contact).
  DwaParams with = DwaParams::paper(), without = DwaParams::paper();
  with.v_res = without.v_res = 0.05;
  with.omega_res = without.omega_res = 0.05;
  without.evasion_off_course = false;
  auto mover = [](double t) {
    MovingObstacle o = MovingObstacle::outline(0.5, true, {0.5, 0.5});
    o.position = {4.0 - 0.2 * t, 0.0};
    o.velocity = {-0.2, 0.0};
    return o;
  };
  const double a = drive(with, {0, 0, 0}, {0.0, 0.0}, {8, 0}, 60.0, mover);
  const double b = drive(without, {0, 0, 0}, {0.0, 0.0}, {8, 0}, 60.0, mover);
  std::printf("least gap to an oncoming faster mover: %.2f m leaving its line, %.2f m without\n", a, b);
  EXPECT_GT(a, 0.0);
  EXPECT_LE(b, 0.0);
}

}  // namespace

TEST(Evasion, ManoeuvresMeetFewerMovers) {
  // A fast mover that turns back surprises the robot; a constant command cannot brake within the
  // horizon, a manoeuvre can (braking, turning or reversing within the accelerations).
  DwaParams with = agile(), without = agile();
  with.contingency = without.contingency = false;  // the manoeuvres alone
  with.evasion_off_course = without.evasion_off_course = false;
  without.evasion_manoeuvres = false;
  const int a = contacts(with, 0.5, 1.0) + contacts(with, 1.5, 1.0);
  const int b = contacts(without, 0.5, 1.0) + contacts(without, 1.5, 1.0);
  std::printf(
      "movers at 1 m/s turning back after 0.5 or 1.5 s: %d contacts with the evasion's manoeuvres, %d "
      "without\n",
      a, b);
  EXPECT_LT(a, b);
}

TEST(Contingency, FewerContactsWhenAMoverTurnsBack) {
  DwaParams with = agile(), without = agile();
  without.contingency = false;
  const int a = contacts(with, 1.0), b = contacts(without, 1.0);
  std::printf("movers turning back after 1 s: %d contacts with the contingency, %d without\n", a, b);
  EXPECT_LT(a, b);
}

TEST(Contingency, ChangesNothingWithoutAMoverInReach) {
  Open o;
  DwaParams with = agile(), without = agile();
  without.contingency = false;
  const std::vector<MovingObstacle> far{{{9.0, 9.0}, {0.5, 0.0}, 0.3}};
  DwaPlanner a(o.map, with), b(o.map, without);
  const DwaInput in{{0, 0, 0}, {0.5, 0.0}, {8, 0}, {8, 0}, far};
  const DwaResult ra = a.plan(in), rb = b.plan(in);
  EXPECT_EQ(ra.best, rb.best);
  EXPECT_TRUE(ra.way_out);
}

TEST(Contingency, SaysWhenNoCommandKeepsAWayOut) {
  // Right behind a mover that could turn back at once, in a corridor 0.75 m wide: no escape.
  Grid g{80, 80};
  for (int32_t x = 0; x < 80; ++x) {
    g.set_blocked({x, 38}, true);
    g.set_blocked({x, 42}, true);
  }
  const ClearanceMap map{g, 0.25, {-10.0, -10.0}};
  DwaParams p = agile();
  p.contingency_time = 3.0;
  DwaPlanner dwa(map, p);
  const std::vector<MovingObstacle> ahead{{{1.6, 0.125}, {0.6, 0.0}, 0.3}};
  const DwaResult r = dwa.plan({{0, 0.125, 0}, {0.4, 0.0}, {8, 0.125}, {8, 0.125}, ahead});
  EXPECT_EQ(r.status, DwaResult::Status::Ok);
  EXPECT_FALSE(r.way_out);
}

}  // namespace gridnav::control

namespace gridnav::control {
namespace {

// Chased from behind by a mover at 1 m/s while another crosses ahead heading away from the
// robot's line and turns back after `turn` seconds (never for 100): every rollout meets a mover
// and the robot evades. Counts the encounters of `p` that end in contact.
int chased_contacts(const DwaParams& p) {
  int hits = 0;
  for (double bx : {-1.0, -1.3, -1.6}) {
    for (double ax : {0.8, 1.2, 1.6}) {
      for (double ay : {-0.3, -0.6, -0.9}) {
        for (double v0 : {0.0, 0.5, 1.0}) {
          for (double turn : {0.3, 0.6, 1.0, 100.0}) {
            auto movers = [&](double t) {
              const double ahead = std::min(t, turn), back = std::max(0.0, t - turn);
              return std::vector<MovingObstacle>{
                  {{bx + t, 0.0}, {1.0, 0.0}, 0.3},
                  {{ax, ay - 0.9 * (ahead - back)}, {0.0, t < turn ? -0.9 : 0.9}, 0.25}};
            };
            hits += drive_among(p, {0, 0, 0}, {v0, 0}, {8, 0}, 6.0, movers) <= 0.0;
          }
        }
      }
    }
  }
  return hits;
}

TEST(Contingency, TheEvasionKeepsAWayOutWhenChased) {
  // evasion_way_out (the evasion's escape keeps a way out of the turn hypotheses) and
  // contingency_longest (with none, the one whose escape lasts longest), together and alone.
  DwaParams both = agile(), none = agile(), way_out = agile(), longest = agile();
  none.evasion_way_out = none.contingency_longest = false;
  way_out.contingency_longest = false;
  longest.evasion_way_out = false;
  const int a = chased_contacts(both), b = chased_contacts(none);
  std::printf(
      "chased, a mover ahead turning back: %d contacts of 324 with both, %d with neither, %d with "
      "evasion_way_out alone, %d with contingency_longest alone\n",
      a, b, chased_contacts(way_out), chased_contacts(longest));
  EXPECT_LT(a, b);
}

}  // namespace
}  // namespace gridnav::control
