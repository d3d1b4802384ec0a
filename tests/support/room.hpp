#pragma once
// A 20 x 10 m room of 0.5 m cells with a block in its middle; the robot drives round it from
// (2, 5) to (18, 5). For the report tests (pictures, the replay page).
#include <string>

#include "gridnav/config/scenario.hpp"

namespace gridnav::test {

inline config::Scenario room_scenario(const std::string& name = "room") {
  config::Scenario s;
  s.name = name;
  s.world.truth = Grid{40, 20};
  for (int32_t y = 6; y < 14; ++y) {
    for (int32_t x = 18; x < 22; ++x) s.world.truth.set_blocked(x, y, true);
  }
  s.world.known = s.world.truth;
  s.world.resolution = 0.5;
  s.episode = {{2.0, 5.0, 0.0}, {18.0, 5.0}, 120.0, 0.5, true};
  return s;
}

}  // namespace gridnav::test
