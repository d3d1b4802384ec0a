#include "gridnav/report/stats.hpp"

#include <gtest/gtest.h>

namespace gridnav::report {
namespace {

TEST(Stats, RateDifferenceIsNewcombesHybridScoreInterval) {
  // Newcombe (1998), Table II example (a): 56/70 against 48/80, d = 0.2000, 95% 0.0524 to 0.3339.
  const MeanInterval d = rate_difference(wilson(56, 70), wilson(48, 80));
  EXPECT_NEAR(d.mean, 20.0, 1e-9);
  EXPECT_NEAR(d.lo, 5.24, 0.01);
  EXPECT_NEAR(d.hi, 33.39, 0.01);
  // Equal rates: an interval round zero, no evidence of a difference either way.
  const MeanInterval same = rate_difference(wilson(300, 300), wilson(300, 300));
  EXPECT_EQ(same.mean, 0.0);
  EXPECT_LT(same.lo, 0.0);
  EXPECT_GT(same.hi, 0.0);
  // Swapped, the interval is mirrored.
  const MeanInterval back = rate_difference(wilson(48, 80), wilson(56, 70));
  EXPECT_NEAR(back.lo, -d.hi, 1e-9);
  EXPECT_NEAR(back.hi, -d.lo, 1e-9);
}

TEST(Stats, WilsonIntervalsOfKnownCases) {
  // Reference values (Wilson score, z = 1.96): 0/10 -> [0, 0.2775], 10/10 -> [0.7225, 1],
  // 50/100 -> [0.4038, 0.5962].
  Rate r = wilson(0, 10);
  EXPECT_DOUBLE_EQ(r.lo, 0.0);
  EXPECT_NEAR(r.hi, 0.2775, 1e-4);
  r = wilson(10, 10);
  EXPECT_NEAR(r.lo, 0.7225, 1e-4);
  EXPECT_DOUBLE_EQ(r.hi, 1.0);
  r = wilson(50, 100);
  EXPECT_NEAR(r.lo, 0.4038, 1e-4);
  EXPECT_NEAR(r.hi, 0.5962, 1e-4);
  EXPECT_EQ(r.text(), "50.0% [40.4, 59.6]");
  EXPECT_EQ(wilson(0, 0).n, 0);
}

TEST(Stats, McNemarExactOnDiscordantPairs) {
  // 10 worlds only b solves, 2 only a: two-sided exact p = 2 P(X <= 2 | n = 12) = 0.0386.
  std::vector<bool> a, b;
  for (int i = 0; i < 10; ++i) a.push_back(false), b.push_back(true);
  for (int i = 0; i < 2; ++i) a.push_back(true), b.push_back(false);
  for (int i = 0; i < 30; ++i) a.push_back(true), b.push_back(true);
  const Paired p = mcnemar(a, b);
  EXPECT_EQ(p.b_only, 10);
  EXPECT_EQ(p.a_only, 2);
  EXPECT_EQ(p.both, 30);
  EXPECT_NEAR(p.p, 0.03857, 1e-4);
  EXPECT_TRUE(p.significant());
  // Equal outcomes: nothing to tell apart.
  EXPECT_DOUBLE_EQ(mcnemar(a, a).p, 1.0);
  EXPECT_FALSE(mcnemar(a, a).significant());
  EXPECT_THROW(mcnemar(a, {true}), std::invalid_argument);
}

TEST(Stats, CycleSummary) {
  std::vector<double> t;
  for (int i = 1; i <= 200; ++i) t.push_back(i);
  const CycleStats s = cycle_stats(t);
  EXPECT_DOUBLE_EQ(s.mean, 100.5);
  EXPECT_DOUBLE_EQ(s.p99, 198.0);
  EXPECT_DOUBLE_EQ(s.max, 200.0);
  EXPECT_EQ(cycle_stats({}).count, 0U);
}

TEST(Stats, MeanIntervalWithStudentsT) {
  EXPECT_DOUBLE_EQ(student_t95(1), 12.706);
  EXPECT_DOUBLE_EQ(student_t95(9), 2.262);
  EXPECT_DOUBLE_EQ(student_t95(1000), 1.960);
  EXPECT_TRUE(std::isinf(student_t95(0)));
  // 1, 2, 3: mean 2, s = 1, half = 4.303 / sqrt(3).
  const MeanInterval m = mean_interval({1.0, 2.0, 3.0});
  EXPECT_EQ(m.n, 3u);
  EXPECT_DOUBLE_EQ(m.mean, 2.0);
  EXPECT_NEAR(m.lo, 2.0 - 4.303 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(m.hi, 2.0 + 4.303 / std::sqrt(3.0), 1e-12);
  const MeanInterval one = mean_interval({5.0});  // one run: no spread, so no interval
  EXPECT_DOUBLE_EQ(one.mean, 5.0);
  EXPECT_TRUE(std::isinf(one.lo) && std::isinf(one.hi));
  EXPECT_EQ(mean_interval({}).n, 0u);
}

TEST(Stats, ReductionIntervalIsTheReductionsAtTheEnds) {
  const MeanInterval before = mean_interval({9.0, 10.0, 11.0}), after = mean_interval({5.0, 6.0, 7.0});
  const MeanInterval r = reduction_interval(before, after);
  EXPECT_DOUBLE_EQ(r.mean, 40.0);
  EXPECT_NEAR(r.lo, 100.0 * (1.0 - after.hi / before.lo), 1e-12);
  EXPECT_NEAR(r.hi, 100.0 * (1.0 - after.lo / before.hi), 1e-12);
  EXPECT_LT(r.lo, r.mean);
  EXPECT_GT(r.hi, r.mean);
  // Unknown when a side's interval is (one run), or before's reaches zero.
  EXPECT_TRUE(std::isinf(reduction_interval(mean_interval({10.0}), after).lo));
  EXPECT_TRUE(std::isinf(reduction_interval(mean_interval({-1.0, 1.0}), after).hi));
}

}  // namespace
}  // namespace gridnav::report
