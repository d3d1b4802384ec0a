// The suites as a library: the evaluations they compare, the thread pool, and the dynamic
// worlds' suite with typed results.
#include "gridnav/experiments/suite.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

#include "gridnav/experiments/barn.hpp"
#include "gridnav/experiments/dynamic.hpp"
#include "gridnav/experiments/phases.hpp"
#include "gridnav/sim/dynamic_worlds.hpp"
#include "gridnav/sim/episode.hpp"

namespace gridnav::experiments {
namespace {

TEST(Evaluations, NamesPresetsAndAblations) {
  const auto both = evaluations("both");
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[0].name, "classic");
  EXPECT_FALSE(both[0].improved);
  EXPECT_EQ(both[1].name, "improved");
  EXPECT_TRUE(both[1].improved);
  const auto all = evaluations("improved", true);
  EXPECT_EQ(all.front().name, "improved");
  EXPECT_EQ(all.back().name, "improved-lane-gate");
  // improved, classic-goal, classic-spacetime, 15 without a part, the lane gate
  EXPECT_EQ(all.size(), 19u);
  // Each ablation turns off what its name says, on the preset it names.
  for (const Evaluation& e : all) {
    const sim::NavigatorParams p = evaluation_navigator(e, dynamic_navigator);
    if (e.name == "improved-no-sidestep") {
      EXPECT_FALSE(p.dwa.evasion_sidestep);
    }
    if (e.name == "improved-no-arrival") {
      EXPECT_FALSE(p.dwa.goal_arrival);
    }
    if (e.name == "improved-no-contingency") {
      EXPECT_FALSE(p.dwa.contingency);
    }
    if (e.name == "improved-no-evasion-way-out") {
      EXPECT_FALSE(p.dwa.evasion_way_out || p.dwa.contingency_longest);
      EXPECT_TRUE(p.dwa.contingency);
    }
    if (e.name == "improved-no-off-course") {
      EXPECT_FALSE(p.dwa.evasion_off_course);
      EXPECT_TRUE(p.dwa.evasion_manoeuvres);
    }
    if (e.name == "classic-goal") {
      EXPECT_FALSE(p.dwa.subgoal_heading || p.dwa.safe_stop);
    }
    if (e.name == "improved" || e.name == "classic-spacetime") {
      EXPECT_TRUE(p.spacetime) << e.name;  // the dynamic suite's improved block, or the ablation
    }
    if (e.name == "improved-no-spacetime" || e.name == "classic") {
      EXPECT_FALSE(p.spacetime) << e.name;
    }
    if (e.name == "improved-lane-gate") {
      EXPECT_TRUE(p.lane_gate && p.dwa.goal_arrival);
    }
  }
  try {
    evaluations("best", false, "dwa");
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "dwa must be classic, improved or both");
  }
  // The YAML on top names its flag.
  EXPECT_DOUBLE_EQ(evaluation_navigator(both[1], dynamic_navigator, "{stand_time: 2}").dwa.stand_time, 2.0);
  EXPECT_THROW(evaluation_navigator(both[1], dynamic_navigator, "{stand_tim: 2}"), std::exception);
}

TEST(ParallelFor, RunsEveryTaskOnceAndCarriesTheFirstFailureBack) {
  std::vector<std::atomic<int>> runs(200);
  size_t last = 0;
  parallel_for(
      runs.size(), 2, [&](size_t i) { ++runs[i]; },
      [&](size_t done, size_t n) {
        EXPECT_EQ(n, 200u);
        EXPECT_EQ(done, last + 1);  // one call at a time, in order of completion
        last = done;
      });
  for (const auto& r : runs) EXPECT_EQ(r.load(), 1);
  EXPECT_EQ(last, 200u);
  // A task's exception (and a progress callback's: a caller's interrupt) stops the pool and is
  // rethrown here, not in a worker (where it would end the process). With one worker no task
  // starts after the failing one; with two the other worker may finish any number of tasks while
  // the exception unwinds (CI once saw all 1,000), so only the rethrow is asserted there.
  for (const int jobs : {1, 2}) {
    std::atomic<int> started{0};
    EXPECT_THROW(parallel_for(1000, jobs,
                              [&](size_t i) {
                                ++started;
                                if (i == 3) throw std::runtime_error("world 3");
                              }),
                 std::runtime_error);
    if (jobs == 1) {
      EXPECT_EQ(started.load(), 4);
    }
  }
  EXPECT_THROW(parallel_for(
                   10, 1, [](size_t) {}, [](size_t, size_t) { throw std::runtime_error("stop"); }),
               std::runtime_error);
  EXPECT_THROW(parallel_for(1, 5000, [](size_t) {}), std::invalid_argument);  // --jobs out of range
}

