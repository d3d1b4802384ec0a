#pragma once
// MRPB test cases: the config.txt of each scene.
#include <string>
#include <string_view>
#include <vector>

#include "gridnav/core/types.hpp"

namespace gridnav::io {

struct MrpbCase {
  Pose2D start;  // [m, m, rad] in the map frame
  Point2D goal;  // [m]
};

/// The test cases of an MRPB config.txt: "# Test N" headers and roslaunch lines
/// <arg name="initial_pose_x" default="3.395"/> (initial_pose_x/y/a, goal_pose_x/y/a). A case
/// missing a coordinate, or a value that is not a number, is a ParseError with its line.
std::vector<MrpbCase> read_mrpb_config(const std::string& path);
/// The same from the file's text; `path` names it in errors.
std::vector<MrpbCase> parse_mrpb_config(std::string_view text, const std::string& path);

}  // namespace gridnav::io
