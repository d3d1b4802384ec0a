#include "gridnav/io/path_formats.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "gridnav/core/atomic_file.hpp"

namespace gridnav::io {
namespace {

void require_finite(const std::vector<Pose2D>& poses) {
  for (size_t i = 0; i < poses.size(); ++i) {
    const Pose2D& p = poses[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw))
      throw std::invalid_argument("pose " + std::to_string(i) + " of the path is not finite");
  }
}

}  // namespace

std::string nav_path_json(const std::vector<Pose2D>& poses, const std::string& frame_id) {
  require_finite(poses);
  const nlohmann::json header = {{"frame_id", frame_id}};
  nlohmann::json list = nlohmann::json::array();
  for (const Pose2D& p : poses) {
    list.push_back({{"header", header},
                    {"pose",
                     {{"position", {{"x", p.x}, {"y", p.y}, {"z", 0.0}}},
                      {"orientation",
                       {{"x", 0.0}, {"y", 0.0}, {"z", std::sin(p.yaw / 2)}, {"w", std::cos(p.yaw / 2)}}}}}});
  }
  const nlohmann::json path = {{"header", header}, {"poses", std::move(list)}};
  return path.dump();
}

std::string poses_csv(const std::vector<Pose2D>& poses) {
  require_finite(poses);
  std::string text = "x,y,yaw\n";
  char line[128];
  for (const Pose2D& p : poses) {
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g\n", p.x, p.y, p.yaw);
    text += line;
  }
  return text;
}

void write_poses_csv(const std::string& path, const std::vector<Pose2D>& poses) {
  write_file_atomic(path, poses_csv(poses));
}

}  // namespace gridnav::io
