#pragma once
// The sine weight's scale k swept (issue 15): the improved JPS's heuristic weight is
// w = 1 + k sin(min(alpha / beta, pi / 2)); the paper's text lost the equation's scale, k = 1 is
// the literal reading. Each k on the paper's three maps and on the Moving AI sets: the path
// length against the optimum, the expanded nodes and the search time.
#include <string>
#include <vector>

#include "gridnav/experiments/paper.hpp"

namespace gridnav::experiments {

/// One k on one map or set of queries: means over its queries (one query on a paper map).
struct WeightScalePoint {
  double k = 0.0;
  double ratio = 0.0;     // path length / the optimum
  double expanded = 0.0;  // nodes
  double time_us = 0.0;   // search time
};

/// One map or set: a point per k, in the order of the ks.
struct WeightScaleCurve {
  std::string set;  // simple, standard, complex, a Moving AI set's name, or "all"
  bool movingai = false;
  std::vector<WeightScalePoint> points;
};

struct WeightScaleSweep {
  std::vector<double> ks;
  std::vector<WeightScaleCurve> curves;  // the paper's maps, each Moving AI set, then "all"
  const WeightScaleCurve& curve(const std::string& set) const;
};

/// 0, 0.1, ..., 1.0.
std::vector<double> sweep_scales();

/// The rule that picks the default: the largest k whose mean length ratio stays below `limit`
/// on `curve` (-1 when none does).
double largest_scale_within(const WeightScaleCurve& curve, double limit);

/// Each k on each of `maps` (timed `runs` times, as Table 2) and on every `every`-th query of the
/// Moving AI sets under `movingai` (movingai_tables' sets). Throws as movingai_tables does, and
/// std::invalid_argument for a k outside [0, 10].
WeightScaleSweep weight_scale_sweep(const std::vector<MapTable>& maps, const std::string& movingai,
                                    int64_t every, int runs, const std::vector<double>& ks);
/// jps-improved at each k, labelled "k=<k>" (the sweep's planners on the Moving AI sets).
std::vector<PlannerEntry> weight_scale_entries(const std::vector<double>& ks);
/// The same sweep from Moving AI sets already run with weight_scale_entries(ks) among their
/// planners (gridnav paper reads and searches the sets once for Table 2 and the sweep).
/// std::logic_error when a set lacks one of them.
WeightScaleSweep weight_scale_sweep(const std::vector<MapTable>& maps, const std::vector<SetTable>& sets,
                                    int runs, const std::vector<double>& ks);

}  // namespace gridnav::experiments
