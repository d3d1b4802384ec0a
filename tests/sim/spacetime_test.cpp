// The space-time search: its plans keep every predicted mover at the margin at every time, wait
// or go round when a mover crosses, are as fast as the static way when nothing is near, and are
// the same for the same input.
#include <gtest/gtest.h>

#include <cmath>

#include "gridnav/sim/navigator.hpp"
#include "gridnav/sim/spacetime.hpp"

using namespace gridnav;
using namespace gridnav::sim;

namespace {

// A 20 m x 10 m floor of 0.2 m cells (no wall but the edge).
Grid floor_grid() { return Grid(100, 50); }

control::MovingObstacle disc(Point2D at, Point2D velocity, double radius = 0.3) {
  control::MovingObstacle o;
  o.position = at;
  o.velocity = velocity;
  o.radius = radius;
  return o;
}

SpaceTimeParams params() {
  SpaceTimeParams p;
  p.horizon = 4.0;
  p.speed = 0.9;
  p.margin = 0.1;
  p.growth = 0.1;
  p.robot_radius = 0.25;
  return p;
}

// The least free distance, over the plan's points, to each mover where it is predicted then,
// less the margin the plan was to keep then (>= 0: kept).
double least_spare(const SpaceTimePath& path, const std::vector<control::MovingObstacle>& movers,
                   const SpaceTimeParams& p) {
  double least = INFINITY;
  for (size_t k = 1; k < path.points.size(); ++k) {
    const double t = double(k) * path.step;
    for (const auto& o : movers) {
      // The plan's points are cell centres or between two: the robot's centre is within half a
      // lattice diagonal of one checked.
      least = std::min(least, control::gap(o, path.points[k], t, p.robot_radius) - p.margin - p.growth * t);
    }
  }
  return least;
}

}  // namespace

TEST(SpaceTime, WithNothingNearItGoesStraightAtThePlanningSpeed) {
  const Grid g = floor_grid();
  SpaceTimePlanner st({0.0, 0.0}, 0.2);
  st.set_goal(g, {19.0, 5.0}, 0.5);
  EXPECT_NEAR(st.cost_to_go({5, 25}), 19.0 - 1.1 - 0.4, 0.21);  // to within the tolerance
  const auto path = st.plan(g, {1.1, 5.1}, {}, params());
  ASSERT_TRUE(path.ok);
  EXPECT_FALSE(path.constrained);
  EXPECT_NEAR(path.points.front().x, 1.1, 1e-12);
  // Four seconds at 0.9 m/s, straight along y = 5.1.
  EXPECT_NEAR(path.points.back().x, 1.1 + 0.9 * 4.0, 0.25);
  EXPECT_NEAR(path.points.back().y, 5.1, 0.21);  // the goal's row or the one below
  EXPECT_NEAR(path.at(2.0).x, 1.1 + 1.8, 0.25);
  EXPECT_NEAR(path.at(100.0).x, path.points.back().x, 1e-12);
}

TEST(SpaceTime, ACrossingMoverIsLetThroughOrPassedBehindNeverMet) {
  const Grid g = floor_grid();
  SpaceTimePlanner st({0.0, 0.0}, 0.2);
  st.set_goal(g, {19.0, 5.0}, 0.5);
  // A mover crossing the robot's line 2 m ahead, arriving there as the robot would.
  const std::vector<control::MovingObstacle> movers{disc({3.1, 3.1}, {0.0, 0.9}, 0.4)};
  const auto p = params();
  const auto path = st.plan(g, {1.1, 5.1}, movers, p);
  ASSERT_TRUE(path.ok);
  EXPECT_TRUE(path.constrained);
  // Kept clear at every point (up to the half lattice diagonal between checked points).
  EXPECT_GE(least_spare(path, movers, p), -0.15);
  // And it still makes progress within the horizon.
  EXPECT_GT(path.points.back().x, 2.5);
}

TEST(SpaceTime, AMoverComingStraightOnIsStoodAsideFrom) {
  const Grid g = floor_grid();
  SpaceTimePlanner st({0.0, 0.0}, 0.2);
  st.set_goal(g, {19.0, 5.0}, 0.5);
  const std::vector<control::MovingObstacle> movers{disc({5.1, 5.1}, {-1.0, 0.0}, 0.4)};
  const auto p = params();
  const auto path = st.plan(g, {1.1, 5.1}, movers, p);
  ASSERT_TRUE(path.ok);
  EXPECT_GE(least_spare(path, movers, p), -0.15);
  double off = 0.0;
  for (const auto& q : path.points) off = std::max(off, std::abs(q.y - 5.1));
  EXPECT_GE(off, 0.8);  // out of the mover's way (0.4 + 0.25 + margin)
}

