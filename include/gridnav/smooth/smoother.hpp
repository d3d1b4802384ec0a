#pragma once
// Cubic B-spline smoothing of a jump-point path, kept clear of obstacles (SPEC section 3).
#include <string>
#include <vector>

#include "gridnav/core/clearance.hpp"
#include "gridnav/core/types.hpp"

namespace gridnav::smooth {

/// Approximate: the control polygon's points are the B-spline's control points (the curve cuts
/// the corners and is shorter than the polyline). Interpolate: the curve passes through them
/// (the paper's "cubic B-spline interpolation"; the control points are solved for).
enum class SplineKind { Approximate, Interpolate };
/// "approximate", "interpolate"; parse throws std::invalid_argument naming both for another.
const char* to_string(SplineKind k);
SplineKind parse_spline_kind(const std::string& name);

struct SmoothOptions {
  SplineKind spline = SplineKind::Approximate;
  double densify = 2.0;         // [cells] a control point at least every this along a segment
  double sample_spacing = 0.5;  // [m] arc-length spacing of the output path
  double radius = 0.0;          // [m] clearance the curve must keep (the robot radius)
  int max_repairs = 8;          // tightening rounds at a corner before the polyline fallback
  /// [m] > 0: the curve must also keep the polyline's own least clearance, up to this much (with
  /// a costmap its inflation_radius: the curve then crosses no cost the planned path does not,
  /// the costs falling with the clearance). 0: only `radius`.
  double keep_path_clearance = 0.0;
};

/// One sample of the smoothed reference path.
struct PathSample {
  Pose2D pose;             // position [m] and heading [rad]
  double s = 0.0;          // arc length from the start [m]
  double curvature = 0.0;  // [1/m], positive turning left
};

/// The samples' poses alone.
inline std::vector<Pose2D> sample_poses(const std::vector<PathSample>& samples) {
  std::vector<Pose2D> out;
  out.reserve(samples.size());
  for (const PathSample& p : samples) out.push_back(p.pose);
  return out;
}

struct SmoothResult {
  std::vector<PathSample> samples;  // evenly spaced by arc length, start and goal exact
  std::vector<Point2D> control;     // the control points finally used (interpolating: solved)
  std::vector<Point2D> through;     // the points the curve was fitted to (the control polygon)
  bool fallback = false;            // true: the curve could not be kept clear; samples follow
                                    // the polyline
  double length = 0.0;              // [m] of the curve (or of the polyline on fallback)
  double polyline_length = 0.0;     // [m] of the jump-point path
  double length_increase = 0.0;     // length / polyline_length - 1
  double max_curvature = 0.0;       // [1/m], absolute
  double min_clearance = 0.0;       // [m] least clearance of the curve (certified lower bound)
  int repaired = 0;                 // corners tightened to keep the clearance
};

/// Smooths `waypoints` (cells, e.g. a PlanResult's jump points) into a clamped cubic B-spline:
/// control points are the waypoint centres with extra points along long segments; start and goal
/// are interpolated exactly. The curve is checked between samples too: by the 1-Lipschitz
/// clearance, a stretch of arc length L between points of clearance a and b stays at least
/// (a + b - L) / 2 away, and stretches are subdivided until that proves >= radius or a point
/// below radius is found. A failing corner gets control points pulled towards it; when that does
/// not help, the result is the polyline itself with `fallback` set. Throws std::invalid_argument
/// for an empty path or non-finite options.
SmoothResult smooth_path(const std::vector<Cell>& waypoints, const ClearanceMap& map,
                         const SmoothOptions& options = {});

}  // namespace gridnav::smooth
