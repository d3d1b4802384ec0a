#pragma once
// Value types shared by every stage: grid cells, points in metres, poses.
#include <cstdint>
#include <functional>

namespace gridnav {

/// A grid cell: x to the right, y up (row 0 at the bottom, ROS convention).
struct Cell {
  int32_t x = 0;
  int32_t y = 0;
  friend constexpr bool operator==(Cell a, Cell b) = default;
};

/// A point in the map frame [m].
struct Point2D {
  double x = 0.0;  // [m]
  double y = 0.0;  // [m]
};

/// A planar pose; converts one-to-one to geometry_msgs/Pose2D.
struct Pose2D {
  double x = 0.0;    // [m]
  double y = 0.0;    // [m]
  double yaw = 0.0;  // [rad], counter-clockwise from +x
};

}  // namespace gridnav

template <>
struct std::hash<gridnav::Cell> {
  size_t operator()(gridnav::Cell c) const noexcept {
    return std::hash<uint64_t>{}((uint64_t(uint32_t(c.x)) << 32) | uint32_t(c.y));
  }
};
