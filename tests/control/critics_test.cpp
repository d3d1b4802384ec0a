// Each critic alone, on rollouts built by hand: what it scores, its weight and its basis.
#include "gridnav/control/critics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gridnav/control/dwa.hpp"

namespace gridnav::control {
namespace {

struct Case {
  DwaParams params = DwaParams::improved();
  DwaInput input{{0, 0, 0}, {0.5, 0}, {10, 0}, {2, 2}, {}};
  std::vector<Rollout> rollouts;
  std::vector<uint8_t> admissible;
  CriticContext context(double d_near = 1.0) const {
    return {params, input, rollouts, admissible, d_near, 1.0, 0.5, 6.0};
  }
  void add(Twist2D u, Pose2D end, double least, double contact = std::numeric_limits<double>::infinity(),
           bool ok = true) {
    Rollout r;
    r.command = u;
    r.end = end;
    r.least_gap = least;
    r.mover_contact = contact;
    rollouts.push_back(r);
    admissible.push_back(ok);
  }
  std::vector<double> score(const Critic& c, double d_near = 1.0) const {
    std::vector<double> raw(rollouts.size(), 0.0);
    c.score(context(d_near), raw);
    return raw;
  }
};

TEST(Critics, HeadingAimsAtTheSubgoalOrTheGoal) {
  Case k;
  k.add({0.5, 0}, {1, 0, std::numbers::pi / 4}, 1.0);  // facing (2, 2) from (1, 0)? atan2(2, 1)
  k.add({0.5, 0}, {1, 0, 0.0}, 1.0);
  k.add({0.5, 0}, {1, 0, 0.0}, 1.0, std::numeric_limits<double>::infinity(), false);
  HeadingCritic h;
  auto raw = k.score(h);
  const double to_sub = std::atan2(2.0, 1.0);
  EXPECT_NEAR(raw[0], std::numbers::pi - std::abs(to_sub - std::numbers::pi / 4), 1e-12);
  EXPECT_NEAR(raw[1], std::numbers::pi - to_sub, 1e-12);
  EXPECT_EQ(raw[2], 0.0);            // inadmissible: left at 0
  k.params.subgoal_heading = false;  // classic-goal: the goal (10, 0) straight ahead
  raw = k.score(h);
  EXPECT_NEAR(raw[1], std::numbers::pi, 1e-12);
  EXPECT_DOUBLE_EQ(h.weight(k.context()), k.params.heading_weight);
  EXPECT_EQ(h.basis(), nullptr);
}

TEST(Critics, ARolloutThroughTheGoalHasArrived) {
  // The goal 1.5 m ahead: at 1 m/s the rollout ends 1.5 m past it, facing away from it.
  Case k;
  k.input.goal = k.input.subgoal = {1.5, 0.0};
  k.add({1.0, 0.0}, {3.0, 0.0, 0.0}, 1.0);                            // through the goal
  k.add({0.3, 0.0}, {0.9, 0.0, 0.0}, 1.0);                            // short of it, facing it
  k.add({1.0, 1.0}, {std::sin(3.0), 1.0 - std::cos(3.0), 3.0}, 1.0);  // a circle of 1 m: misses it
  HeadingCritic h;
  const auto before = k.score(h);  // the goal tolerance not known: the end's heading alone
  EXPECT_NEAR(before[0], 0.0, 1e-12);
  EXPECT_NEAR(before[1], std::numbers::pi, 1e-12);
  k.input.goal_tolerance = 0.5;
  const auto after = k.score(h);
  EXPECT_NEAR(after[0], std::numbers::pi, 1e-12);
  EXPECT_NEAR(after[1], std::numbers::pi, 1e-12);
  EXPECT_NEAR(after[2], before[2], 1e-12);  // nearest at (1, 1): 1.1 m from the goal
  k.params.goal_arrival = false;
  EXPECT_NEAR(k.score(h)[0], 0.0, 1e-12);
  // Passing 0.4 m off is within the tolerance but not within half of it: no arrival (a robot
  // choosing such grazing rollouts cycle after cycle drifted out and orbited the goal).
  k.params.goal_arrival = true;
  k.input.goal = k.input.subgoal = {1.5, 0.4};
  EXPECT_LT(k.score(h)[0], 0.5);
}

TEST(Critics, ClearanceIsCappedAndPenaltyCountsBelowDsafe) {
  Case k;
  k.add({0.5, 0}, {}, 0.2);
  k.add({0.5, 0}, {}, 3.0);
  ClearanceCritic c;
  auto raw = k.score(c);
  EXPECT_DOUBLE_EQ(raw[0], 0.2);
  EXPECT_DOUBLE_EQ(raw[1], 1.0);  // the context's cap
  SafetyPenaltyCritic p;
  raw = k.score(p);
  EXPECT_NEAR(raw[0], 1.2 * (0.5 - 0.2), 1e-12);
  EXPECT_DOUBLE_EQ(raw[1], 0.0);
  EXPECT_LT(p.weight(k.context()), 0.0);  // a cost
  EXPECT_STREQ(p.basis(), "clearance");
}

// With a costmap the static part follows nav2's inflation cost of the rollout's nearest approach
// (least_static + centre_offset from an obstacle cell's centre); a mover nearer than the map
// keeps its capped gap.
TEST(Critics, ClearanceReadsTheCostmapsInflation) {
  Case k;
  k.add({0.5, 0}, {}, 0.3);  // map only: least_static = least_gap
  k.rollouts.back().least_static = 0.3;
  k.add({0.5, 0}, {}, 2.0);  // beyond the inflation: no cost
  k.rollouts.back().least_static = 2.0;
  k.add({0.5, 0}, {}, 0.1);  // a mover at 0.1 m, the map 0.6 m away
  k.rollouts.back().least_static = 0.6;
  CostmapParams cm;
  cm.inscribed_radius = 0.35;
  cm.inflation_radius = 1.0;
  cm.cost_scaling_factor = 3.0;
  const double offset = 0.35;  // half a cell and the robot's radius
  CriticContext ctx = k.context();
  ctx.costmap = &cm;
  ctx.centre_offset = offset;
  std::vector<double> raw(3, 0.0);
  ClearanceCritic().score(ctx, raw);
  EXPECT_NEAR(raw[0], 1.0 * (1.0 - inflation_cost(0.65, cm) / 252.0), 1e-12);
  EXPECT_GT(inflation_cost(0.65, cm), 0);
  EXPECT_DOUBLE_EQ(raw[1], 1.0);
  EXPECT_DOUBLE_EQ(raw[2], 0.1);
}

TEST(Critics, VelocityWeightFollowsLambda) {
  Case k;
  k.add({0.3, 0}, {}, 1.0);
  VelocityCritic v;
  EXPECT_DOUBLE_EQ(k.score(v)[0], 0.3);
  // lambda: 0.5 at or below d_safe (0.5 m), 1.5 at or beyond d_far (1 m), linear between.
  EXPECT_DOUBLE_EQ(VelocityCritic::lambda(k.params, 0.4), 0.5);
  EXPECT_DOUBLE_EQ(VelocityCritic::lambda(k.params, 0.75), 1.0);
  EXPECT_DOUBLE_EQ(VelocityCritic::lambda(k.params, 2.0), 1.5);
  EXPECT_DOUBLE_EQ(v.weight(k.context(0.75)), k.params.velocity_weight * 1.0);
  k.params.dynamic_velocity_weight = false;
  EXPECT_DOUBLE_EQ(VelocityCritic::lambda(k.params, 0.4), 1.0);
}

TEST(Critics, TimeToCollisionCostsEarlyContacts) {
  Case k;                         // stand horizon 6 s
  k.add({0.3, 0}, {}, 1.0);       // never
  k.add({0.3, 0}, {}, 1.0, 4.5);  // after 4.5 s
  k.add({0.3, 0}, {}, 1.0, 1.5);  // after 1.5 s
  MoverTimeCritic t;
  const auto raw = k.score(t);
  EXPECT_DOUBLE_EQ(raw[0], 0.0);
  EXPECT_DOUBLE_EQ(raw[1], 0.25);
  EXPECT_DOUBLE_EQ(raw[2], 0.75);
  EXPECT_LT(t.weight(k.context()), 0.0);
  EXPECT_STREQ(t.basis(), "count");
}

TEST(Critics, PresetsSwitchThemOn) {
  auto names = [](const DwaParams& p) {
    std::vector<std::string> out;
    for (const auto& c : make_critics(p)) out.push_back(c->name());
    return out;
  };
  EXPECT_EQ(names(DwaParams::classic()), (std::vector<std::string>{"heading", "clearance", "velocity"}));
  EXPECT_EQ(names(DwaParams::improved()), (std::vector<std::string>{"heading", "clearance", "velocity",
                                                                    "safety_penalty", "time_to_collision"}));
}

}  // namespace
}  // namespace gridnav::control
