#include "gridnav/smooth/smoother.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "../support/test_maps.hpp"
#include "gridnav/core/distance_field.hpp"
#include "gridnav/plan/planner.hpp"
#include "gridnav/smooth/bspline.hpp"

namespace gridnav::smooth {
namespace {

// The least clearance of the curve (or, on fallback, the polyline) at 20000 dense points.
double dense_min_clearance(const SmoothResult& r, const ClearanceMap& m,
                           SplineKind kind = SplineKind::Approximate) {
  double least = 1e300;
  if (r.fallback) {
    for (size_t i = 0; i + 1 < r.control.size(); ++i) {
      for (int k = 0; k <= 200; ++k) {
        const double t = k / 200.0;
        const Point2D a = r.control[i], b = r.control[i + 1];
        least = std::min(least, m.clearance({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}));
      }
    }
    return least;
  }
  if (r.control.size() < 2) return m.clearance(r.control.front());
  const BSpline c = kind == SplineKind::Interpolate ? interpolating(r.through) : BSpline(r.control);
  for (int k = 0; k <= 20000; ++k) least = std::min(least, m.clearance(c.point(k / 20000.0)));
  return least;
}

TEST(Smoother, KeepsEndpointsAndSpacing) {
  const Grid g{40, 30};
  const ClearanceMap m(g, 0.5, {-2.0, 1.0});
  const std::vector<Cell> wp{{1, 1}, {20, 1}, {20, 25}, {35, 28}};
  SmoothOptions o;
  o.sample_spacing = 0.5;
  const SmoothResult r = smooth_path(wp, m, o);
  ASSERT_FALSE(r.fallback);
  const Point2D s = m.centre(wp.front()), t = m.centre(wp.back());
  EXPECT_NEAR(r.samples.front().pose.x, s.x, 1e-12);
  EXPECT_NEAR(r.samples.front().pose.y, s.y, 1e-12);
  EXPECT_NEAR(r.samples.back().pose.x, t.x, 1e-12);
  EXPECT_NEAR(r.samples.back().pose.y, t.y, 1e-12);
  for (size_t i = 1; i + 1 < r.samples.size(); ++i) {
    EXPECT_NEAR(r.samples[i].s - r.samples[i - 1].s, 0.5, 1e-9);
    const double chord = std::hypot(r.samples[i].pose.x - r.samples[i - 1].pose.x,
                                    r.samples[i].pose.y - r.samples[i - 1].pose.y);
    EXPECT_LE(chord, 0.5 + 1e-9);  // a chord is never longer than its arc
    EXPECT_GE(chord, 0.45);
  }
  EXPECT_LE(r.length, r.polyline_length + 1e-9);  // corners cut: shorter in open space
  EXPECT_GT(r.max_curvature, 0.0);
  EXPECT_EQ(r.repaired, 0);
}

TEST(Smoother, StraightPathStaysStraight) {
  const Grid g{30, 5};
  const ClearanceMap m(g, 1.0);
  const SmoothResult r = smooth_path({{0, 2}, {29, 2}}, m);
  for (const auto& s : r.samples) {
    EXPECT_NEAR(s.pose.y, 2.5, 1e-12);
    EXPECT_NEAR(s.pose.yaw, 0.0, 1e-12);
  }
  EXPECT_NEAR(r.length, 29.0, 1e-9);
  EXPECT_NEAR(r.length_increase, 0.0, 1e-9);
}

TEST(Smoother, RepairsATightCorner) {
  // An L corridor one cell wide at radius 0: the cut corner would pass the wall's centre
  // region; with radius 0.9 the curve must hug the corner.
  const Grid g = test::grid_from_rows({
      "#########",
      "#.......#",
      "#######.#",
      "#######.#",
      "#######.#",
      "#########",
  });
  const ClearanceMap m(g, 1.0);
  SmoothOptions o;
  o.radius = 0.99;  // free cells here have clearance exactly 1
  const SmoothResult r = smooth_path({{1, 4}, {7, 4}, {7, 1}}, m, o);
  EXPECT_GE(dense_min_clearance(r, m), o.radius - 1e-9);
  EXPECT_GE(r.min_clearance, o.radius - 1e-9);
  EXPECT_TRUE(r.fallback || r.repaired > 0);
}

TEST(Smoother, FallbackReportsTheSegmentsClearance) {
  // The polyline's first segment passes 1 m under a blocked cell whose distance to both of the
  // segment's ends is more than 4 m; asked for more clearance than that, with no repair allowed,
  // the smoother falls back to the polyline.
  Grid g{12, 12};
  g.set_blocked(5, 2, true);
  const ClearanceMap m(g, 1.0);
  SmoothOptions o;
  o.radius = 1.2;
  o.max_repairs = 0;
  const SmoothResult r = smooth_path({{1, 1}, {9, 1}, {9, 9}}, m, o);
  ASSERT_TRUE(r.fallback);
  EXPECT_NEAR(r.min_clearance, 1.0, 1e-9);
  EXPECT_NEAR(r.min_clearance, dense_min_clearance(r, m), 1e-9);
}

// A random 40 x 40 map of trial's density, inflated by 1-2 cells, and the improved JPS's path on
// it between two random free cells (!found when there is none).
struct RandomPath {
  bool found = false;
  Grid raw;
  double radius = 0.0;  // [cells]
  Cell start, goal;
  plan::PlanResult plan;
};

RandomPath random_path(std::mt19937_64& rng, int trial) {
  RandomPath out;
  out.raw = test::random_grid(rng, 40, 40, 0.04 + 0.01 * (trial % 5), trial % 2 == 0);
  out.radius = 1.0 + 0.5 * (trial % 3);
  const Grid g = inflate(out.raw, out.radius);
  if (g.count_blocked() == g.cell_count()) return out;
  auto planner = plan::make_planner("jps-improved", g);
  out.start = test::random_free_cell(rng, g);
  out.goal = test::random_free_cell(rng, g);
  out.plan = planner->plan({out.start, out.goal, {}, {}});
  out.found = out.plan.ok();
  return out;
}

TEST(Smoother, RandomMapsStayClearOfInflatedObstacles) {
  std::mt19937_64 rng(12);
  int paths = 0, fallbacks = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const RandomPath rp = random_path(rng, trial);
    if (!rp.found) continue;
    const Cell s = rp.start, t = rp.goal;
    const double res = 0.1;
    const ClearanceMap m(rp.raw, res);
    SmoothOptions o;
    o.radius = rp.radius * res;
    const SmoothResult r = smooth_path(rp.plan.waypoints, m, o);
    ++paths;
    fallbacks += r.fallback;
    ASSERT_GE(r.min_clearance, o.radius - 1e-12) << "trial " << trial;
    ASSERT_GE(dense_min_clearance(r, m), o.radius - 1e-12) << "trial " << trial;
    ASSERT_NEAR(r.samples.front().pose.x, m.centre(s).x, 1e-12);
    ASSERT_NEAR(r.samples.back().pose.y, m.centre(t).y, 1e-12);
  }
  EXPECT_GT(paths, 150);
  EXPECT_LT(fallbacks, paths / 10);
  std::printf("%d paths, %d polyline fallbacks\n", paths, fallbacks);
}

// The interpolating curve (the paper's reading): through every point of the control polygon, so
// never shorter than the jump-point polyline, its clearance certified and repaired as the
// approximating one's.
TEST(Smoother, InterpolatingCurvesPassThroughThePolygonAndStayClear) {
  std::mt19937_64 rng(7);
  int paths = 0, fallbacks = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const RandomPath rp = random_path(rng, trial);
    if (!rp.found || rp.plan.waypoints.size() < 2) continue;
    const ClearanceMap m(rp.raw, 0.1);
    SmoothOptions o;
    o.radius = rp.radius * 0.1;
    o.spline = SplineKind::Interpolate;
    const SmoothResult r = smooth_path(rp.plan.waypoints, m, o);
    ++paths;
    fallbacks += r.fallback;
    ASSERT_GE(r.min_clearance, o.radius - 1e-12) << "trial " << trial;
    ASSERT_GE(dense_min_clearance(r, m, o.spline), o.radius - 1e-12) << "trial " << trial;
    if (r.fallback) continue;
    ASSERT_GE(r.length_increase, -1e-9) << "trial " << trial;  // through the vertices: not shorter
    const BSpline c = interpolating(r.through);
    const std::vector<double> u = chord_parameters(r.through);
    for (size_t k = 0; k < u.size(); ++k) {
      const Point2D q = c.point(u[k]);
      ASSERT_LT(std::hypot(q.x - r.through[k].x, q.y - r.through[k].y), 1e-9) << "trial " << trial;
    }
  }
  EXPECT_GT(paths, 75);
  EXPECT_LT(fallbacks, paths / 5);
  std::printf("%d interpolated paths, %d polyline fallbacks\n", paths, fallbacks);
  EXPECT_EQ(parse_spline_kind("interpolate"), SplineKind::Interpolate);
  EXPECT_STREQ(to_string(SplineKind::Approximate), "approximate");
  EXPECT_THROW(parse_spline_kind("bezier"), std::invalid_argument);
}

