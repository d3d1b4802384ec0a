#include "gridnav/core/grid.hpp"

#include <gtest/gtest.h>

namespace gridnav {
TEST(Grid, OutsideIsBlocked) {
  Grid g(3, 2);
  EXPECT_FALSE(g.blocked(0, 0));
  EXPECT_TRUE(g.blocked(-1, 0));
  EXPECT_TRUE(g.blocked(3, 1));
  EXPECT_TRUE(g.blocked(0, 2));
}
}  // namespace gridnav
