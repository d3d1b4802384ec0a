#include "gridnav/core/distance_field.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "../support/test_maps.hpp"

namespace gridnav {
namespace {

// Brute force: the least squared centre distance to a blocked cell (or the border ring).
int64_t brute_squared(const Grid& g, int32_t x, int32_t y, bool border) {
  int64_t best = INT64_MAX;
  const int32_t lo = border ? -1 : 0;
  for (int32_t oy = lo; oy < g.height() - lo; ++oy) {
    for (int32_t ox = lo; ox < g.width() - lo; ++ox) {
      if (!g.blocked(ox, oy)) continue;
      const int64_t d = int64_t(ox - x) * (ox - x) + int64_t(oy - y) * (oy - y);
      best = std::min(best, d);
    }
  }
  return best;
}

TEST(DistanceField, MatchesBruteForceOnRandomGrids) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 60; ++trial) {
    std::uniform_int_distribution<int32_t> side(1, 40);
    std::uniform_real_distribution<double> dens(0.0, 0.4);
    const Grid g = test::random_grid(rng, side(rng), side(rng), dens(rng));
    for (const bool border : {false, true}) {
      const DistanceField f(g, border);
      for (int32_t y = 0; y < g.height(); ++y) {
        for (int32_t x = 0; x < g.width(); ++x) {
          const int64_t b = brute_squared(g, x, y, border);
          if (b == INT64_MAX) {
            ASSERT_TRUE(std::isinf(f.distance(x, y)));
          } else {
            ASSERT_EQ(f.squared(x, y), b) << "trial " << trial << " at " << x << "," << y;
            const Cell s = f.nearest(x, y);
            ASSERT_TRUE(border ? (s.x >= -1 && s.y >= -1 && s.x <= g.width() && s.y <= g.height())
                               : g.in_bounds(s));
            ASSERT_TRUE(g.blocked(s));  // outside the map reads blocked
            ASSERT_EQ(int64_t(s.x - x) * (s.x - x) + int64_t(s.y - y) * (s.y - y), b);
            ASSERT_FLOAT_EQ(f.distance(x, y), float(std::sqrt(double(b))));
          }
        }
      }
    }
  }
}

TEST(DistanceField, WithoutNearestCellsTheSameDistances) {
  std::mt19937_64 rng(23);
  for (int trial = 0; trial < 20; ++trial) {
    const Grid g = test::random_grid(rng, 31, 17, 0.1);
    for (const bool border : {false, true}) {
      const DistanceField a(g, border), b(g, border, false);
      EXPECT_EQ(a.distances(), b.distances());
      for (int32_t y = 0; y < g.height(); ++y)
        for (int32_t x = 0; x < g.width(); ++x) ASSERT_EQ(a.squared(x, y), b.squared(x, y));
    }
  }
}

TEST(DistanceField, ZeroOnObstaclesAndOutside) {
  const Grid g = test::grid_from_rows({"...", ".#.", "..."});
  const DistanceField f(g);
  EXPECT_EQ(f.distance(1, 1), 0.0f);
  EXPECT_EQ(f.distance(0, 1), 1.0f);
  EXPECT_FLOAT_EQ(f.distance(0, 0), std::sqrt(2.0f));
  EXPECT_EQ(f.distance(-1, 0), 0.0f);
}

TEST(Inflate, BlocksCellsWithinTheRadius) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 40; ++trial) {
    const Grid g = test::random_grid(rng, 25, 20, 0.05);
    for (const double r : {0.0, 1.0, 1.5, 2.0, 2.9}) {
      const Grid inflated = inflate(g, r);
      for (int32_t y = 0; y < g.height(); ++y) {
        for (int32_t x = 0; x < g.width(); ++x) {
          const int64_t b = brute_squared(g, x, y, false);
          ASSERT_EQ(inflated.blocked(x, y), b != INT64_MAX && double(b) <= r * r)
              << "r " << r << " at " << x << "," << y;
        }
      }
    }
  }
}

TEST(Inflate, MatchesBruteForceOnRandomGridsWithAndWithoutTheBorder) {
  // Every size from a single cell, dense and sparse, radii on and between the integers' roots.
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 80; ++trial) {
    std::uniform_int_distribution<int32_t> side(1, 30);
    std::uniform_real_distribution<double> dens(0.0, trial % 4 == 0 ? 0.02 : 0.4);
    const Grid g = test::random_grid(rng, side(rng), side(rng), dens(rng));
    for (const bool border : {false, true}) {
      for (const double r : {0.0, 0.5, 1.0, std::sqrt(2.0), 2.2, 3.0, 5.5, 40.0}) {
        const Grid inflated = inflate(g, r, border);
        for (int32_t y = 0; y < g.height(); ++y) {
          for (int32_t x = 0; x < g.width(); ++x) {
            const int64_t b = brute_squared(g, x, y, border);
            ASSERT_EQ(inflated.blocked(x, y), b != INT64_MAX && double(b) <= r * r + 1e-9)
                << "trial " << trial << " border " << border << " r " << r << " at " << x << "," << y;
          }
        }
      }
    }
  }
}

