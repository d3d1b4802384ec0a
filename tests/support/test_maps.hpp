#pragma once
// Small maps built in code, and random maps, for the tests.
#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "gridnav/core/grid.hpp"

namespace gridnav::test {

/// Rows as drawn (top row first): '#' blocked, anything else free.
inline Grid grid_from_rows(const std::vector<std::string>& rows) {
  Grid g{int32_t(rows.front().size()), int32_t(rows.size())};
  for (size_t r = 0; r < rows.size(); ++r) {
    for (size_t x = 0; x < rows[r].size(); ++x) {
      if (rows[r][x] == '#') g.set_blocked(int32_t(x), int32_t(rows.size() - 1 - r), true);
    }
  }
  return g;
}

/// A random map: each cell blocked with probability `density`; rectangles too when `rooms`.
inline Grid random_grid(std::mt19937_64& rng, int32_t w, int32_t h, double density, bool rooms = false) {
  Grid g{w, h};
  std::bernoulli_distribution blocked(density);
  for (int32_t y = 0; y < h; ++y) {
    for (int32_t x = 0; x < w; ++x) g.set_blocked(x, y, blocked(rng));
  }
  if (rooms) {
    std::uniform_int_distribution<int32_t> px(0, w - 1), py(0, h - 1), len(1, std::max(2, w / 2));
    for (int k = 0; k < 4; ++k) {
      const int32_t x0 = px(rng), y0 = py(rng), lx = len(rng), ly = len(rng) / 4 + 1;
      for (int32_t y = y0; y < std::min(h, y0 + ly); ++y) {
        for (int32_t x = x0; x < std::min(w, x0 + lx); ++x) g.set_blocked(x, y, true);
      }
    }
  }
  return g;
}

/// The blocked cells of `g` in a random order: the order a sensor might reveal them in.
inline std::vector<Cell> shuffled_obstacles(const Grid& g, std::mt19937_64& rng) {
  std::vector<Cell> out;
  for (int32_t y = 0; y < g.height(); ++y) {
    for (int32_t x = 0; x < g.width(); ++x) {
      if (g.blocked(x, y)) out.push_back({x, y});
    }
  }
  std::shuffle(out.begin(), out.end(), rng);
  return out;
}

/// A uniformly drawn free cell (the grid must have one).
inline Cell random_free_cell(std::mt19937_64& rng, const Grid& g) {
  std::uniform_int_distribution<int32_t> px(0, g.width() - 1), py(0, g.height() - 1);
  for (;;) {
    const Cell c{px(rng), py(rng)};
    if (!g.blocked(c)) return c;
  }
}

}  // namespace gridnav::test
