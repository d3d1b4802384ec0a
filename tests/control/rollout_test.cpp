// The dynamic window, one rollout with its verdict, and the safety mechanisms among movers.
#include "gridnav/control/rollout.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <random>

#include "gridnav/control/dwa.hpp"
#include "gridnav/control/dynamic_window.hpp"

namespace gridnav::control {
namespace {

struct Open {
  Grid grid{40, 40};
  ClearanceMap map{grid, 0.5, {-10.0, -10.0}};
};

TEST(DynamicWindow, SamplesTheIntersection) {
  DwaParams p;  // a 0.2, alpha 50 deg/s^2, dt 0.1, v_res 0.01, omega_res 1 deg/s
  const VelocityWindow w = dynamic_window(p, {0.5, 0.0}, 10.0, 0.0);
  EXPECT_NEAR(w.v_lo, 0.48, 1e-12);
  EXPECT_NEAR(w.v_hi, 0.52, 1e-12);
  EXPECT_EQ(w.nv, 5);
  EXPECT_NEAR(w.sample(0).v, 0.48, 1e-12);
  EXPECT_NEAR(w.sample(w.size() - 1).v, 0.52, 1e-9);
  // A speed limit below the current speed: the nearest edge.
  const VelocityWindow slow = dynamic_window(p, {0.5, 0.0}, 0.2, 0.0);
  EXPECT_DOUBLE_EQ(slow.v_hi, 0.2);
  EXPECT_DOUBLE_EQ(slow.v_lo, 0.2);
  // The evasive window reaches further back.
  EXPECT_NEAR(dynamic_window(p, {0.0, 0.0}, 1.0, -0.5).v_lo, -0.02, 1e-12);
}

TEST(Rollout, VerdictsNameTheObstacle) {
  RolloutSetup s;
  s.start = {0, 0, 0};
  s.steps = 30;
  s.start_gap = s.start_static = 5.0;
  auto wall_at_2 = [](Point2D p) { return 2.0 - p.x - 0.3; };  // a wall at x = 2
  Rollout r = roll_out(s, {1.0, 0.0}, wall_at_2);
  EXPECT_EQ(r.verdict, RolloutVerdict::CollisionStatic);
  const std::vector<MovingObstacle> movers{{{1.5, 0.0}, {0.0, 0.0}, 0.2}};
  s.movers = &movers;
  auto open = [](Point2D) { return 5.0; };
  r = roll_out(s, {1.0, 0.0}, open);
  EXPECT_EQ(r.verdict, RolloutVerdict::CollisionMover);
  EXPECT_NEAR(r.mover_contact, 1.0, 0.1 + 1e-9);  // 1.5 - 0.2 - 0.3 = 1 m at 1 m/s, to a step
  EXPECT_STREQ(to_string(r.verdict), "collision_mover");
}

TEST(Rollout, AStopInAMoversWayIsNoRefuge) {
  // A mover 3 m to the left coming at 0.5 m/s across the robot's line; the robot stands.
  RolloutSetup s;
  s.start = {0, 0, 0};
  s.steps = 20;  // 2 s
  s.start_gap = s.start_static = 2.0;
  const std::vector<MovingObstacle> movers{{{0.0, 3.0}, {0.0, -0.5}, 0.3}};
  s.movers = &movers;
  s.stand_steps = 40;  // 4 s more
  s.brake = 1.0;
  s.mover_speed = 0.5;
  auto open = [](Point2D) { return 5.0; };
  const Rollout stand = roll_out(s, {0.0, 0.0}, open);
  EXPECT_EQ(stand.verdict, RolloutVerdict::Admissible);  // not within the 2 s horizon
  EXPECT_NEAR(stand.mover_contact, 4.8, 0.11);           // (3 - 0.6) / 0.5 s, after stopping
  // Driving on at 1 m/s the robot is long past the mover's line: no contact.
  const Rollout go = roll_out(s, {1.0, 0.0}, open);
  EXPECT_FALSE(std::isfinite(go.mover_contact));
}

// A mover on the robot's line closing at 0.1 m/s, the robot facing across it, starting with the
// free distance start_gap; standing and driving aside at 0.15 m/s for 3 s, then the stand (3 s).
std::pair<Rollout, Rollout> stand_and_aside(double start_gap) {
  RolloutSetup s;
  s.start = {0, 0, M_PI / 2};
  s.steps = 30;
  s.stand_steps = 30;
  s.start_gap = s.start_static = start_gap;
  static const std::vector<MovingObstacle> movers{{{1.6, 0.0}, {-0.1, 0.0}, 0.3}};
  s.movers = &movers;
  s.mover_speed = 0.1;
  auto open = [](Point2D) { return 10.0; };
  return {roll_out(s, {0.0, 0.0}, open), roll_out(s, {0.15, 0.0}, open)};
}

TEST(Rollout, LeastEscapeFavoursLeavingAMoversLine) {
  // Standing, the mover does not arrive within the horizon and the stand (6 s), but it passes
  // 0.4 m away; driving off its line leaves more.
  const auto [stand, aside] = stand_and_aside(1.0);
  EXPECT_EQ(stand.verdict, RolloutVerdict::Admissible);
  EXPECT_EQ(aside.verdict, RolloutVerdict::Admissible);
  EXPECT_FALSE(std::isfinite(stand.mover_contact));
  EXPECT_FALSE(std::isfinite(aside.mover_contact));
  EXPECT_NEAR(stand.least_escape, 1.0 - 6.0 * 0.1, 1e-9);
  EXPECT_GT(aside.least_escape, stand.least_escape + 0.3);
}

TEST(Rollout, AMoverContactKeepsHowNarrowlyItMet) {
  // The evasion's tie-break between rollouts that meet a mover at the same time: one that
  // collided must not look like an open escape (+inf).
  RolloutSetup s;
  s.start = {0, 0, 0};
  s.steps = 30;
  s.start_gap = s.start_static = 1.0;
  const std::vector<MovingObstacle> movers{{{1.5, 0.0}, {-1.0, 0.0}, 0.3}};
  s.movers = &movers;
  s.mover_speed = 1.0;
  auto open = [](Point2D) { return 5.0; };
  const Rollout r = roll_out(s, {1.0, 0.0}, open);
  EXPECT_EQ(r.verdict, RolloutVerdict::CollisionMover);
  EXPECT_TRUE(std::isfinite(r.least_escape));
  EXPECT_LT(r.least_escape, 0.5);
}

TEST(Rollout, LeastEscapeIsNotCappedByAWallAtTheStart) {
  // The robot starting 0.1 m from a wall (the start's gap): the wall is every rollout's, so the
  // escape from the mover still tells standing from driving aside.
  const auto [stand, aside] = stand_and_aside(0.1);
  EXPECT_NEAR(stand.least_escape, 1.0 - 6.0 * 0.1, 1e-9);
  EXPECT_GT(aside.least_escape, stand.least_escape + 0.3);
}

TEST(Dwa, SafeStopAndEvasion) {
  Open o;
  DwaParams p = DwaParams::improved();
  p.predict_time = 2.0;
  p.v_res = 0.05;
  p.omega_res = 0.05;
  p.robot.accel = 1.0;
  // A disc mover 2 m ahead coming straight at the robot at 1 m/s: every rollout meets it.
  const std::vector<MovingObstacle> movers{{{2.0, 0.0}, {-1.0, 0.0}, 0.3}};
  DwaPlanner dwa(o.map, p);
  DwaResult r = dwa.plan({{0, 0, 0}, {0.2, 0.0}, {5, 0}, {5, 0}, movers});
  EXPECT_EQ(r.admissible_count, 0);
  EXPECT_EQ(r.status, DwaResult::Status::Evasive);
  int mover_verdicts = 0;
  for (const RolloutVerdict v : r.verdict) {
    mover_verdicts += v == RolloutVerdict::CollisionMover || v == RolloutVerdict::MoverAfterStop;
  }
  EXPECT_EQ(mover_verdicts, int(r.verdict.size()));
  // It turns away (the latest contact) as hard as the window allows.
  EXPECT_NEAR(std::abs(r.command.omega), p.robot.alpha * p.dt, 1e-9);
  // Without evasion: brake.
  p.evasion = false;
  DwaPlanner braking(o.map, p);
  r = braking.plan({{0, 0, 0}, {0.2, 0.0}, {5, 0}, {5, 0}, movers});
  EXPECT_EQ(r.status, DwaResult::Status::NoAdmissible);
  EXPECT_NEAR(r.command.v, 0.1, 1e-12);
  // safe_stop off: stopping in front of the mover counts as admissible again only beyond the horizon.
  p.safe_stop = false;
  p.evasion = true;
  const std::vector<MovingObstacle> far{{{4.5, 0.0}, {-1.0, 0.0}, 0.3}};  // contact after 3.9 s standing
  DwaPlanner lenient(o.map, p);
  EXPECT_GT(lenient.plan({{0, 0, 0}, {0.0, 0.0}, {5, 0}, {5, 0}, far}).admissible_count, 0);
  p.safe_stop = true;
  DwaPlanner strict(o.map, p);
  const DwaResult s = strict.plan({{0, 0, 0}, {0.0, 0.0}, {5, 0}, {5, 0}, far});
  for (size_t i = 0; i < s.samples.size(); ++i) {
    if (std::abs(s.samples[i].v) < 1e-9 && std::abs(s.samples[i].omega) < 1e-9) {
      EXPECT_EQ(s.verdict[i], RolloutVerdict::MoverAfterStop);
    }
  }
}

TEST(Rollout, TheCycleTableOfCentresChangesNothing) {
  // Movers on a constant velocity, along a forecast that runs out, and a box: the rollouts with
  // the centres tabulated once a cycle equal those computing them per step, bit for bit.
  auto future =
      std::make_shared<const std::vector<Point2D>>(std::vector<Point2D>{{2, 1}, {2.1, 0.9}, {2.2, 0.7}});
  MovingObstacle box{{1.5, -1.0}, {0.0, 0.4}, 0.3, true, {0.3, 0.2}};
  MovingObstacle along{{2, 1}, {0.3, -0.5}, 0.25};
  along.future = future;
  const std::vector<MovingObstacle> movers{{{3.0, 0.5}, {-0.6, 0.0}, 0.3}, box, along};
  RolloutSetup plain;
  plain.start = {0, 0, 0.2};
  plain.steps = 20;
  plain.stand_steps = 25;
  plain.brake = 1.0;
  plain.start_gap = plain.start_static = 1.0;
  plain.mover_speed = 0.6;
  plain.movers = &movers;
  plain.frozen_movers = true;
  RolloutSetup tabled = plain;
  std::vector<Point2D> centres;
  tabulate_centres(tabled, plain.steps + plain.stand_steps, centres);
  ASSERT_EQ(centres.size(), size_t(46 * 3));
  auto open = [](Point2D) { return 5.0; };
  for (const Twist2D u : {Twist2D{0.0, 0.0}, Twist2D{0.5, 0.3}, Twist2D{1.0, -0.4}, Twist2D{-0.2, 0.0}}) {
    const Rollout a = roll_out(plain, u, open), b = roll_out(tabled, u, open);
    EXPECT_EQ(a.verdict, b.verdict);
    EXPECT_EQ(a.mover_contact, b.mover_contact);
    EXPECT_EQ(a.least_gap, b.least_gap);
    EXPECT_EQ(a.least_frozen, b.least_frozen);
    EXPECT_EQ(a.least_escape, b.least_escape);
  }
  for (int k = 0; k <= 45; ++k) {
    EXPECT_EQ(movers_gap_step(tabled, 1.0, 0.2, 0.0, k), movers_gap(plain, 1.0, 0.2, 0.0, k * plain.dt));
  }
  // Past the table: computed when asked.
  EXPECT_EQ(movers_gap_step(tabled, 1.0, 0.2, 0.0, 60), movers_gap(plain, 1.0, 0.2, 0.0, 60 * plain.dt));
}

TEST(Rollout, CullingTheFarMoversChangesNoDecision) {
  // Random movers about the robot, some far: the rollouts measuring only those cull_movers keeps
  // reach the same verdicts and contact times; their gaps are the same wherever they are below
  // what the cull promises exact, and never smaller. So do those that skip the drive on after a
  // stop that meets no mover.
  std::mt19937_64 rng(7);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  int contacts = 0, culled = 0;
  for (int world = 0; world < 40; ++world) {
    std::vector<MovingObstacle> movers;
    for (int m = 0; m < 12; ++m) {
      MovingObstacle o{{uniform(-7, 7), uniform(-7, 7)}, {uniform(-1, 1), uniform(-1, 1)}, uniform(0.2, 0.4)};
      if (m % 4 == 0) o = {o.position, o.velocity, 0.3, true, {uniform(0.2, 0.4), uniform(0.2, 0.4)}};
      movers.push_back(o);
    }
    RolloutSetup full;
    full.start = {0, 0, uniform(-3, 3)};
    full.steps = 30;
    full.stand_steps = 30;
    full.brake = 0.5;
    full.movers = &movers;
    full.frozen_movers = true;
    full.mover_speed = std::sqrt(2.0);
    std::vector<Point2D> centres;
    tabulate_centres(full, full.steps + full.stand_steps, centres);
    full.start_gap = full.start_static = std::min(3.0, movers_gap(full, 0, 0, 0, 0));
    RolloutSetup near = full;
    NearbyMovers lists;
    constexpr double kExact = 1.0, kAfter = 0.4;
    cull_movers(near, 1.0, kExact, kAfter, lists);
    ASSERT_EQ(lists.begin.size(), size_t(62));
    culled += int(movers.size() * 61 - lists.ids.size());
    const double travel = (1.0 + full.mover_speed) * full.dt;
    auto walls = [](Point2D p) { return 3.0 - 0.5 * std::abs(p.y + 0.3 * p.x); };
    for (const double v : {-0.2, 0.0, 0.3, 0.6, 1.0}) {
      for (const double w : {-0.5, 0.0, 0.5}) {
        const Rollout a = roll_out(full, {v, w}, walls), b = roll_out(near, {v, w}, walls);
        EXPECT_EQ(a.verdict, b.verdict);
        EXPECT_EQ(a.mover_contact, b.mover_contact);
        contacts += std::isfinite(a.mover_contact);
        EXPECT_GE(b.least_gap, a.least_gap);
        if (a.least_gap < kExact - travel) {
          EXPECT_EQ(a.least_gap, b.least_gap);
        }
        EXPECT_GE(b.least_frozen, a.least_frozen);
        if (a.least_frozen < kExact) {
          EXPECT_EQ(a.least_frozen, b.least_frozen);
        }
        EXPECT_GE(b.least_escape, a.least_escape);
        if (a.least_escape < kAfter) {
          EXPECT_EQ(a.least_escape, b.least_escape);
        }
        // Without the escape's gaps (the window of DwaPlanner::plan): the same decisions still.
        RolloutSetup contact_only = near;
        contact_only.escape_gaps = false;
        const Rollout c = roll_out(contact_only, {v, w}, walls);
        EXPECT_EQ(a.verdict, c.verdict);
        EXPECT_EQ(a.mover_contact, c.mover_contact);
        EXPECT_EQ(b.least_gap, c.least_gap);
        EXPECT_EQ(b.least_frozen, c.least_frozen);
      }
    }
  }
  EXPECT_GT(contacts, 50);   // the movers meet many rollouts,
  EXPECT_GT(culled, 10000);  // and many are culled
}

}  // namespace
}  // namespace gridnav::control
