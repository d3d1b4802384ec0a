#include <cmath>
#include <numbers>

#include "gridnav/control/critics.hpp"
#include "gridnav/control/dwa.hpp"

namespace gridnav::control {

double HeadingCritic::weight(const CriticContext& c) const { return c.params.heading_weight; }

void HeadingCritic::score(const CriticContext& c, std::vector<double>& raw) const {
  const Point2D target = c.params.subgoal_heading ? c.input.subgoal : c.input.goal;
  for (size_t i = 0; i < raw.size(); ++i) {
    if (!c.admissible[i]) continue;
    const Pose2D& e = c.rollouts[i].end;
    const double to_target = std::atan2(target.y - e.y, target.x - e.x);
    raw[i] = std::numbers::pi - std::abs(wrap_angle(to_target - e.yaw));
  }
}

}  // namespace gridnav::control