TEST(DynamicSuite, TypedResultsPairedOnTheSameWorlds) {
  DynamicSuiteOptions o;
  o.count = 2;
  o.seed = 5;
  o.jobs = 2;
  std::atomic<int> misses{0};
  o.on_miss = [&](const SuiteMiss& m) {
    EXPECT_FALSE(m.result->success);
    EXPECT_NE(m.name.find('_'), std::string::npos);
    ++misses;  // from the workers
  };
  auto navigator = [](const Evaluation& e) { return evaluation_navigator(e, dynamic_navigator); };
  const auto r = dynamic_suite(evaluations("both"), navigator, o);
  ASSERT_EQ(r.size(), 6u);  // two evaluations x easy, medium, hard
  EXPECT_EQ(r[0].evaluation, "classic");
  EXPECT_EQ(r[0].level.name, "easy");
  EXPECT_EQ(r[5].level.name, "hard");
  EXPECT_FALSE(r[0].paired.has_value());
  ASSERT_TRUE(r[3].paired.has_value());
  EXPECT_EQ(r[3].paired_with, "classic");
  int not_reached = 0;
  for (const auto& x : r) {
    for (const bool reached : x.summary.reached) not_reached += !reached;
    EXPECT_EQ(x.summary.success.n, 2);
    EXPECT_EQ(x.summary.reached.size(), 2u);
    EXPECT_EQ(x.seed, 5u);
  }
  EXPECT_EQ(misses.load(), not_reached);
  // The same worlds give the same outcomes (the improved run again, alone).
  const auto again = dynamic_suite(evaluations("improved"), navigator, o);
  for (size_t l = 0; l < 3; ++l) EXPECT_EQ(again[l].summary.reached, r[3 + l].summary.reached);
  o.count = 0;
  EXPECT_THROW(dynamic_suite(evaluations("both"), navigator, o), std::invalid_argument);
}

TEST(PhasesSuite, EveryEvaluationOnTheSameDraws) {
  const config::Scenario s = config::read_scenario(GRIDNAV_EXPERIMENTS "/scenarios/crossing_mover.yaml");
  PhasesOptions o;
  o.phases = 4;
  o.seed = 2;
  o.jobs = 2;
  auto navigator = [](const config::Scenario& sc, const Evaluation& e) {
    return evaluation_navigator(e, [&](bool improved) { return scenario_navigator(sc, improved); });
  };
  const auto r = phases_suite({s, s}, evaluations("both"), navigator, o);
  ASSERT_EQ(r.size(), 4u);  // two scenarios x two evaluations, each paired with its own first
  EXPECT_EQ(r[0].evaluation, "classic");
  EXPECT_FALSE(r[0].paired.has_value());
  EXPECT_FALSE(r[2].paired.has_value());
  ASSERT_TRUE(r[3].paired.has_value());
  EXPECT_EQ(r[3].paired_with, "classic");
  EXPECT_EQ(r[2].summary.reached, r[0].summary.reached);  // the same scenario, the same draws
  for (const PhasesResult& x : r) {
    size_t k = 0;
    for (size_t i = 0; i < x.summary.reached.size(); ++i) {
      if (x.summary.reached[i]) continue;
      ASSERT_LT(k, x.failures.size());
      EXPECT_EQ(x.failures[k++].first, i);
    }
    EXPECT_EQ(k, x.failures.size());
  }
  // The classic evaluation keeps the scenario's robot, period and horizon.
  const sim::NavigatorParams classic = scenario_navigator(s, false);
  EXPECT_EQ(classic.dwa.robot.v_max, s.navigator.dwa.robot.v_max);
  EXPECT_EQ(classic.dwa.predict_time, s.navigator.dwa.predict_time);
  EXPECT_FALSE(classic.dwa.safe_stop);
  o.phases = 0;
  EXPECT_THROW(phases_suite({s}, evaluations("both"), navigator, o), std::invalid_argument);
}

