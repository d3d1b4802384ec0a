#pragma once
// The robot's range sensor, owned by the simulator: each cycle it hands the navigator an
// observation (the static cells it sees for the first time and the movers it detects), never
// the world itself (SPEC section 5, step 4).
#include <cstdint>
#include <random>
#include <vector>

#include "gridnav/core/grid.hpp"
#include "gridnav/core/types.hpp"
#include "gridnav/sim/world.hpp"

namespace gridnav::sim {

struct SensorParams {
  double range = 3.0;           // [m] cells and movers are seen within this distance
  bool line_of_sight = false;   // a cell or mover is seen only along a free ray
  double position_noise = 0.0;  // [m] standard deviation of a detected mover's x and y
  uint64_t seed = 0;            // of the noise
  /// Throws std::invalid_argument naming a bad value (a negative range or noise, NaN).
  void validate() const;
};

/// A mover as the sensor reports it: where its centre is and its outline (a laser sees its
/// size), no identity and no velocity.
struct MoverDetection {
  Point2D position;  // [m]
  double radius = 0.5;
  bool box = false;
  Point2D half_extent{0.5, 0.5};
  /// [m] the stated standard deviation of `position` in x and in y (a ROS detection's covariance);
  /// 0: exact or not stated.
  double sigma = 0.0;
};

/// What the robot perceives in one cycle.
struct Observation {
  double t = 0.0;                      // [s]
  std::vector<Cell> revealed;          // blocked cells seen for the first time
  std::vector<MoverDetection> movers;  // detected this cycle
};

class Sensor {
 public:
  /// Knows the world's truth; reports as new only what is not already in world.known.
  Sensor(const World& world, const SensorParams& params);
  /// What the robot at p sees at time t.
  Observation observe(Point2D p, double t);

 private:
  double gaussian();

  const World& world_;
  SensorParams params_;
  Grid reported_;
  std::mt19937_64 rng_;  // its sequence is fixed by the standard; the draw below is ours
};

}  // namespace gridnav::sim
