#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "gridnav/sim/dynamic_worlds.hpp"
#include "gridnav/sim/episode.hpp"
#include "gridnav/sim/world.hpp"

namespace gridnav::sim {
namespace {

World open_world(int32_t w, int32_t h, double res) {
  World world;
  world.truth = Grid{w, h};
  world.known = Grid{w, h};
  world.resolution = res;
  return world;
}

TEST(Mover, BackAndForthAndLoops) {
  Mover m;
  m.waypoints = {{0, 0}, {4, 0}};
  m.speed = 1.0;
  EXPECT_NEAR(m.position(1.0).x, 1.0, 1e-12);
  EXPECT_NEAR(m.position(5.0).x, 3.0, 1e-12);  // on the way back
  EXPECT_NEAR(m.velocity(5.0).x, -1.0, 1e-12);
  EXPECT_NEAR(m.position(8.0).x, 0.0, 1e-12);
  Mover loop;
  loop.waypoints = {{0, 0}, {2, 0}, {2, 2}};
  loop.loop = true;
  loop.speed = 1.0;
  EXPECT_NEAR(loop.position(3.0).y, 1.0, 1e-12);
  EXPECT_NEAR(loop.position(3.0).x, 2.0, 1e-12);
  Mover bad;
  bad.waypoints = {{1, 1}};
  EXPECT_THROW(bad.validate(), std::invalid_argument);
}

TEST(World, ExactGapToSquaresDiscsAndEdges) {
  World w = open_world(10, 10, 1.0);
  w.truth.set_blocked(5, 5, true);                                          // the square [5, 6] x [5, 6]
  EXPECT_NEAR(w.static_gap({3.0, 5.5}, 0.5, 10.0), 1.5, 1e-12);             // to the left face
  EXPECT_NEAR(w.static_gap({4.0, 4.0}, 0.0, 10.0), std::sqrt(2.0), 1e-12);  // to the corner
  w.cell_shape = CellShape::Disc;
  EXPECT_NEAR(w.static_gap({4.0, 4.0}, 0.0, 10.0), std::hypot(1.5, 1.5) - 0.5, 1e-12);
  EXPECT_NEAR(w.static_gap({0.2, 8.0}, 0.1, 10.0), 0.1, 1e-12);  // the map edge
  EXPECT_LT(w.static_gap({-1.0, 8.0}, 0.1, 10.0), 0.0);
  Mover m;
  m.waypoints = {{8, 2}, {8, 8}};
  m.speed = 1.0;
  m.radius = 0.5;
  w.movers.push_back(m);
  EXPECT_NEAR(w.gap({8.0, 4.5}, 0.5, 1.0, 10.0), 0.5, 1e-12);  // mover at (8, 3)
}

TEST(World, SensorRevealsInRangeAndBehindWalls) {
  World w = open_world(20, 5, 1.0);
  for (int32_t x = 10; x < 13; ++x) w.truth.set_blocked(x, 2, true);
  w.truth.set_blocked(14, 2, true);
  Grid belief = w.known;
  EXPECT_TRUE(sense_static(w, belief, {5.5, 2.5}, 3.0, false).empty());  // out of range
  auto seen = sense_static(w, belief, {8.5, 2.5}, 3.0, false);
  EXPECT_EQ(seen.size(), 2u);  // (10, 2) and (11, 2) within 3 m
  Grid los = w.known;
  seen = sense_static(w, los, {9.5, 2.5}, 6.0, true);
  for (const Cell c : seen) EXPECT_EQ(c, (Cell{10, 2}));  // the wall hides what is behind
  EXPECT_EQ(seen.size(), 1u);
}

// The U-trap of the DWA tests (DWA alone stays inside): the navigator plans round it.
World u_trap() {
  World w = open_world(40, 40, 0.5);
  for (int32_t x = 8; x <= 24; ++x) {
    w.truth.set_blocked(x, 12, true);
    w.truth.set_blocked(x, 27, true);
  }
  for (int32_t y = 12; y <= 27; ++y) w.truth.set_blocked(24, y, true);
  w.known = w.truth;
  return w;
}

TEST(Navigator, EscapesTheUTrap) {
  const World w = u_trap();
  NavigatorParams p;
  EpisodeSpec spec{{6.0, 10.0, 0.0}, {17.0, 10.0}, 200.0, 0.5, true};
  const EpisodeResult r = run_episode(w, spec, p);
  std::printf(
      "U-trap with the navigator: success %d in %.1f s, %.1f m, %d replans, least gap "
      "%.3f m, cycle %.0f us mean\n",
      r.success, r.time_s, r.path_length, r.replans, r.min_clearance, r.mean_cycle_us);
  EXPECT_TRUE(r.success);
  EXPECT_FALSE(r.collision);
  EXPECT_GT(r.min_clearance, 0.0);
}

TEST(Navigator, EscapesTheUTrapOnAnInterpolatedReference) {
  // The reference through the control polygon (the paper's interpolation): the same trap, left
  // as safely; the key read as the YAML and --navigator-set spell it.
  const World w = u_trap();
  NavigatorParams p;
  const auto& table = navigator_param_table();
  const auto row =
      std::find_if(table.begin(), table.end(), [](const auto& r) { return r.name == std::string("spline"); });
  ASSERT_NE(row, table.end());
  row->set_choice(p, "interpolate");
  EXPECT_EQ(p.spline, smooth::SplineKind::Interpolate);
  EXPECT_EQ(std::string(row->get_choice(p)), "interpolate");  // the text, not the pointer
  EXPECT_THROW(row->set_choice(p, "bezier"), std::invalid_argument);
  EpisodeSpec spec{{6.0, 10.0, 0.0}, {17.0, 10.0}, 200.0, 0.5, true};
  const EpisodeResult r = run_episode(w, spec, p);
  EXPECT_TRUE(r.success);
  EXPECT_FALSE(r.collision);
  EXPECT_GT(r.min_clearance, 0.0);
}

TEST(Episode, AnInterruptCheckStopsItBetweenCycles) {
  // Called before every control cycle; what it throws comes out of run_episode (Ctrl-C in the
  // Python module). The U-trap takes hundreds of cycles: stopped at the 10th.
  const World w = u_trap();
  EpisodeSpec spec{{6.0, 10.0, 0.0}, {17.0, 10.0}, 200.0, 0.5, true};
  int calls = 0;
  auto interrupt = [&calls] {
    if (++calls == 10) throw std::runtime_error("interrupted");
  };
  EXPECT_THROW(run_episode(w, spec, NavigatorParams{}, interrupt), std::runtime_error);
  EXPECT_EQ(calls, 10);
  calls = 0;
  const EpisodeResult r = run_episode(w, spec, NavigatorParams{}, [&calls] { ++calls; });
  EXPECT_EQ(size_t(calls), r.trace.size() + 1);  // and once more before the goal test ends it
}

TEST(Navigator, AGoalWalledInByUnknownCellsIsNoPathOnceSeen) {
  // A ring of unknown cells round the goal: once the sensor shows it, no path is left on the
  // known map (unknown cells count as free, so none in the world either). The episode ends
  // there as no_path; it used to run the full time limit and report a timeout.
  World w = open_world(40, 30, 0.5);
  for (int32_t x = 26; x <= 34; ++x) {
    for (const int32_t y : {10, 18}) w.truth.set_blocked(x, y, true);
  }
  for (int32_t y = 10; y <= 18; ++y) {
    for (const int32_t x : {26, 34}) w.truth.set_blocked(x, y, true);
  }
  EpisodeSpec spec{{2.0, 7.0, 0.0}, {15.0, 7.0}, 300.0, 0.5, true};
  const EpisodeResult r = run_episode(w, spec, NavigatorParams{});
  EXPECT_TRUE(r.no_path);
  EXPECT_FALSE(r.timeout);
  EXPECT_FALSE(r.collision);
  EXPECT_LT(r.time_s, 100.0);
  ASSERT_FALSE(r.plans.empty());
  EXPECT_FALSE(r.plans.back().found);
}

TEST(Navigator, ReplansAroundAnUnknownWall) {
  // A wall across the straight route, unknown at the start, with a gap at the top.
  World w = open_world(40, 30, 0.5);
  for (int32_t y = 0; y < 24; ++y) w.truth.set_blocked(20, y, true);
  NavigatorParams p;
  EpisodeSpec spec{{2.0, 5.0, 0.0}, {18.0, 5.0}, 200.0, 0.5, true};
  const EpisodeResult r = run_episode(w, spec, p);
  int blocked = 0;
  for (const TraceStep& s : r.trace) blocked += s.replan_reason == "blocked";
  std::printf("unknown wall: success %d in %.1f s, %d replans (%d for a blocked path)\n", r.success, r.time_s,
              r.replans, blocked);
  EXPECT_TRUE(r.success);
  EXPECT_FALSE(r.collision);
  EXPECT_GE(blocked, 1);
}

TEST(Navigator, AvoidsACrossingMover) {
  // A disc crossing the straight route at x = 10, at 26 different timings: every run arrives
  // without collision, and in several the mover comes close enough to force an avoidance.
  int encounters = 0;
  for (int phase = 0; phase < 26; ++phase) {
    World w = open_world(40, 30, 0.5);
    Mover m;
    m.waypoints = {{10.0, 1.0}, {10.0, 14.0}};
    m.speed = 0.4;
    m.radius = 0.4;
    m.phase = phase;
    w.movers.push_back(m);
    NavigatorParams p;
    EpisodeSpec spec{{2.0, 7.5, 0.0}, {18.0, 7.5}, 200.0, 0.5, true};
    const EpisodeResult r = run_episode(w, spec, p);
    double closest = 1e300;
    for (const TraceStep& t : r.trace) {
      closest = std::min(closest, std::hypot(t.pose.x - t.movers[0].x, t.pose.y - t.movers[0].y) - m.radius -
                                      p.dwa.robot.radius);
    }
    encounters += closest < 1.5;
    EXPECT_TRUE(r.success) << "phase " << phase;
    EXPECT_FALSE(r.collision) << "phase " << phase;
  }
  std::printf("crossing mover: 26 timings, %d close encounters (< 1.5 m), no collision\n", encounters);
  EXPECT_GE(encounters, 5);
}

TEST(Navigator, PlansThroughAPassageOnlyTheBodyFits) {
  // A wall with a gap of 6 free cells (0.6 m) for a robot of radius 0.25 m on 0.1 m cells: the
  // default inflation (0.30 m = 3 cells) closes it, the body alone (2.5 cells) does not.
  World w = open_world(40, 30, 0.1);
  for (int32_t x = 0; x < 40; ++x) {
    if (x < 17 || x > 22) w.truth.set_blocked(x, 15, true);
  }
  w.known = w.truth;
  NavigatorParams p;
  p.dwa.robot.radius = 0.25;
  Navigator with(w, p);
  EXPECT_TRUE(with.start({2.0, 0.5, 0.0}, {2.0, 2.5}));
  for (const Cell& c : with.jump_points()) EXPECT_FALSE(w.truth.blocked(c));
  p.tight_fallback = false;
  Navigator without(w, p);
  EXPECT_FALSE(without.start({2.0, 0.5, 0.0}, {2.0, 2.5}));
  EXPECT_FALSE(without.has_path());
}

TEST(World, APolygonsGapIsItsCorners) {
  // One blocked square cell of 1 m at (5, 5)-(6, 6); a 1 x 0.5 m robot at (3.5, 5.5).
  World w = open_world(10, 10, 1.0);
  w.truth.set_blocked(5, 5, true);
  w.cell_shape = CellShape::Square;
  const Footprint f = Footprint::polygon({{0.5, 0.25}, {-0.5, 0.25}, {-0.5, -0.25}, {0.5, -0.25}});
  EXPECT_NEAR(w.static_gap(Pose2D{3.5, 5.5, 0.0}, f, 10.0), 1.0, 1e-12);        // nose 1 m from the cell
  EXPECT_NEAR(w.static_gap(Pose2D{3.5, 5.5, M_PI / 2}, f, 10.0), 1.25, 1e-12);  // side on: 1.25 m
  EXPECT_NEAR(w.static_gap(Pose2D{0.6, 5.5, M_PI / 2}, f, 10.0), 0.35, 1e-12);  // the map edge, side on
  EXPECT_LE(w.static_gap(Pose2D{0.4, 5.5, 0.0}, f, 10.0), 0.0);                 // its tail off the map
  // A disc outline is the disc geometry exactly.
  EXPECT_EQ(w.static_gap(Pose2D{3.5, 5.5, 1.0}, Footprint::disc(0.3), 10.0),
            w.static_gap({3.5, 5.5}, 0.3, 10.0));
  // A mover box 0.2 m ahead of the nose.
  Mover m;
  m.waypoints = {{4.45, 5.5}, {4.45, 9.0}};
  m.speed = 1.0;
  m.box = true;
  m.half_extent = {0.25, 0.25};
  EXPECT_NEAR(mover_gap(m, Pose2D{3.5, 5.5, 0.0}, f, 0.0), 0.2, 1e-12);
}

TEST(Episode, APolygonRobotDrivesACorridorItsCircumscribedDiscCannot) {
  // A corridor 0.6 m wide (0.1 m cells, square) for a 0.8 x 0.3 m robot (circumscribed 0.43 m):
  // planned with its inscribed radius, driven and checked with its polygon.
  World w = open_world(100, 12, 0.1);
  for (int32_t x = 0; x < 100; ++x) {
    for (int32_t y : {0, 1, 2, 9, 10, 11}) w.truth.set_blocked(x, y, true);
  }
  w.known = w.truth;
  NavigatorParams p;
  p.dwa = control::DwaParams::improved();
  p.dwa.robot.footprint = {{0.4, 0.15}, {-0.4, 0.15}, {-0.4, -0.15}, {0.4, -0.15}};
  p.dwa.robot.accel = 1.0;
  p.dwa.robot.omega_max = 1.5;
  p.dwa.robot.alpha = 3.0;
  p.dwa.predict_time = 2.0;
  p.dwa.v_res = 0.05;  // the suites' sampling
  p.dwa.omega_res = 0.1;
  const EpisodeResult r = run_episode(w, {{1.0, 0.6, 0.0}, {9.0, 0.6}, 60.0, 0.05, false}, p);
  EXPECT_TRUE(r.success);
  EXPECT_FALSE(r.collision);
  EXPECT_GT(r.min_clearance, 0.0);
  std::printf("polygon robot in a 0.6 m corridor: success %d in %.1f s, least gap %.3f m\n", int(r.success),
              r.time_s, r.min_clearance);
  // The start refused for a polygon that does not fit, naming the outline.
  try {
    run_episode(w, {{1.0, 0.6, M_PI / 2}, {9.0, 0.6}, 60.0, 0.05, false}, p);
    ADD_FAILURE() << "a start across the corridor was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("polygon of 4 vertices"), std::string::npos) << e.what();
  }
}

TEST(Navigator, AStartInTheInflationIsNoDeviation) {
  // A robot 0.75 m from a wall with a 2 m planning inflation: the path starts at the nearest free
  // cell, more than `deviation` (1 m) away. That is no deviation: standing there, the robot does
  // not plan again every cycle (it used to, in vain); driven off the path, it does.
  World w = open_world(40, 30, 0.5);
  for (int32_t y = 0; y < 30; ++y) {
    for (int32_t x = 0; x < 4; ++x) w.truth.set_blocked(x, y, true);
  }
  w.known = w.truth;
  NavigatorParams p;
  p.inflation = 2.0;
  Navigator nav(w, p);
  const Pose2D here{2.75, 7.5, 0.0};
  ASSERT_TRUE(nav.start(here, {15.0, 7.5}));
  const Pose2D first = nav.reference().front().pose;
  ASSERT_GT(std::hypot(first.x - here.x, first.y - here.y), p.deviation);
  for (int k = 1; k <= 20; ++k) nav.step(Observation{0.1 * k, {}, {}}, here, {0.0, 0.0});
  EXPECT_EQ(nav.replans(), 0);
  const NavigatorStep off = nav.step(Observation{2.1, {}, {}}, {first.x, first.y + 6.0, 0.0}, {0.0, 0.0});
  EXPECT_TRUE(off.replanned);
  EXPECT_EQ(off.replan_reason, ReplanReason::Deviation);
}

TEST(Navigator, NeverFasterThanItCanStopWithinTheSensorRange) {
  World w = open_world(40, 30, 0.5);
  NavigatorParams p;
  p.sensor_range = 1.5;         // v <= sqrt(2 * 0.2 * (1.5 - 0.3 - 0.5)) = 0.529 m/s
  p.adaptive_lookahead = true;  // else the 1.5 m sub-goal alone holds it to about 0.5 m/s
  const EpisodeResult r = run_episode(w, {{2.0, 7.5, 0.0}, {18.0, 7.5}, 200.0, 0.5, true}, p);
  EXPECT_TRUE(r.success);
  double fastest = 0.0;
  for (const TraceStep& s : r.trace) fastest = std::max(fastest, s.command.v);
  EXPECT_LE(fastest, std::sqrt(2.0 * 0.2 * 0.7) + 1e-9);
  EXPECT_GT(fastest, 0.45);
  p.sensing_speed_limit = false;
  const EpisodeResult free = run_episode(w, {{2.0, 7.5, 0.0}, {18.0, 7.5}, 200.0, 0.5, true}, p);
  double fastest_free = 0.0;
  for (const TraceStep& s : free.trace) fastest_free = std::max(fastest_free, s.command.v);
  EXPECT_GT(fastest_free, 0.6);
}

TEST(Episode, SameWorldSameTrace) {
  const World w = u_trap();
  NavigatorParams p;
  EpisodeSpec spec{{6.0, 10.0, 0.0}, {17.0, 10.0}, 60.0, 0.5, true};
  const EpisodeResult a = run_episode(w, spec, p);
  const EpisodeResult b = run_episode(w, spec, p);
  ASSERT_EQ(a.trace.size(), b.trace.size());
  for (size_t i = 0; i < a.trace.size(); ++i) {
    ASSERT_EQ(a.trace[i].pose.x, b.trace[i].pose.x);
    ASSERT_EQ(a.trace[i].pose.y, b.trace[i].pose.y);
    ASSERT_EQ(a.trace[i].command.omega, b.trace[i].command.omega);
  }
}

TEST(DynamicWorlds, SameSeedSameWorldAndMoversKeepClearOfStartAndGoal) {
  for (const DynamicLevel& level : dynamic_levels()) {
    for (uint64_t seed = 0; seed < 40; ++seed) {
      const DynamicCase a = make_dynamic_case(level, seed), b = make_dynamic_case(level, seed);
      ASSERT_EQ(int(a.world.movers.size()), level.movers);
      a.world.validate();
      for (size_t k = 0; k < a.world.movers.size(); ++k) {
        const Mover& m = a.world.movers[k];
        ASSERT_EQ(m.waypoints.size(), b.world.movers[k].waypoints.size());
        for (size_t i = 0; i < m.waypoints.size(); ++i) {
          ASSERT_EQ(m.waypoints[i].x, b.world.movers[k].waypoints[i].x);
          ASSERT_EQ(m.waypoints[i].y, b.world.movers[k].waypoints[i].y);
        }
        ASSERT_EQ(m.speed, b.world.movers[k].speed);
        EXPECT_GE(m.speed, level.speed_min);
        EXPECT_LE(m.speed, level.speed_max);
        // Sampled along its whole route, the mover never comes within 1.5 m (centre) of the
        // start or the goal, and its body stays on the floor.
        for (double t = 0.0; t < 200.0; t += 0.05) {
          const Point2D p = m.position(t);
          EXPECT_GE(std::hypot(p.x - a.spec.start.x, p.y - a.spec.start.y), 1.5 - 1e-9);
          EXPECT_GE(std::hypot(p.x - a.spec.goal.x, p.y - a.spec.goal.y), 1.5 - 1e-9);
          EXPECT_GT(p.y, 0.4);
          EXPECT_LT(p.y, 9.6);
        }
      }
    }
    // Different seeds, different worlds.
    EXPECT_NE(make_dynamic_case(level, 1).world.movers[0].waypoints[0].x,
              make_dynamic_case(level, 2).world.movers[0].waypoints[0].x);
  }
}

}  // namespace
}  // namespace gridnav::sim
