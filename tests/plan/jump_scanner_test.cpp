// The block-based jump and JPS+'s precomputed one against a cell-by-cell reference of SPEC 2.1.
#include "jump_scanner.hpp"
#include "jump_table.hpp"

#include <gtest/gtest.h>

#include <random>

#include "../support/test_maps.hpp"

namespace gridnav::plan::detail {
namespace {

bool free_cell(const Grid& g, int32_t x, int32_t y) { return !g.blocked(x, y); }

bool reference_straight(const Grid& g, Cell c, int dx, int dy, Cell target, Cell& out) {
  for (;;) {
    const Cell n{c.x + dx, c.y + dy};
    if (!free_cell(g, n.x, n.y)) return false;
    if (n == target) {
      out = n;
      return true;
    }
    // Side cells (ox, oy) and (-ox, -oy): forced when free beside n but blocked beside c.
    const int ox = dy, oy = dx;
    if ((free_cell(g, n.x + ox, n.y + oy) && !free_cell(g, c.x + ox, c.y + oy)) ||
        (free_cell(g, n.x - ox, n.y - oy) && !free_cell(g, c.x - ox, c.y - oy))) {
      out = n;
      return true;
    }
    c = n;
  }
}

bool reference_jump(const Grid& g, Cell c, int dx, int dy, Cell target, Cell& out) {
  if (dx == 0 || dy == 0) return reference_straight(g, c, dx, dy, target, out);
  Cell found;
  for (;;) {
    if (!free_cell(g, c.x + dx, c.y) || !free_cell(g, c.x, c.y + dy) || !free_cell(g, c.x + dx, c.y + dy)) {
      return false;
    }
    c = {c.x + dx, c.y + dy};
    if (c == target || reference_straight(g, c, dx, 0, target, found) ||
        reference_straight(g, c, 0, dy, target, found)) {
      out = c;
      return true;
    }
  }
}

TEST(JumpScanner, MatchesTheCellByCellReference) {
  std::mt19937_64 rng(42);
  int64_t jumps = 0, found_count = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::uniform_int_distribution<int32_t> side(1, 200);
    std::uniform_real_distribution<double> dens(0.0, 0.5);
    const int32_t w = side(rng), h = trial % 4 == 0 ? side(rng) % 8 + 1 : side(rng);
    const Grid g = test::random_grid(rng, w, h, dens(rng), trial % 3 == 0);
    if (g.count_blocked() == g.cell_count()) continue;
    const JumpScanner scanner(g);
    for (int q = 0; q < 40; ++q) {
      const Cell from = test::random_free_cell(rng, g);
      // A target on the same row or column half of the time, to test the goal check.
      Cell target = test::random_free_cell(rng, g);
      if (q % 2 == 0) target.y = from.y;
      if (q % 4 == 1) target.x = from.x;
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          if (dx == 0 && dy == 0) continue;
          Cell a{-9, -9}, b{-9, -9};
          int64_t scanned = 0;
          const bool got = scanner.jump(from, dx, dy, target, a, scanned);
          const bool want = reference_jump(g, from, dx, dy, target, b);
          ASSERT_EQ(got, want) << "trial " << trial << " from " << from.x << "," << from.y << " dir " << dx
                               << "," << dy;
          if (want) {
            ASSERT_EQ(a, b) << "trial " << trial << " from " << from.x << "," << from.y << " dir " << dx
                            << "," << dy;
          }
          ++jumps;
          found_count += want;
        }
      }
    }
  }
  EXPECT_GT(jumps, 50000);
  EXPECT_GT(found_count, jumps / 10);  // the comparison covered both outcomes
}

TEST(JumpTable, AnswersAsTheScannerDoes) {
  // Every direction from random cells of random maps, targets on the line, the diagonal's row or
  // column and elsewhere: the same answer and the same jump point (and no cell scanned).
  std::mt19937_64 rng(7);
  int64_t jumps = 0, found_count = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::uniform_int_distribution<int32_t> side(1, 150);
    std::uniform_real_distribution<double> dens(0.0, 0.5);
    const int32_t w = side(rng), h = trial % 4 == 0 ? side(rng) % 8 + 1 : side(rng);
    const Grid g = test::random_grid(rng, w, h, dens(rng), trial % 3 == 0);
    if (g.count_blocked() == g.cell_count()) continue;
    const JumpScanner scanner(g);
    const JumpTable table(g);
    EXPECT_EQ(table.revision(), g.revision());
    for (int q = 0; q < 60; ++q) {
      const Cell from = test::random_free_cell(rng, g);
      Cell target = test::random_free_cell(rng, g);
      if (q % 3 == 0) target.y = from.y;
      if (q % 3 == 1) target.x = from.x;
      if (q % 5 == 2) target = {-5, -5};  // no target in reach
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          if (dx == 0 && dy == 0) continue;
          Cell a{-9, -9}, b{-9, -9};
          int64_t sa = 0, sb = 0;
          const bool want = scanner.jump(from, dx, dy, target, a, sa);
          const bool got = table.jump(from, dx, dy, target, b, sb);
          const auto where = [&] {
            return "trial " + std::to_string(trial) + " from " + std::to_string(from.x) + "," +
                   std::to_string(from.y) + " dir " + std::to_string(dx) + "," + std::to_string(dy) +
                   " target " + std::to_string(target.x) + "," + std::to_string(target.y);
          };
          ASSERT_EQ(got, want) << where();
          if (want) {
            ASSERT_EQ(b, a) << where();
          }
          ASSERT_EQ(sb, 0) << where();
          ++jumps;
          found_count += want;
        }
      }
    }
  }
  EXPECT_GT(jumps, 50000);
  EXPECT_GT(found_count, jumps / 10);
}

TEST(JumpScanner, LongRowsCrossWordBoundaries) {
  Grid g{300, 3};
  g.set_blocked(129, 2, true);  // forced neighbour for an east scan at x = 130 on row 1
  const JumpScanner scanner(g);
  Cell out;
  int64_t scanned = 0;
  ASSERT_TRUE(scanner.jump({0, 1}, 1, 0, {-5, -5}, out, scanned));
  EXPECT_EQ(out, (Cell{130, 1}));
  EXPECT_EQ(scanned, 130);
  ASSERT_TRUE(scanner.jump({299, 1}, -1, 0, {-5, -5}, out, scanned));
  EXPECT_EQ(out, (Cell{128, 1}));
  EXPECT_FALSE(scanner.jump({0, 0}, 1, 0, {-5, -5}, out, scanned));  // row 0: no forced cell
}

}  // namespace
}  // namespace gridnav::plan::detail
