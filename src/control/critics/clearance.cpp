#include <algorithm>

#include "gridnav/control/critics.hpp"
#include "gridnav/control/dwa.hpp"

namespace gridnav::control {

double ClearanceCritic::weight(const CriticContext& c) const { return c.params.clearance_weight; }

void ClearanceCritic::score(const CriticContext& c, std::vector<double>& raw) const {
  for (size_t i = 0; i < raw.size(); ++i) {
    if (!c.admissible[i]) continue;
    const Rollout& r = c.rollouts[i];
    if (!c.costmap) {
      raw[i] = std::min(r.least_gap, c.clearance_cap);
      continue;
    }
    const double cost = inflation_cost(r.least_static + c.centre_offset, *c.costmap);
    const double by_map = c.clearance_cap * std::max(0.0, 1.0 - cost / 252.0);
    // least_gap below least_static: a mover came nearer than the map.
    const double by_movers =
        r.least_gap < r.least_static ? std::min(r.least_gap, c.clearance_cap) : c.clearance_cap;
    raw[i] = std::min(by_map, by_movers);
  }
}

}  // namespace gridnav::control