TEST(SpaceTime, NoWayWhenWalledInAndTheSameAnswerTwice) {
  Grid g = floor_grid();
  for (int y = 0; y < 50; ++y) g.set_blocked(20, y, true);  // a wall across the floor at x = 4 m
  SpaceTimePlanner st({0.0, 0.0}, 0.2);
  st.set_goal(g, {19.0, 5.0}, 0.5);
  EXPECT_TRUE(std::isinf(st.cost_to_go({5, 25})));
  EXPECT_FALSE(st.plan(g, {1.1, 5.1}, {}, params()).ok);
  EXPECT_FALSE(st.plan(g, {-5.0, 5.1}, {}, params()).ok);                                // off the map
  EXPECT_THROW(st.plan(Grid(10, 10), {1.1, 1.1}, {}, params()), std::invalid_argument);  // not set_goal's
  g.set_blocked(20, 25, false);
  st.set_goal(g, {19.0, 5.0}, 0.5);
  const std::vector<control::MovingObstacle> movers{disc({4.1, 3.0}, {0.0, 0.5})};
  const auto a = st.plan(g, {1.1, 5.1}, movers, params());
  const auto b = st.plan(g, {1.1, 5.1}, movers, params());
  ASSERT_TRUE(a.ok);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i].x, b.points[i].x);
    EXPECT_EQ(a.points[i].y, b.points[i].y);
  }
  // Through the one open cell of the wall, never through the wall.
  for (const auto& q : a.points) {
    const Cell c = cell_at(q, {0.0, 0.0}, 0.2);
    EXPECT_TRUE(g.passable(c) || (q.x == 1.1 && q.y == 5.1)) << q.x << ", " << q.y;
  }
}

TEST(SpaceTime, ASearchWithEveryWayClosedGivesUpWithinItsBudget) {
  const Grid g = floor_grid();
  SpaceTimePlanner st({0.0, 0.0}, 0.2);
  st.set_goal(g, {19.0, 5.0}, 0.5);
  // A ring of movers closing in on the robot: no state at the horizon is free.
  std::vector<control::MovingObstacle> ring;
  for (int i = 0; i < 12; ++i) {
    const double a = i * M_PI / 6.0;
    ring.push_back(
        disc({10.0 + 2.0 * std::cos(a), 5.0 + 2.0 * std::sin(a)}, {-0.4 * std::cos(a), -0.4 * std::sin(a)}));
  }
  auto p = params();
  p.max_expanded = 1000000;
  const auto all = st.plan(g, {10.0, 5.0}, ring, p);
  EXPECT_FALSE(all.ok);
  EXPECT_GT(all.expanded, 300u);  // it looked at every reachable state
  p.max_expanded = 100;
  const auto capped = st.plan(g, {10.0, 5.0}, ring, p);
  EXPECT_FALSE(capped.ok);
  EXPECT_EQ(capped.expanded, 101u);
}

TEST(SpaceTime, TheNavigatorRefusesALatticeTooLargeToSearch) {
  NavigatorParams n;
  n.spacetime = true;
  n.spacetime_horizon = 10.0;
  n.dwa.robot.v_max = 3.0;  // 27 m of reach at 0.2 m: more states than the bound
  EXPECT_THROW(n.validate(), std::invalid_argument);
  n.spacetime = false;  // off: its settings are not searched with
  EXPECT_NO_THROW(n.validate());
  n.spacetime = true;
  n.spacetime_horizon = 5.0;
  EXPECT_NO_THROW(n.validate());
  n.spacetime_lead = NAN;
  EXPECT_THROW(n.validate(), std::invalid_argument);
}

TEST(SpaceTime, BadParametersAreRefused) {
  const Grid g = floor_grid();
  SpaceTimePlanner st({0.0, 0.0}, 0.2);
  st.set_goal(g, {19.0, 5.0}, 0.5);
  auto p = params();
  p.horizon = NAN;
  EXPECT_THROW(st.plan(g, {1.1, 5.1}, {}, p), std::invalid_argument);
  p = params();
  p.horizon = 100.0;  // 450 lattice steps: too many states
  EXPECT_THROW(st.plan(g, {1.1, 5.1}, {}, p), std::invalid_argument);
  p = params();
  p.margin = -1.0;
  EXPECT_THROW(st.plan(g, {1.1, 5.1}, {}, p), std::invalid_argument);
}
