#pragma once
// A path of grid cells as poses in metres of the map frame: what a controller, a CSV or a ROS
// nav_msgs/Path takes.
#include <vector>

#include "gridnav/core/types.hpp"

namespace gridnav {

/// Each cell's centre [m] (cell_centre with the map's origin and resolution [m/cell]), heading
/// [rad] to the next cell; the last keeps the heading before it (a single cell: 0).
std::vector<Pose2D> cell_path_poses(const std::vector<Cell>& cells, Point2D origin, double resolution);

}  // namespace gridnav
