#pragma once
// A path of poses [m, rad] as the files other tools read: ROS's nav_msgs/Path in JSON and a CSV.
#include <string>
#include <vector>

#include "gridnav/core/types.hpp"

namespace gridnav::io {

/// nav_msgs/Path as JSON: header.frame_id, each pose a geometry_msgs/PoseStamped with that header,
/// z = 0 and its yaw as a quaternion about z. std::invalid_argument on a pose that is not finite.
std::string nav_path_json(const std::vector<Pose2D>& poses, const std::string& frame_id = "map");

/// "x,y,yaw" and one line a pose, each number with 17 significant digits (read back exactly).
/// std::invalid_argument on a pose that is not finite.
std::string poses_csv(const std::vector<Pose2D>& poses);

/// poses_csv written to `path` whole or not at all (write_file_atomic: a failed write leaves the
/// old file in place and throws).
void write_poses_csv(const std::string& path, const std::vector<Pose2D>& poses);

}  // namespace gridnav::io