TEST(Inflate, AMapWithoutObstaclesStaysFreeAtAnyRadius) {
  const Grid g{7, 5};
  EXPECT_EQ(inflate(g, 1e9).count_blocked(), 0);
  EXPECT_EQ(inflate(g, 1e9, true).count_blocked(), 35);  // the border reaches every cell
}

TEST(Inflate, SquareWindowMatchesTheBarnCspace) {
  std::mt19937_64 rng(6);
  const Grid g = test::random_grid(rng, 30, 30, 0.1);
  const Grid s = inflate_square(g, 2);
  for (int32_t y = 0; y < 30; ++y) {
    for (int32_t x = 0; x < 30; ++x) {
      bool any = false;
      for (int32_t dy = -2; dy <= 2; ++dy) {
        for (int32_t dx = -2; dx <= 2; ++dx)
          any = any || (g.in_bounds(x + dx, y + dy) && g.blocked(x + dx, y + dy));
      }
      ASSERT_EQ(s.blocked(x, y), any);
    }
  }
}

TEST(Inflate, SquareWindowWithTheBorderAsObstacle) {
  std::mt19937_64 rng(7);
  const Grid g = test::random_grid(rng, 17, 11, 0.05);
  for (int32_t k = 0; k <= 3; ++k) {
    const Grid s = inflate_square(g, k, true);
    for (int32_t y = 0; y < g.height(); ++y) {
      for (int32_t x = 0; x < g.width(); ++x) {
        bool any = false;  // outside the grid reads blocked
        for (int32_t dy = -k; dy <= k; ++dy) {
          for (int32_t dx = -k; dx <= k; ++dx)
            any = any || !g.in_bounds(x + dx, y + dy) || g.blocked(x + dx, y + dy);
        }
        ASSERT_EQ(s.blocked(x, y), any) << "k " << k << " at " << x << "," << y;
      }
    }
  }
}

TEST(Inflate, RejectsBadRadius) {
  const Grid g{4, 4};
  EXPECT_THROW(inflate(g, -1.0), std::invalid_argument);
  EXPECT_THROW(inflate(g, std::nan("")), std::invalid_argument);
  EXPECT_THROW(inflate(g, INFINITY), std::invalid_argument);
}

TEST(Inflate, DiscOfRadiusTwo) {
  Grid g{7, 7};
  g.set_blocked(3, 3, true);
  const Grid i = inflate(g, 2.0);
  EXPECT_TRUE(i.blocked(3, 1));
  EXPECT_TRUE(i.blocked(4, 4));   // sqrt 2
  EXPECT_FALSE(i.blocked(5, 4));  // sqrt 5 > 2
  EXPECT_EQ(i.count_blocked(), 13);
}

}  // namespace
}  // namespace gridnav

namespace gridnav {
namespace {

TEST(Inflate, UpdatedCellByCellEqualsInflatingAgain) {
  // Obstacles revealed one at a time in random order (the navigator's planning grid): the grid
  // updated with inflate_add / inflate_square_add is the inflation of the grid so far, exactly,
  // for radii on, just below and just above whole cells, with and without the border.
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 30; ++trial) {
    const int32_t w = 6 + trial * 3 % 29, h = 4 + trial * 7 % 23;
    const Grid truth = test::random_grid(rng, w, h, 0.04 + 0.02 * (trial % 5), trial % 2 == 0);
    const double radius =
        std::array<double, 5>{0.0, 1.0, 1.4142135623730951, 2.0 - 1e-12, 2.5}[size_t(trial % 5)];
    const int32_t k = trial % 4;
    const bool border = trial % 3 == 0;
    const std::vector<Cell> hidden = test::shuffled_obstacles(truth, rng);
    Grid known(w, h);
    Grid disc = inflate(known, radius, border), square = inflate_square(known, k, border);
    for (const Cell& c : hidden) {
      known.set_blocked(c.x, c.y, true);
      inflate_add(disc, c, radius);
      inflate_square_add(square, c, k);
      ASSERT_TRUE(disc == inflate(known, radius, border)) << "trial " << trial;
      ASSERT_TRUE(square == inflate_square(known, k, border)) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace gridnav
