#include "gridnav/core/clearance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "../support/test_maps.hpp"

namespace gridnav {
namespace {

double brute(const Grid& g, double res, Point2D origin, Point2D p) {
  double best = 1e300;
  for (int32_t y = 0; y < g.height(); ++y) {
    for (int32_t x = 0; x < g.width(); ++x) {
      if (!g.blocked(x, y)) continue;
      best =
          std::min(best, std::hypot(p.x - (origin.x + (x + 0.5) * res), p.y - (origin.y + (y + 0.5) * res)));
    }
  }
  return best;
}

TEST(ClearanceMap, ExactAtContinuousPoints) {
  std::mt19937_64 rng(8);
  for (int trial = 0; trial < 40; ++trial) {
    const Grid g = test::random_grid(rng, 5 + trial, 4 + trial / 2, 0.02 + 0.01 * (trial % 10));
    if (g.count_blocked() == 0) continue;
    const double res = trial % 2 ? 0.15 : 1.0;
    const Point2D origin{trial % 3 ? -1.5 : 0.0, 2.0};
    const ClearanceMap m(g, res, origin);
    std::uniform_real_distribution<double> ux(0.0, g.width() * res), uy(0.0, g.height() * res);
    for (int k = 0; k < 200; ++k) {
      const Point2D p{origin.x + ux(rng), origin.y + uy(rng)};
      const double want = brute(g, res, origin, p);
      ASSERT_NEAR(m.clearance(p), want, 1e-9) << "trial " << trial;
      double lo = 0, hi = 0;
      m.bounds(p, lo, hi);
      ASSERT_LE(lo, want + 1e-9);
      ASSERT_GE(hi, want - 1e-9);
      const double capped = m.clearance(p, 0.5 * res);
      ASSERT_TRUE(std::abs(capped - want) < 1e-9 || (capped >= 0.5 * res && want >= capped - 1e-9));
    }
  }
}

TEST(ClearanceMap, EstimateIsCloseAndNeverBelow) {
  std::mt19937_64 rng(21);
  double worst = 0.0;
  for (int trial = 0; trial < 60; ++trial) {
    const Grid g = test::random_grid(rng, 30, 30, 0.02 + 0.02 * (trial % 8), trial % 2 == 0);
    if (g.count_blocked() == 0) continue;
    const ClearanceMap m(g, 1.0);
    const ClearanceEstimator fast(m);
    std::uniform_real_distribution<double> u(0.0, 30.0);
    for (int k = 0; k < 2000; ++k) {
      const Point2D p{u(rng), u(rng)};
      const double exact = m.clearance(p), est = m.estimate(p);
      ASSERT_EQ(fast(p), est);
      ASSERT_GE(est, exact - 1e-12);
      worst = std::max(worst, est - exact);
    }
  }
  std::printf("estimate - exact: at most %.5f cell\n", worst);
  EXPECT_LT(worst, 1e-9);
  // Maps that are not square, with their origin and cells of another size (a BARN-like 94 x 30,
  // edges and the bases beyond them included): the estimator's lists give estimate() exactly.
  for (int trial = 0; trial < 20; ++trial) {
    const int32_t w = 5 + trial * 5, h = 3 + (trial * 7) % 31;
    const Grid g = test::random_grid(rng, w, h, 0.03 + 0.01 * (trial % 5), trial % 3 == 0);
    if (g.count_blocked() == 0) continue;
    const ClearanceMap m(g, 0.15, {-1.0, 2.0});
    const ClearanceEstimator fast(m);
    std::uniform_real_distribution<double> ux(-1.1, -1.0 + 0.15 * w + 0.1), uy(1.9, 2.0 + 0.15 * h + 0.1);
    for (int k = 0; k < 2000; ++k) {
      const Point2D p{ux(rng), uy(rng)};
      ASSERT_EQ(fast(p), m.estimate(p)) << w << " x " << h;
    }
  }
}

TEST(ClearanceMap, OutsideIsZeroAndEmptyIsFar) {
  Grid g{4, 4};
  EXPECT_GT(ClearanceMap(g, 1.0).clearance({2.0, 2.0}), 1e100);
  g.set_blocked(0, 0, true);
  const ClearanceMap m(g, 0.5, {1.0, 1.0});
  EXPECT_EQ(m.clearance({0.0, 0.0}), 0.0);
  EXPECT_NEAR(m.clearance({1.25, 1.25}), 0.0, 1e-12);  // the centre of (0, 0)
  EXPECT_NEAR(m.clearance({1.25, 2.25}), 1.0, 1e-12);
  EXPECT_EQ(m.cell_at({1.6, 1.1}), (Cell{1, 0}));
  EXPECT_THROW(ClearanceMap(g, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace gridnav

namespace gridnav {
namespace {

TEST(ClearanceMap, ObstaclesAddedInPlaceEqualAMapMadeAnew) {
  // Random maps (with and without the border, with and without nearest cells), their obstacles
  // revealed in random order a few at a time: after every update the field has a fresh field's
  // distances and nearest cells exactly, the changed cells are those that moved, and the
  // estimator updated from them has a full build's lists.
  std::mt19937_64 rng(17);
  int64_t changed_total = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int32_t w = 6 + trial % 11 * 9, h = 4 + trial * 13 % 41;
    const Grid truth = test::random_grid(rng, w, h, 0.04 + 0.04 * (trial % 5), trial % 2 == 0);
    const std::vector<Cell> hidden = test::shuffled_obstacles(truth, rng);
    Grid known(w, h);
    const bool border = trial % 3 != 0;
    ClearanceMap map(known, 0.2, Point2D{1.0, -2.0}, border);
    ClearanceEstimator estimate(map);
    DistanceField plain(known, border, false);  // distances only
    size_t at = 0;
    while (at < hidden.size()) {
      std::vector<Cell> batch;
      const size_t n = 1 + rng() % 7;
      for (size_t k = 0; k < n && at < hidden.size(); ++k, ++at) batch.push_back(hidden[at]);
      if (rng() % 4 == 0) batch.push_back(batch.front());  // a cell named twice, or already blocked
      const DistanceField before = map.field();
      const std::vector<Cell> changed = map.add_obstacles(batch);
      for (const Cell& c : batch) known.set_blocked(c, true);
      plain.add_obstacles(known, batch);
      const DistanceField fresh(known, border);
      const DistanceField fresh_plain(known, border, false);
      ASSERT_EQ(map.grid(), known);
      size_t moved = 0;
      for (int32_t y = 0; y < h; ++y) {
        for (int32_t x = 0; x < w; ++x) {
          ASSERT_EQ(map.field().squared(x, y), fresh.squared(x, y)) << "trial " << trial << " at " << at;
          ASSERT_EQ(map.field().distance(x, y), fresh.distance(x, y));
          ASSERT_EQ(map.field().nearest(x, y), fresh.nearest(x, y)) << "trial " << trial << " at " << at;
          ASSERT_EQ(plain.squared(x, y), fresh_plain.squared(x, y));
          moved += before.squared(x, y) != fresh.squared(x, y) || before.nearest(x, y) != fresh.nearest(x, y);
        }
      }
      ASSERT_EQ(changed.size(), moved) << "trial " << trial;
      estimate.update(map, changed);
      const ClearanceEstimator built(map);
      ASSERT_TRUE(estimate == built) << "trial " << trial << " after " << at;
      for (int k = 0; k < 8; ++k) {  // its rows moved about in memory, the answers the same
        const Point2D p{1.0 + 0.2 * w * double(rng() % 1000) / 1000.0,
                        -2.0 + 0.2 * h * double(rng() % 1000) / 1000.0};
        ASSERT_EQ(estimate(p), built(p)) << "trial " << trial << " at (" << p.x << ", " << p.y << ")";
        ASSERT_NEAR(estimate(p), map.estimate(p), 1e-12);
      }
      changed_total += int64_t(changed.size());
    }
  }
  EXPECT_GT(changed_total, 1000);
}

}  // namespace
}  // namespace gridnav