// The polyline's least clearance, segment by segment (exact up to 2 m).
double path_clearance(const std::vector<Cell>& cells, const ClearanceMap& m) {
  double least = 1e300;
  for (size_t i = 0; i + 1 < cells.size(); ++i) {
    least = std::min(least, m.segment_clearance(m.centre(cells[i]), m.centre(cells[i + 1]), 2.0));
  }
  return least;
}

// keep_path_clearance (the costmap's rule): the curve comes no nearer an obstacle than the path
// itself does (up to the given clearance), so it crosses no higher inflation cost; without it,
// curves cut corners below the path's least clearance on some of these maps.
TEST(Smoother, KeepsThePathsOwnClearanceWhenAsked) {
  std::mt19937_64 rng(5);
  int paths = 0, cut_without = 0, fallbacks = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Grid raw = test::random_grid(rng, 40, 40, 0.05 + 0.01 * (trial % 4), trial % 2 == 0);
    const Grid g = inflate(raw, 1.5);
    if (g.count_blocked() == g.cell_count()) continue;
    auto planner = plan::make_planner("astar", g);
    const Cell s = test::random_free_cell(rng, g), t = test::random_free_cell(rng, g);
    const plan::PlanResult p = planner->plan({s, t, {}, {}});
    if (!p.ok() || p.waypoints.size() < 3) continue;
    const ClearanceMap m(raw, 0.1);
    const double path = path_clearance(p.waypoints, m);
    SmoothOptions o;
    o.radius = 0.15;
    const SmoothResult plain = smooth_path(p.waypoints, m, o);
    cut_without += plain.min_clearance < std::min(path, 0.5) - 1e-6;
    o.keep_path_clearance = 0.5;
    const SmoothResult kept = smooth_path(p.waypoints, m, o);
    ++paths;
    fallbacks += kept.fallback;
    const double want = std::max(o.radius, std::min(path, o.keep_path_clearance));
    ASSERT_GE(kept.min_clearance, want - 1e-6) << "trial " << trial;
    ASSERT_GE(dense_min_clearance(kept, m), want - 1e-6) << "trial " << trial;
  }
  EXPECT_GT(paths, 100);
  EXPECT_GT(cut_without, 0);  // the option changes something
  EXPECT_LT(fallbacks, paths / 4);
  std::printf(
      "%d paths, %d cut below the path's clearance without the option, %d polyline fallbacks with it\n",
      paths, cut_without, fallbacks);
}

TEST(Smoother, RejectsBadInput) {
  const Grid g{5, 5};
  const ClearanceMap m(g, 1.0);
  EXPECT_THROW(smooth_path({}, m), std::invalid_argument);
  SmoothOptions o;
  o.sample_spacing = 0.0;
  EXPECT_THROW(smooth_path({{0, 0}, {4, 4}}, m, o), std::invalid_argument);
  o = {};
  o.radius = NAN;
  EXPECT_THROW(smooth_path({{0, 0}, {4, 4}}, m, o), std::invalid_argument);
  o = {};
  o.keep_path_clearance = -1.0;
  EXPECT_THROW(smooth_path({{0, 0}, {4, 4}}, m, o), std::invalid_argument);
  const SmoothResult one = smooth_path({{2, 2}}, m);
  EXPECT_EQ(one.samples.size(), 1u);
}

}  // namespace
}  // namespace gridnav::smooth
