#pragma once
// Randomized worlds of moving obstacles at rising density (DynaBARN-like: easy, medium, hard).
#include <cstdint>
#include <string>
#include <vector>

#include "gridnav/sim/episode.hpp"
#include "gridnav/sim/world.hpp"

namespace gridnav::sim {

struct DynamicLevel {
  std::string name;
  int movers = 0;
  double speed_min = 0.0, speed_max = 0.0;  // [m/s]
};

/// easy: 5 movers at 0.2-0.5 m/s; medium: 10 at 0.3-0.8 m/s; hard: 15 at 0.5-1.0 m/s.
const std::vector<DynamicLevel>& dynamic_levels();

struct DynamicCase {
  World world;
  EpisodeSpec spec;
};

/// A 20 m x 10 m floor (0.2 m cells, no static obstacle but the map edge), the robot from
/// (1, 5) facing +x to (19, 5), 60 s. The movers are discs (radius 0.2-0.4 m) or boxes
/// (half sizes 0.2-0.4 m) going back and forth along a segment of 3-10 m or round a triangle,
/// at a speed drawn from the level's range and a random phase; no route comes within 1.5 m of
/// the start or the goal. The same level and seed give the same case on every platform (the
/// draws use their own arithmetic, not std:: distributions).
DynamicCase make_dynamic_case(const DynamicLevel& level, uint64_t seed);

/// Every mover of the world started at a point of its route drawn uniformly (its phase, along
/// the whole back-and-forth walk or loop), from `seed` with the same platform-independent draws.
void randomize_phases(World& world, uint64_t seed);

}  // namespace gridnav::sim
