#pragma once
// The statistics the suites report: rates with Wilson score intervals, paired comparisons of two
// evaluations on the same worlds (McNemar's exact test), and control-cycle summaries.
#include <cmath>
#include <string>
#include <vector>

#include "gridnav/sim/episode.hpp"

namespace gridnav::report {

/// A proportion k / n with its Wilson score interval (z = 1.96: 95%).
struct Rate {
  int k = 0, n = 0;
  double value = 0.0, lo = 0.0, hi = 0.0;
  /// "97.0% [93.2, 98.7]" (percent, one decimal).
  std::string text() const;
};
Rate wilson(int k, int n, double z = 1.959963984540054);

/// The two-sided 95% quantile of Student's t with `df` degrees of freedom (df >= 1; 1.96 beyond
/// 100); +inf for df < 1.
double student_t95(int df);

/// A mean with its 95% t interval; with fewer than two values the interval is unknown
/// (-inf, +inf), as it must be for a verdict that asks it to exclude zero.
struct MeanInterval {
  double mean = 0.0, lo = -INFINITY, hi = INFINITY;
  size_t n = 0;
};
MeanInterval mean_interval(const std::vector<double>& values);

/// [%] the reduction 100 (1 - after / before) of two independently measured means, with a
/// conservative 95% interval: the reductions at the ends of both means' intervals (the lower
/// from after's upper end over before's lower end). Unknown (+-inf) when either interval is, or
/// before's interval reaches zero.
MeanInterval reduction_interval(const MeanInterval& before, const MeanInterval& after);

/// [points] The difference 100 (a - b) of two proportions with Newcombe's hybrid score 95%
/// interval (1998, method 10), made from their Wilson intervals: lo = d - sqrt((a - a.lo)^2 +
/// (b.hi - b)^2), hi = d + sqrt((a.hi - a)^2 + (b - b.lo)^2). For samples that are independent;
/// on the same worlds (paired) it is conservative.
MeanInterval rate_difference(const Rate& a, const Rate& b);

/// McNemar's test on paired outcomes (a[i], b[i]) of two evaluations on the same worlds:
/// b_only = worlds only b succeeds on, a_only = only a; p = the exact two-sided binomial p-value
/// of the discordant pairs (1 when there are none).
struct Paired {
  int a_only = 0, b_only = 0, both = 0, neither = 0;
  double p = 1.0;
  bool significant(double alpha = 0.05) const { return p < alpha; }
  /// e.g. "improved better on 12, classic on 3 (McNemar p = 0.035)".
  std::string text(const std::string& a, const std::string& b) const;
};
/// Throws std::invalid_argument when the lengths differ.
Paired mcnemar(const std::vector<bool>& a, const std::vector<bool>& b);

/// Mean, 99th percentile (nearest rank) and maximum of a set of times [us]; zeros when empty.
struct CycleStats {
  double mean = 0.0, p99 = 0.0, max = 0.0;
  size_t count = 0;
};
CycleStats cycle_stats(const std::vector<double>& times_us);

/// What a suite reports of its episodes: the rates with their intervals, the collisions split by
/// whether the robot drove into the obstacle or was hit (stood, or moved away), and the control
/// cycle over every cycle of every episode.
struct OutcomeSummary {
  Rate success, collision, timeout;  // timeout counts no_path too
  int collisions_moving = 0;         // the robot drove into it
  int collisions_hit = 0;            // it stood still or moved away and was hit
  CycleStats cycle;
  double mean_time_s = 0.0;           // of the successful episodes
  double mean_min_clearance = 0.0;    // [m]
  double mean_time_below_safe = 0.0;  // [s] per episode closer than its d_safe (to anything)
  std::vector<bool> reached;          // per episode, for paired comparisons
};
/// What one episode contributes to an OutcomeSummary: its outcome and, for the timing figures,
/// its control cycles' count, mean, p99 and maximum (a campaign record keeps these, not every cycle).
struct EpisodeOutcome {
  bool success = false, collision = false;
  int collisions_moving = 0, collisions_hit = 0;
  double time_s = 0.0, min_clearance = 0.0, time_below_safe = 0.0;
  size_t cycles = 0;
  double cycle_mean_us = 0.0, cycle_p99_us = 0.0, cycle_max_us = 0.0;
};
EpisodeOutcome outcome_of(const sim::EpisodeResult& r);

/// Every cycle of every episode in `cycle`.
OutcomeSummary summarize(const std::vector<sim::EpisodeResult>& results);
/// The same figures from the episodes' outcomes, but for the cycle: its mean and maximum are
/// exact, its p99 is the largest of the episodes' p99 (at least the p99 over all their cycles).
OutcomeSummary summarize(const std::vector<EpisodeOutcome>& outcomes);

}  // namespace gridnav::report
