#include "gridnav/smooth/bspline.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace gridnav::smooth {
namespace {

// Plain Cox-de Boor recursion, the definition, for N_{i,p}(u).
double cox_de_boor(const std::vector<double>& k, size_t i, int p, double u) {
  if (p == 0) {
    // Half-open spans, except that the last non-empty span is closed at u = 1.
    if (k[i] <= u && u < k[i + 1]) return 1.0;
    return u == 1.0 && k[i] < 1.0 && k[i + 1] == 1.0 ? 1.0 : 0.0;
  }
  double a = 0.0, b = 0.0;
  if (k[i + size_t(p)] > k[i]) a = (u - k[i]) / (k[i + size_t(p)] - k[i]) * cox_de_boor(k, i, p - 1, u);
  if (k[i + size_t(p) + 1] > k[i + 1]) {
    b = (k[i + size_t(p) + 1] - u) / (k[i + size_t(p) + 1] - k[i + 1]) * cox_de_boor(k, i + 1, p - 1, u);
  }
  return a + b;
}

std::vector<Point2D> random_points(std::mt19937_64& rng, size_t n) {
  std::uniform_real_distribution<double> d(-10.0, 10.0);
  std::vector<Point2D> v(n);
  for (auto& p : v) p = {d(rng), d(rng)};
  return v;
}

TEST(BSpline, ClampedUniformKnots) {
  const BSpline c({{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 0}, {5, 0}});
  EXPECT_EQ(c.degree(), 3);
  const std::vector<double> want{0, 0, 0, 0, 1.0 / 3, 2.0 / 3, 1, 1, 1, 1};
  ASSERT_EQ(c.knots().size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(c.knots()[i], want[i], 1e-15);
  EXPECT_EQ(BSpline({{0, 0}, {1, 1}}).degree(), 1);
  EXPECT_EQ(BSpline({{0, 0}, {1, 1}, {2, 0}}).degree(), 2);
  EXPECT_THROW(BSpline({{0, 0}}), std::invalid_argument);
  EXPECT_THROW(BSpline({{0, 0}, {NAN, 1}}), std::invalid_argument);
}

TEST(BSpline, CurveMatchesTheCoxDeBoorDefinition) {
  std::mt19937_64 rng(2);
  for (size_t n : {2u, 3u, 4u, 5u, 9u, 20u}) {
    const auto pts = random_points(rng, n);
    const BSpline c(pts);
    for (int k = 0; k <= 200; ++k) {
      const double u = k / 200.0;
      Point2D want{0, 0};
      double sum = 0.0;
      for (size_t i = 0; i < n; ++i) {
        const double b = cox_de_boor(c.knots(), i, c.degree(), u);
        want.x += b * pts[i].x;
        want.y += b * pts[i].y;
        sum += b;
      }
      EXPECT_NEAR(sum, 1.0, 1e-12);  // partition of unity
      const Point2D got = c.point(u);
      ASSERT_NEAR(got.x, want.x, 1e-9) << "n " << n << " u " << u;
      ASSERT_NEAR(got.y, want.y, 1e-9) << "n " << n << " u " << u;
    }
    EXPECT_NEAR(c.point(0.0).x, pts.front().x, 1e-12);  // endpoints interpolated
    EXPECT_NEAR(c.point(1.0).y, pts.back().y, 1e-12);
  }
}

TEST(BSpline, DerivativesMatchFiniteDifferences) {
  std::mt19937_64 rng(3);
  const BSpline c(random_points(rng, 12));
  const double h = 1e-6;
  for (int k = 1; k < 100; ++k) {
    const double u = k / 100.0 + 0.003;  // away from knots
    const Point2D a = c.point(u - h), b = c.point(u + h);
    const Point2D d = c.derivative(u);
    EXPECT_NEAR(d.x, (b.x - a.x) / (2 * h), 1e-4 * (1 + std::abs(d.x)));
    const Point2D da = c.derivative(u - h), db = c.derivative(u + h);
    const Point2D dd = c.second_derivative(u);
    EXPECT_NEAR(dd.y, (db.y - da.y) / (2 * h), 1e-3 * (1 + std::abs(dd.y)));
  }
}

TEST(BSpline, CubicIsC2AtInteriorKnots) {
  std::mt19937_64 rng(4);
  const BSpline c(random_points(rng, 10));
  for (size_t i = 4; i + 4 < c.knots().size(); ++i) {
    const double u = c.knots()[i], e = 1e-9;
    const Point2D l1 = c.derivative(u - e), r1 = c.derivative(u + e);
    const Point2D l2 = c.second_derivative(u - e), r2 = c.second_derivative(u + e);
    EXPECT_NEAR(l1.x, r1.x, 1e-5);
    EXPECT_NEAR(l1.y, r1.y, 1e-5);
    EXPECT_NEAR(l2.x, r2.x, 1e-4 * (1 + std::abs(l2.x)));  // second derivative continuous
    EXPECT_NEAR(l2.y, r2.y, 1e-4 * (1 + std::abs(l2.y)));
  }
}

TEST(BSpline, CurvatureOfACircleLikeCurve) {
  // Control points on a large circle: the curvature sign is positive (left turn).
  std::vector<Point2D> pts;
  for (int i = 0; i <= 24; ++i) pts.push_back({10 * std::cos(i * 0.1), 10 * std::sin(i * 0.1)});
  const BSpline c(pts);
  for (double u = 0.2; u < 0.8; u += 0.05) {
    EXPECT_NEAR(c.curvature(u), 0.1, 0.01);
    EXPECT_GT(c.curvature(u), 0.0);
  }
  const BSpline line({{0, 0}, {1, 1}, {2, 2}, {3, 3}});
  EXPECT_NEAR(line.curvature(0.5), 0.0, 1e-12);
  EXPECT_NEAR(line.heading(0.5), M_PI / 4, 1e-12);
}

TEST(BSpline, InterpolatingPassesThroughEveryPoint) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> step(0.2, 2.0), turn(-1.5, 1.5);
  for (const size_t count : {2u, 3u, 4u, 5u, 12u, 200u}) {
    std::vector<Point2D> q{{0.0, 0.0}};
    double heading = 0.0;
    while (q.size() < count) {
      heading += turn(rng);
      const double d = step(rng);
      q.push_back({q.back().x + d * std::cos(heading), q.back().y + d * std::sin(heading)});
    }
    const BSpline c = interpolating(q);
    EXPECT_EQ(c.degree(), int(std::min<size_t>(3, count - 1)));
    const std::vector<double> u = chord_parameters(q);
    ASSERT_EQ(u.size(), q.size());
    EXPECT_EQ(u.front(), 0.0);
    EXPECT_EQ(u.back(), 1.0);
    for (size_t k = 0; k < q.size(); ++k) {
      const Point2D p = c.point(u[k]);
      EXPECT_LT(std::hypot(p.x - q[k].x, p.y - q[k].y), 1e-9) << count << " points, point " << k;
    }
    EXPECT_EQ(c.control().front().x, q.front().x);  // the end control points are the end points
    EXPECT_EQ(c.control().back().y, q.back().y);
  }
  EXPECT_THROW(interpolating({{0, 0}}), std::invalid_argument);
  EXPECT_THROW(interpolating({{0, 0}, {0, 0}, {1, 0}}), std::invalid_argument);  // coinciding
  EXPECT_THROW(interpolating({{0, 0}, {NAN, 0}}), std::invalid_argument);
}

TEST(BSpline, ItsOwnKnotsAreChecked) {
  const std::vector<Point2D> p{{0, 0}, {1, 0}, {2, 1}, {3, 0}};
  EXPECT_NO_THROW(BSpline(p, {0, 0, 0, 0, 1, 1, 1, 1}, 3));
  EXPECT_THROW(BSpline(p, {0, 0, 0, 1, 1, 1, 1}, 3), std::invalid_argument);       // too few
  EXPECT_THROW(BSpline(p, {0, 0, 0, 0.5, 1, 1, 1, 1}, 3), std::invalid_argument);  // not clamped
  EXPECT_THROW(BSpline({{0, 0}, {1, 0}, {2, 1}, {3, 0}, {4, 0}}, {0, 0, 0, 0, 0.6, 0.4, 1, 1, 1, 1}, 3),
               std::invalid_argument);  // decreasing
}

}  // namespace
}  // namespace gridnav::smooth
