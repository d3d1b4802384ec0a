#pragma once
// The smoothing benchmark (`gridnav bench smooth`) as an experiment: each smoothed path judged by
// a dense check of its clearance, and a suite's figures from those judgements.
#include <cstdint>
#include <string>
#include <vector>

#include "gridnav/core/clearance.hpp"
#include "gridnav/experiments/record.hpp"
#include "gridnav/smooth/smoother.hpp"

namespace gridnav::experiments {

/// A smoothed path judged: its least clearance at points 1/10 cell apart along the curve (or the
/// polyline of a fallback), exact below radius + 1 cell, against the robot's radius [cells].
SmoothOutcome smooth_outcome(const smooth::SmoothResult& r, const ClearanceMap& map, double radius_cells);

/// A suite's figures over its paths.
struct SmoothTally {
  std::string suite;  // e.g. "arena", "movingai (all files)", "barn (300 worlds)"
  double radius_cells = 0.0;
  int64_t paths = 0, fallbacks = 0, repaired = 0, violations = 0;
  double least_margin = 1e300;  // [cells]
  std::vector<double> increase, curvature;

  /// Counts one path (one with no_path is left out).
  void add(const SmoothOutcome& o);
  void add(const SmoothTally& o);
  /// The q-quantile (nearest rank below) of values; 0 for none.
  static double quantile(std::vector<double> values, double q);
};

}  // namespace gridnav::experiments