TEST(PhasesSuite, TheSidestepWaitsBesideTheTrackInsteadOfInIt) {
  // standard_dynamic, draw 6 of seed 1: a box mover comes up behind the robot in its track, 1 m
  // from a wall. Without evasion_sidestep the evasion, whose constant escapes would run on into
  // the wall, flees up the track slower than the mover and is hit; with it, the robot dashes
  // beside the track, stands while the mover passes and reaches the goal.
  const config::Scenario s = config::read_scenario(GRIDNAV_EXPERIMENTS "/scenarios/standard_dynamic.yaml");
  PhasesOptions o;
  o.seed = 1;
  o.shard = parse_shard("7/100");  // draw 6 alone
  o.jobs = 1;
  auto run = [&](bool sidestep) {
    auto navigator = [&](const config::Scenario& sc, const Evaluation& e) {
      sim::NavigatorParams p =
          evaluation_navigator(e, [&](bool improved) { return scenario_navigator(sc, improved); });
      p.dwa.evasion_sidestep = sidestep;
      return p;
    };
    const auto r = phases_suite({s}, evaluations("improved"), navigator, o);
    EXPECT_EQ(r.at(0).draws, std::vector<size_t>{6});
    return r.at(0).summary;
  };
  EXPECT_TRUE(s.navigator.dwa.evasion_sidestep);  // the paper preset's
  const report::OutcomeSummary with = run(true), without = run(false);
  EXPECT_EQ(with.success.k, 1);
  EXPECT_EQ(with.collision.k, 0);
  EXPECT_EQ(without.collision.k, 1);
  EXPECT_EQ(without.collisions_hit, 1);  // standing or fleeing, not driving into it
}

TEST(BarnSuite, ScoresAndSplitsTheWorlds) {
  // Two open fields and one with a wall across it: the robot reaches the open ones.
  io::BarnData data;
  Grid wall(io::kBarnSide, io::kBarnSide);
  for (int32_t y = 0; y < io::kBarnSide; ++y) wall.set_blocked(15, y, true);
  data.fields = {Grid(io::kBarnSide, io::kBarnSide), Grid(io::kBarnSide, io::kBarnSide), wall};
  data.meta.assign(3, io::BarnMeta{26, 0, 18, 29, 10.0});
  BarnSuiteOptions o;
  o.jobs = 2;
  auto navigator = [](const Evaluation& e) { return evaluation_navigator(e, barn_navigator); };
  const auto r = barn_suite(data, evaluations("improved"), navigator, o);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].worlds, (std::vector<size_t>{0, 1, 2}));
  EXPECT_EQ(r[0].summary.reached, (std::vector<bool>{true, true, false}));
  ASSERT_EQ(r[0].failures.size(), 1u);
  EXPECT_EQ(r[0].failures[0].first, 2);
  EXPECT_EQ(r[0].tuning.success.n, 2);  // worlds 0 and 2
  EXPECT_EQ(r[0].held_out.success.n, 1);
  EXPECT_GT(r[0].score, 0.0);
  EXPECT_LT(r[0].score, 2.0 / 3.0 * 0.5 + 1e-12);  // each reached world scores at most 1/2
  o.evaluation_only = true;
  EXPECT_EQ(barn_suite(data, evaluations("improved"), navigator, o)[0].worlds, (std::vector<size_t>{0}));
}

}  // namespace
}  // namespace gridnav::experiments

namespace gridnav::experiments {
namespace {

// spacetime_keeps_path: a robot stepping aside on the space-time sub-goal keeps its path (no
// "deviation" replan while it dodges), where without it the dodge replans from the side way.
TEST(DynamicSuite, SteppingAsideOnTheSpaceTimeSubGoalKeepsThePath) {
  const sim::DynamicLevel& hard = sim::dynamic_levels().back();
  int off = 0, on = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    sim::DynamicCase c = sim::make_dynamic_case(hard, seed);
    c.spec.record_trace = true;
    for (const bool keep : {false, true}) {
      sim::NavigatorParams p = dynamic_navigator(true);
      ASSERT_TRUE(p.spacetime);
      p.spacetime_keeps_path = keep;
      for (const sim::PlanRecord& plan : sim::run_episode(c.world, c.spec, p).plans) {
        (keep ? on : off) += plan.reason == "deviation";
      }
    }
  }
  EXPECT_GT(off, 0);
  EXPECT_LT(on, off) << "deviation replans: " << off << " without, " << on << " with";
}

}  // namespace
}  // namespace gridnav::experiments
