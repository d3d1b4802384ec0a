#include "gridnav/report/stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace gridnav::report {

std::string Rate::text() const {
  char b[64];
  std::snprintf(b, sizeof b, "%.1f%% [%.1f, %.1f]", 100 * value, 100 * lo, 100 * hi);
  return b;
}

Rate wilson(int k, int n, double z) {
  Rate r;
  r.k = k;
  r.n = n;
  if (n <= 0) return r;
  const double p = double(k) / n, z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / (1.0 + z2 / n);
  r.value = p;
  r.lo = k == 0 ? 0.0 : std::max(0.0, centre - half);  // exactly, not a rounding error off it
  r.hi = k == n ? 1.0 : std::min(1.0, centre + half);
  return r;
}

double student_t95(int df) {
  // Two-sided 95% (the 0.975 quantile), df = 1..30, then 40, 60, 100 (the standard table).
  static constexpr double kT[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                  2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                  2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (df < 1) return INFINITY;
  if (df <= 30) return kT[df - 1];
  if (df <= 40) return 2.021;
  if (df <= 60) return 2.000;
  if (df <= 100) return 1.984;
  return 1.960;
}

MeanInterval mean_interval(const std::vector<double>& values) {
  MeanInterval m;
  m.n = values.size();
  if (values.empty()) return m;
  double sum = 0.0;
  for (const double v : values) sum += v;
  m.mean = sum / double(m.n);
  if (m.n < 2) return m;
  double ss = 0.0;
  for (const double v : values) ss += (v - m.mean) * (v - m.mean);
  const double half = student_t95(int(m.n) - 1) * std::sqrt(ss / double(m.n - 1) / double(m.n));
  m.lo = m.mean - half;
  m.hi = m.mean + half;
  return m;
}

MeanInterval rate_difference(const Rate& a, const Rate& b) {
  MeanInterval r;
  r.n = size_t(std::min(a.n, b.n));
  const double d = a.value - b.value;
  r.mean = 100.0 * d;
  r.lo = 100.0 * (d - std::hypot(a.value - a.lo, b.hi - b.value));
  r.hi = 100.0 * (d + std::hypot(a.hi - a.value, b.value - b.lo));
  return r;
}

MeanInterval reduction_interval(const MeanInterval& before, const MeanInterval& after) {
  MeanInterval r;
  r.n = std::min(before.n, after.n);
  r.mean = before.mean > 0.0 ? 100.0 * (1.0 - after.mean / before.mean) : 0.0;
  const bool known = std::isfinite(before.lo) && std::isfinite(before.hi) && std::isfinite(after.lo) &&
                     std::isfinite(after.hi) && before.lo > 0.0;
  if (!known) return r;
  r.lo = 100.0 * (1.0 - after.hi / before.lo);
  r.hi = 100.0 * (1.0 - after.lo / before.hi);
  return r;
}

std::string Paired::text(const std::string& a, const std::string& b) const {
  char t[96];
  std::snprintf(t, sizeof t, " (McNemar p = %.3g%s)", p, significant() ? "" : ", not significant");
  return b + " alone on " + std::to_string(b_only) + ", " + a + " alone on " + std::to_string(a_only) +
         " of the worlds" + t;
}

Paired mcnemar(const std::vector<bool>& a, const std::vector<bool>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("mcnemar: the outcomes are not paired");
  Paired out;
  for (size_t i = 0; i < a.size(); ++i) {
    out.a_only += a[i] && !b[i];
    out.b_only += b[i] && !a[i];
    out.both += a[i] && b[i];
    out.neither += !a[i] && !b[i];
  }
  const int n = out.a_only + out.b_only, k = std::min(out.a_only, out.b_only);
  if (n == 0) return out;
  // Two-sided: 2 P(X <= k), X ~ Binomial(n, 1/2), in logs (n may be in the thousands).
  double tail = 0.0;
  for (int i = 0; i <= k; ++i) {
    tail +=
        std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) - n * std::log(2.0));
  }
  out.p = std::min(1.0, 2.0 * tail);
  return out;
}

CycleStats cycle_stats(const std::vector<double>& times_us) {
  CycleStats s;
  s.count = times_us.size();
  if (times_us.empty()) return s;
  s.mean = mean_interval(times_us).mean;
  std::vector<double> sorted = times_us;
  const size_t k = size_t(std::ceil(0.99 * double(sorted.size()))) - 1;
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(k), sorted.end());
  s.p99 = sorted[k];
  s.max = *std::max_element(times_us.begin(), times_us.end());
  return s;
}

EpisodeOutcome outcome_of(const sim::EpisodeResult& r) {
  EpisodeOutcome o;
  o.success = r.success;
  o.collision = r.collision;
  for (const sim::Contact& c : r.contacts)
    (c.robot_moving_towards ? o.collisions_moving : o.collisions_hit)++;
  o.time_s = r.time_s;
  o.min_clearance = r.min_clearance;
  o.time_below_safe = r.time_below_safe;
  const CycleStats c = cycle_stats(r.cycle_us);
  o.cycles = c.count;
  o.cycle_mean_us = c.mean;
  o.cycle_p99_us = c.p99;
  o.cycle_max_us = c.max;
  return o;
}

OutcomeSummary summarize(const std::vector<EpisodeOutcome>& outcomes) {
  OutcomeSummary s;
  int success = 0, collision = 0, timeout = 0;
  double time = 0.0, clearance = 0.0, below_safe = 0.0, cycle_sum = 0.0;
  for (const EpisodeOutcome& r : outcomes) {
    below_safe += r.time_below_safe;
    success += r.success;
    collision += r.collision;
    timeout += !r.success && !r.collision;
    s.collisions_moving += r.collisions_moving;
    s.collisions_hit += r.collisions_hit;
    if (r.success) time += r.time_s;
    clearance += r.min_clearance;
    s.reached.push_back(r.success);
    s.cycle.count += r.cycles;
    cycle_sum += r.cycle_mean_us * double(r.cycles);
    if (r.cycles > 0) {
      s.cycle.p99 = std::max(s.cycle.p99, r.cycle_p99_us);
      s.cycle.max = std::max(s.cycle.max, r.cycle_max_us);
    }
  }
  const int n = int(outcomes.size());
  s.success = wilson(success, n);
  s.collision = wilson(collision, n);
  s.timeout = wilson(timeout, n);
  s.cycle.mean = s.cycle.count > 0 ? cycle_sum / double(s.cycle.count) : 0.0;
  s.mean_time_s = success > 0 ? time / success : 0.0;
  s.mean_min_clearance = n > 0 ? clearance / n : 0.0;
  s.mean_time_below_safe = n > 0 ? below_safe / n : 0.0;
  return s;
}

OutcomeSummary summarize(const std::vector<sim::EpisodeResult>& results) {
  std::vector<EpisodeOutcome> outcomes;
  std::vector<double> cycles;
  for (const sim::EpisodeResult& r : results) {
    outcomes.push_back(outcome_of(r));
    cycles.insert(cycles.end(), r.cycle_us.begin(), r.cycle_us.end());
  }
  OutcomeSummary s = summarize(outcomes);
  s.cycle = cycle_stats(cycles);  // exact over every cycle
  return s;
}

}  // namespace gridnav::report
