#include "gridnav/core/path_poses.hpp"

#include <cmath>

namespace gridnav {

std::vector<Pose2D> cell_path_poses(const std::vector<Cell>& cells, Point2D origin, double resolution) {
  std::vector<Pose2D> out;
  out.reserve(cells.size());
  for (size_t i = 0; i < cells.size(); ++i) {
    const Point2D c = cell_centre(cells[i], origin, resolution);
    double yaw = out.empty() ? 0.0 : out.back().yaw;
    if (i + 1 < cells.size()) yaw = std::atan2(cells[i + 1].y - cells[i].y, cells[i + 1].x - cells[i].x);
    out.push_back({c.x, c.y, yaw});
  }
  return out;
}

}  // namespace gridnav
