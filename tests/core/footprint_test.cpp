// Footprints: validation with messages, nav2's radii, and the distances against a brute force.
#include "gridnav/core/footprint.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace gridnav {
namespace {

// The Jackal's 0.508 x 0.430 m rectangle about its centre.
Footprint jackal() {
  return Footprint::polygon({{0.254, 0.215}, {-0.254, 0.215}, {-0.254, -0.215}, {0.254, -0.215}});
}

std::string error_of(std::vector<Point2D> v) {
  try {
    Footprint::polygon(std::move(v));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Footprint, RadiiAndOrientation) {
  const Footprint f = jackal();
  EXPECT_NEAR(f.inscribed_radius(), 0.215, 1e-12);
  EXPECT_NEAR(f.circumscribed_radius(), std::hypot(0.254, 0.215), 1e-12);
  // Given clockwise, kept counter-clockwise: positive area.
  double area2 = 0.0;
  const auto& v = f.vertices();
  for (size_t i = 0; i < v.size(); ++i) {
    const Point2D a = v[i], b = v[(i + 1) % v.size()];
    area2 += a.x * b.y - a.y * b.x;
  }
  EXPECT_NEAR(area2, 2.0 * 0.508 * 0.430, 1e-12);
  EXPECT_EQ(f.describe(), "polygon of 4 vertices (inscribed 0.215 m, circumscribed 0.3328 m)");
  EXPECT_EQ(Footprint::disc(0.3).describe(), "disc of radius 0.3 m");
}

TEST(Footprint, BadPolygonsAreRefusedWithWhatIsWrong) {
  EXPECT_EQ(error_of({{1, 0}, {0, 1}}), "footprint: a polygon needs at least 3 vertices, got 2");
  EXPECT_EQ(error_of({{1, 1}, {-1, -1}, {1, -1}, {-1, 1}}),
            "footprint: edges 0 ([1, 1] to [-1, -1]) and 2 ([1, -1] to [-1, 1]) cross: the polygon must not "
            "intersect itself");
  EXPECT_EQ(error_of({{1, 1}, {2, 2}, {3, 3}}), "footprint: edges 0 and 2 fold back onto each other");
  EXPECT_EQ(error_of({{1, 1}, {2, 1}, {2, 2}}),
            "footprint: the robot's centre (0, 0) must lie inside the polygon");
  EXPECT_EQ(error_of({{NAN, 1}, {-1, 1}, {0, -1}}), "footprint: vertex 0 must be finite and within 1000 m");
  EXPECT_THROW(Footprint::disc(0.0), std::invalid_argument);
  EXPECT_THROW(Footprint::disc(INFINITY), std::invalid_argument);
}

// The least distance from the polygon's boundary, sampled every 0.2 mm, to a point or a box,
// negative for a point inside: the brute force the exact distances must agree with.
double brute_point(const std::vector<Point2D>& p, Point2D q, bool in) {
  double d = INFINITY;
  for (size_t i = 0; i < p.size(); ++i) {
    const Point2D a = p[i], b = p[(i + 1) % p.size()];
    const int n = int(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / 2e-4));
    for (int k = 0; k <= n; ++k) {
      const double f = double(k) / n;
      d = std::min(d, std::hypot(a.x + f * (b.x - a.x) - q.x, a.y + f * (b.y - a.y) - q.y));
    }
  }
  return in ? -d : d;
}

TEST(Footprint, DistancesAgreeWithABruteForce) {
  // An L-shaped (not convex) outline, at random poses, against random points and boxes.
  const Footprint f =
      Footprint::polygon({{0.4, -0.2}, {0.4, 0.05}, {0.05, 0.05}, {0.05, 0.3}, {-0.3, 0.3}, {-0.3, -0.2}});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Point2D> placed;
  for (int trial = 0; trial < 200; ++trial) {
    const Pose2D pose{u(rng), u(rng), 3.0 * u(rng)};
    f.place(pose, placed);
    const Point2D q{pose.x + u(rng), pose.y + u(rng)};
    const double exact = polygon_point_distance(placed, q);
    EXPECT_NEAR(exact, brute_point(placed, q, exact < 0.0), 2e-4) << trial;
    EXPECT_NEAR(footprint_disc_gap(f, pose, q, 0.1), exact - 0.1, 1e-12);
    // A box: outside it the distance is the least over the box's boundary samples too.
    const Point2D half{0.05 + 0.2 * std::abs(u(rng)), 0.05 + 0.2 * std::abs(u(rng))};
    const double box = footprint_box_gap(f, pose, q, half);
    double brute = INFINITY;
    bool overlap = false;
    const int n = 200;
    for (int k = 0; k <= n && !overlap; ++k) {
      for (int side = 0; side < 4; ++side) {
        const double s = -1.0 + 2.0 * k / n;
        const Point2D b = side == 0   ? Point2D{q.x + s * half.x, q.y - half.y}
                          : side == 1 ? Point2D{q.x + s * half.x, q.y + half.y}
                          : side == 2 ? Point2D{q.x - half.x, q.y + s * half.y}
                                      : Point2D{q.x + half.x, q.y + s * half.y};
        const double d = polygon_point_distance(placed, b);
        overlap = overlap || d <= 0.0;
        brute = std::min(brute, d);
      }
    }
    if (overlap) {
      EXPECT_LE(box, 0.0) << trial;
    } else if (box > 0.0) {
      EXPECT_NEAR(box, brute, 2e-3) << trial;  // the box's boundary sampled at 1/200 of a side
    } else {
      // No sampled boundary point inside: the polygon lies within the box or grazes it.
      EXPECT_LT(brute, 2e-3) << trial;
    }
  }
}

TEST(Footprint, ADiscFootprintIsTheDiscGeometry) {
  const Footprint d = Footprint::disc(0.25);
  EXPECT_NEAR(footprint_disc_gap(d, {1, 1, 0.7}, {2, 1}, 0.1), 1.0 - 0.35, 1e-12);
  EXPECT_NEAR(footprint_box_gap(d, {0, 0, 0}, {1, 0}, {0.2, 0.2}), 0.8 - 0.25, 1e-12);
  // The centre inside the box: the nearer side (0.1 m) is the penetration, plus r.
  EXPECT_NEAR(footprint_box_gap(d, {0, 0, 0}, {0.1, 0}, {0.2, 0.2}), -0.1 - 0.25, 1e-12);
}

TEST(Footprint, ARotatedRectangleMeetsAWallAtItsCorner) {
  // The Jackal turned 45 degrees: its corner reaches its circumscribed radius along x.
  const Footprint f = jackal();
  const double yaw = std::atan2(0.215, 0.254);
  EXPECT_NEAR(footprint_disc_gap(f, {0, 0, -yaw}, {1.0, 0.0}, 0.0), 1.0 - f.circumscribed_radius(), 1e-12);
  EXPECT_NEAR(footprint_disc_gap(f, {0, 0, 0}, {1.0, 0.0}, 0.0), 1.0 - 0.254, 1e-12);
}

}  // namespace
}  // namespace gridnav
