// The sensor the simulator owns and the tracks the navigator keeps of the movers it detects.
#include <gtest/gtest.h>

#include <cmath>

#include "gridnav/sim/episode.hpp"
#include "gridnav/sim/sensor.hpp"
#include "gridnav/sim/tracker.hpp"

namespace gridnav::sim {
namespace {

World walled_world() {
  // 20 x 10 cells of 1 m, a wall at x = 10 from y = 0 to 6.
  World w;
  w.truth = Grid{20, 10};
  for (int32_t y = 0; y <= 6; ++y) w.truth.set_blocked(10, y, true);
  w.known = Grid{20, 10};
  w.resolution = 1.0;
  return w;
}

Mover mover_at(Point2D a, Point2D b, double speed) {
  Mover m;
  m.waypoints = {a, b};
  m.speed = speed;
  m.radius = 0.3;
  return m;
}

TEST(Sensor, DetectsMoversInRangeAndInSightOnly) {
  World w = walled_world();
  w.movers = {mover_at({6, 3}, {6, 5}, 0.5),    // in range, in sight
              mover_at({13, 3}, {13, 5}, 0.5),  // in range, behind the wall
              mover_at({4, 9}, {3, 9}, 0.5)};   // out of range
  SensorParams p{5.0, true, 0.0, 0};
  Sensor s(w, p);
  const Observation o = s.observe({8.0, 3.0}, 0.0);
  ASSERT_EQ(o.movers.size(), 1U);
  EXPECT_DOUBLE_EQ(o.movers[0].position.x, 6.0);
  EXPECT_DOUBLE_EQ(o.movers[0].radius, 0.3);
  // Without line of sight the one behind the wall is seen too.
  p.line_of_sight = false;
  Sensor through(w, p);
  EXPECT_EQ(through.observe({8.0, 3.0}, 0.0).movers.size(), 2U);
}

TEST(Sensor, RevealsUnknownCellsOnce) {
  World w = walled_world();
  w.known = Grid{20, 10};  // the wall is unknown
  Sensor s(w, {3.0, true, 0.0, 0});
  const Observation first = s.observe({8.5, 3.5}, 0.0);
  EXPECT_FALSE(first.revealed.empty());
  for (const Cell& c : first.revealed) EXPECT_TRUE(w.truth.blocked(c));
  EXPECT_TRUE(s.observe({8.5, 3.5}, 0.1).revealed.empty());  // nothing new
}

TEST(Sensor, NoiseIsSeededAndCentred) {
  World w = walled_world();
  w.movers = {mover_at({5, 8}, {6, 8}, 0.1)};
  auto draws = [&](uint64_t seed) {
    Sensor s(w, {10.0, false, 0.1, seed});
    std::vector<double> xs;
    for (int k = 0; k < 2000; ++k) xs.push_back(s.observe({5, 5}, 0.0).movers.at(0).position.x);
    return xs;
  };
  const auto a = draws(3), b = draws(3), c = draws(4);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  double mean = 0.0, var = 0.0;
  for (const double x : a) mean += x / double(a.size());
  for (const double x : a) var += (x - mean) * (x - mean) / double(a.size());
  EXPECT_NEAR(mean, 5.0, 0.01);
  EXPECT_NEAR(std::sqrt(var), 0.1, 0.01);
}

TEST(SensorParams, RejectsNegativeNoiseAndNaN) {
  EXPECT_THROW((SensorParams{3.0, false, -0.1, 0}.validate()), std::invalid_argument);
  EXPECT_THROW((SensorParams{NAN, false, 0.0, 0}.validate()), std::invalid_argument);
}

TEST(MoverTracker, EstimatesConstantVelocity) {
  MoverTracker tracker;
  for (int k = 0; k < 10; ++k) {
    const double t = 0.1 * k;
    tracker.update({{{1.0 + 0.4 * t, 2.0 - 0.3 * t}, 0.3, false, {}}}, t);
  }
  ASSERT_EQ(tracker.tracks().size(), 1U);
  const Track& k = tracker.tracks()[0];
  EXPECT_NEAR(k.velocity.x, 0.4, 1e-9);
  EXPECT_NEAR(k.velocity.y, -0.3, 1e-9);
  // Predicted one second ahead.
  const control::MovingObstacle o = tracker.predicted(1.9)[0];
  EXPECT_NEAR(o.position.x, 1.0 + 0.4 * 1.9, 1e-9);
  EXPECT_GT(k.lane.size(), 1U);
}

TEST(MoverTracker, ConvergesUnderNoiseAndAfterATurn) {
  // A mover going back and forth at 0.5 m/s, seen with 5 cm noise: the estimate follows it.
  World w = walled_world();
  w.movers = {mover_at({2, 8}, {8, 8}, 0.5)};
  Sensor s(w, {20.0, false, 0.05, 1});
  MoverTracker tracker;  // the detections state their 5 cm: the gains for it, smoother and slower
  double worst_late = 0.0;
  for (int k = 0; k < 200; ++k) {  // 20 s: the turn at t = 12 s
    const double t = 0.1 * k;
    tracker.update(s.observe({5, 5}, t).movers, t);
    ASSERT_EQ(tracker.tracks().size(), 1U) << "t = " << t;
    const Point2D v = tracker.tracks()[0].velocity;
    if (t > 14.0) worst_late = std::max(worst_late, std::hypot(v.x + 0.5, v.y));
  }
  EXPECT_LT(worst_late, 0.2);  // 2 s after the turn, within 0.2 m/s of (-0.5, 0)
}

// A mover on x at 0.8 m/s from x = 0 that turns back at x = 2 (t = 2.5 s), detected every 0.1 s
// exactly; the tracker's velocity after the detections up to `until`.
Point2D velocity_after_turn(const TrackerParams& p, double until) {
  MoverTracker tracker(p);
  for (int k = 0; 0.1 * k <= until + 1e-9; ++k) {
    const double t = 0.1 * k, x = t <= 2.5 ? 0.8 * t : 2.0 - 0.8 * (t - 2.5);
    tracker.update({{{x, 1.0}, 0.3, false, {}}}, t);
  }
  return tracker.tracks().at(0).velocity;
}

TEST(MoverTracker, AManoeuvreRestartsTheVelocityFromTheLastTwoDetections) {
  // One detection after the turn the restarted track knows the new velocity; the filter alone
  // (maneuver_gate 0) has come only half way (to 0 m/s).
  const Point2D restarted = velocity_after_turn({}, 2.6);
  EXPECT_NEAR(restarted.x, -0.8, 1e-9);
  TrackerParams off;
  off.maneuver_gate = 0.0;
  EXPECT_GT(velocity_after_turn(off, 2.6).x, -0.4);
  // Without a turn, no restart: a constant velocity stays exact.
  EXPECT_NEAR(velocity_after_turn({}, 2.4).x, 0.8, 1e-9);
}

TEST(MoverTracker, ANoisySensorsScatterIsNoManoeuvre) {
  // 5 cm noise is more than the 3 cm gate: the track's running innovation keeps it from
  // restarting on every detection (a restart from two noisy detections is off by ~0.7 m/s).
  World w = walled_world();
  w.movers = {mover_at({2, 8}, {18, 8}, 0.5)};
  Sensor s(w, {20.0, false, 0.05, 3});
  MoverTracker tracker;
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {  // 20 s, one way (16 m at 0.5 m/s takes 32 s)
    const double t = 0.1 * k;
    tracker.update(s.observe({5, 5}, t).movers, t);
    const Point2D v = tracker.tracks().at(0).velocity;
    if (t > 5.0) worst = std::max(worst, std::hypot(v.x - 0.5, v.y));
  }
  EXPECT_LT(worst, 0.25);
}

TEST(SteadyStateGains, KalatasRelationAndItsLimits) {
  for (const double sigma : {0.01, 0.05, 0.2}) {
    const AlphaBeta g = steady_state_gains(sigma, 0.1, 0.1);
    const double lambda = 0.1 * 0.01 / sigma;
    EXPECT_NEAR(g.beta * g.beta / (1.0 - g.alpha), lambda * lambda,
                1e-12);  // lambda^2 = beta^2 / (1 - alpha)
    EXPECT_GT(g.alpha, 0.0);
    EXPECT_LT(g.beta, 4.0 - 2.0 * g.alpha);  // stable
  }
  // More noise: smaller gains; almost none: the two-point difference (alpha 1, beta 2).
  EXPECT_LT(steady_state_gains(0.2, 0.1, 0.1).alpha, steady_state_gains(0.01, 0.1, 0.1).alpha);
  const AlphaBeta exact = steady_state_gains(1e-9, 0.1, 0.1);
  EXPECT_NEAR(exact.alpha, 1.0, 1e-3);
  EXPECT_NEAR(exact.beta, 2.0, 1e-2);
}

TEST(MoverTracker, AssociatesNearestAndDropsStaleTracks) {
  TrackerParams p;
  p.lifetime = 0.5;
  MoverTracker tracker(p);
  tracker.update({{{0, 0}, 0.3, false, {}}, {{5, 0}, 0.3, false, {}}}, 0.0);
  tracker.update({{{5.1, 0}, 0.3, false, {}}, {{0.1, 0}, 0.3, false, {}}}, 0.1);
  ASSERT_EQ(tracker.tracks().size(), 2U);
  for (const Track& k : tracker.tracks()) EXPECT_NEAR(k.velocity.x, 1.0, 1e-9);  // not swapped
  // The second mover is hidden from now on: it coasts, then its track is dropped.
  for (int k = 2; k <= 5; ++k) tracker.update({{{0.1 * k, 0}, 0.3, false, {}}}, 0.1 * k);
  EXPECT_EQ(tracker.tracks().size(), 2U);
  for (int k = 6; k <= 8; ++k) tracker.update({{{0.1 * k, 0}, 0.3, false, {}}}, 0.1 * k);
  ASSERT_EQ(tracker.tracks().size(), 1U);
  EXPECT_EQ(tracker.tracks()[0].id, 0);
  // A detection beyond the gate starts a new track.
  tracker.update({{{5.0, 5.0}, 0.3, false, {}}}, 0.9);
  EXPECT_EQ(tracker.tracks().size(), 2U);
}

TEST(TrackerParams, RejectsUnstableGains) {
  TrackerParams p;
  p.beta = 3.0;  // >= 4 - 2 alpha for alpha 0.8
  EXPECT_THROW(p.validate(), std::invalid_argument);
  p = {};
  p.gate = 0.0;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

TEST(LaneGate, WaitsBeforeAMoversLaneAndCrossesWhenItIsClear) {
  // A disc crossing the robot's straight route at x = 6 m, back and forth over 7 m at 0.6 m/s,
  // seen from 8 m: with the gate the robot waits before the lane, outside it, until it has waited
  // lane_replan_time, then (a detour round the lane as far as it was seen) gets there without
  // contact.
  World w;
  w.truth = Grid{60, 40};
  w.known = Grid{60, 40};
  w.resolution = 0.2;
  Mover m;
  m.waypoints = {{6.0, 0.5}, {6.0, 7.5}};
  m.speed = 0.6;
  m.radius = 0.3;
  m.phase = 1.0;
  w.movers = {m};
  EpisodeSpec spec;
  spec.start = {1.0, 4.0, 0.0};
  spec.goal = {11.0, 4.0};
  spec.time_limit = 90.0;
  NavigatorParams p;
  p.sensor_range = 8.0;
  p.lane_gate = true;
  const EpisodeResult r = run_episode(w, spec, p);
  EXPECT_TRUE(r.success);
  EXPECT_FALSE(r.collision);
  bool held = false;
  for (const TraceStep& s : r.trace) {
    if (s.replanned && s.replan_reason == "mover_lane") break;  // the first wait only
    if (!s.holding) continue;
    held = true;
    EXPECT_LT(s.pose.x, 6.0 - 0.3 - 0.3) << "waiting inside the lane at t = " << s.t;
  }
  EXPECT_TRUE(held);
}

// Detections of a mover going back and forth between x = 0 and x = 4 at 0.5 m/s, every 0.1 s.
void detect_back_and_forth(MoverTracker& tracker, double until) {
  const Mover m = [] {
    Mover r;
    r.waypoints = {{0.0, 2.0}, {4.0, 2.0}};
    r.speed = 0.5;
    r.radius = 0.3;
    return r;
  }();
  for (int i = 0; double(i) * 0.1 <= until + 1e-9; ++i) {
    const double t = double(i) * 0.1;
    tracker.update({MoverDetection{m.position(t), 0.3, false, {0.3, 0.3}}}, t);
  }
}

TEST(Forecast, ConstantVelocityOnTheFirstPass) {
  MoverTracker tracker;
  detect_back_and_forth(tracker, 5.0);  // x = 2.5, heading +x: never been here this way before
  ASSERT_EQ(tracker.tracks().size(), 1U);
  EXPECT_TRUE(tracker.forecast(tracker.tracks()[0], 5.0, 0.1).empty());
  EXPECT_FALSE(tracker.predicted(5.0)[0].future);
}

TEST(Forecast, ReplaysTheTurnAtTheLaneEnd) {
  MoverTracker tracker;
  detect_back_and_forth(tracker, 21.0);  // one 16 s cycle and 5 s: x = 2.5, heading +x again
  ASSERT_EQ(tracker.tracks().size(), 1U);
  const Track& k = tracker.tracks()[0];
  EXPECT_NEAR(k.position.x, 2.5, 1e-6);
  const std::vector<Point2D> f = tracker.forecast(k, 21.0, 0.1);
  ASSERT_EQ(f.size(), 101U);  // forecast_time 10 s
  EXPECT_NEAR(f[0].x, 2.5, 1e-6);
  // It reaches x = 4 after 3 s and turns back: at 6 s it is at x = 2.5 again, heading -x.
  EXPECT_NEAR(f[30].x, 4.0, 0.05);
  EXPECT_NEAR(f[60].x, 2.5, 0.05);
  EXPECT_LT(f[61].x, f[60].x);
  // Constant velocity would put it at 5.5 (through the lane's end).
  const std::vector<control::MovingObstacle> p = tracker.predicted(21.0);
  ASSERT_TRUE(p[0].future);
  EXPECT_NEAR(p[0].centre_at(6.0).x, 2.5, 0.05);
  EXPECT_NEAR(control::gap(p[0], {2.5, 2.0}, 6.0, 0.3), -0.6, 0.06);
}

TEST(Forecast, OffWhenForecastTimeIsZero) {
  TrackerParams params;
  params.forecast_time = 0.0;
  MoverTracker tracker(params);
  detect_back_and_forth(tracker, 21.0);
  EXPECT_TRUE(tracker.forecast(tracker.tracks()[0], 21.0, 0.1).empty());
  EXPECT_TRUE(tracker.tracks()[0].history.empty());
}

TEST(Forecast, ADroppedTracksHistoryServesTheMoverSeenAgain) {
  TrackerParams params;
  MoverTracker tracker(params);
  detect_back_and_forth(tracker, 12.0);  // a full pass each way seen (heading -x at x = 2)
  // Out of sight for 5 s (the track is dropped), then seen again heading +x at x = 1.5 (t = 19).
  tracker.update({}, 17.0);
  EXPECT_TRUE(tracker.tracks().empty());
  for (int i = 0; i <= 10; ++i) {
    const double t = 18.0 + 0.1 * i;
    tracker.update({MoverDetection{{1.0 + 0.05 * i, 2.0}, 0.3, false, {0.3, 0.3}}}, t);
  }
  ASSERT_EQ(tracker.tracks().size(), 1U);
  const std::vector<Point2D> f = tracker.forecast(tracker.tracks()[0], 19.0, 0.1);
  ASSERT_FALSE(f.empty());
  EXPECT_NEAR(f[50].x, 4.0, 0.1);  // it turns at x = 4 as before
  EXPECT_LT(f[80].x, 3.0);
}

TEST(FollowDistance, NoFasterThanAMoverAheadOnTheLine) {
  // The robot at the origin heading +x, radius 0.3; a 0.5 m disc ahead moving away at 0.2 m/s.
  const auto mover = [](Point2D at, Point2D v) {
    control::MovingObstacle o = control::MovingObstacle::outline(0.5, false, {});
    o.position = at;
    o.velocity = v;
    return o;
  };
  const Pose2D pose{0.0, 0.0, 0.0};
  // Free distance 1.2 m of 2.5: (1.2 - 0.3) / (2.5 - 0.3) of its speed.
  EXPECT_NEAR(follow_speed_limit(pose, {mover({2.0, 0.0}, {0.2, 0.0})}, 0.3, 2.5), 0.2 * 0.9 / 2.2, 1e-12);
  // Beyond the distance, beside the line, behind the robot: no limit.
  EXPECT_TRUE(std::isinf(follow_speed_limit(pose, {mover({4.0, 0.0}, {0.2, 0.0})}, 0.3, 2.5)));
  EXPECT_TRUE(std::isinf(follow_speed_limit(pose, {mover({2.0, 1.1}, {0.2, 0.0})}, 0.3, 2.5)));
  EXPECT_TRUE(std::isinf(follow_speed_limit(pose, {mover({-2.0, 0.0}, {0.2, 0.0})}, 0.3, 2.5)));
  // Coming back, or standing: stop (the evasion may still back away).
  EXPECT_DOUBLE_EQ(follow_speed_limit(pose, {mover({2.0, 0.0}, {-0.2, 0.0})}, 0.3, 2.5), 0.0);
  // Off (0), and within 0.3 m: stop.
  EXPECT_TRUE(std::isinf(follow_speed_limit(pose, {mover({2.0, 0.0}, {0.2, 0.0})}, 0.3, 0.0)));
  EXPECT_DOUBLE_EQ(follow_speed_limit(pose, {mover({1.0, 0.0}, {0.2, 0.0})}, 0.3, 2.5), 0.0);
}

}  // namespace
}  // namespace gridnav::sim

namespace gridnav::sim {
namespace {

// The line of sight's definition: samples at k / n of the way (n = ceil(4 len / resolution)),
// each sample's cell by World::cell_at, blocked when a cell other than the target is.
bool sight_by_definition(const World& w, Point2D from, Point2D to, Cell target) {
  const double len = std::hypot(to.x - from.x, to.y - from.y);
  const int n = int(std::ceil(4.0 * len / w.resolution));
  for (int k = 1; k < n; ++k) {
    const double f = double(k) / n;
    const Cell on = w.cell_at({from.x + f * (to.x - from.x), from.y + f * (to.y - from.y)});
    if (!(on == target) && w.truth.in_bounds(on) && w.truth.blocked(on)) return false;
  }
  return true;
}

TEST(LineOfSight, SeesWhatItsDefinitionSeesOnRandomRays) {
  std::mt19937_64 rng(9);
  for (int trial = 0; trial < 30; ++trial) {
    World w;
    w.truth = Grid(40, 25);
    w.resolution = trial % 2 == 0 ? 0.15 : 1.0;
    w.origin = {-1.3 * (trial % 3), 0.7 * (trial % 4)};
    std::bernoulli_distribution b(0.1 + 0.02 * (trial % 5));
    for (int32_t y = 0; y < 25; ++y) {
      for (int32_t x = 0; x < 40; ++x) w.truth.set_blocked(x, y, b(rng));
    }
    std::uniform_real_distribution<double> ux(w.origin.x, w.origin.x + 40 * w.resolution),
        uy(w.origin.y, w.origin.y + 25 * w.resolution);
    std::uniform_int_distribution<int32_t> cx(0, 39), cy(0, 24);
    for (int k = 0; k < 400; ++k) {
      const Point2D from{ux(rng), uy(rng)};
      // To cell centres (as the sensor looks), and to points on cell edges and corners.
      const Cell t{cx(rng), cy(rng)};
      const Point2D centre = w.centre(t);
      const Point2D edge{w.origin.x + t.x * w.resolution, w.origin.y + (t.y + 0.5 * (k % 3)) * w.resolution};
      for (const Point2D to : {centre, edge}) {
        ASSERT_EQ(line_of_sight(w, from, to, t), sight_by_definition(w, from, to, t)) << trial << " " << k;
      }
      const Point2D grid_from{w.origin.x + (k % 40) * w.resolution, w.origin.y + (k % 25) * w.resolution};
      ASSERT_EQ(line_of_sight(w, grid_from, centre, t), sight_by_definition(w, grid_from, centre, t));
    }
  }
}

}  // namespace
}  // namespace gridnav::sim
