#include <algorithm>

#include "gridnav/control/critics.hpp"
#include "gridnav/control/dwa.hpp"

namespace gridnav::control {

double ClearanceCritic::weight(const CriticContext& c) const { return c.params.clearance_weight; }

void ClearanceCritic::score(const CriticContext& c, std::vector<double>& raw) const {
  for (size_t i = 0; i < raw.size(); ++i) {
    if (c.admissible[i]) raw[i] = std::min(c.rollouts[i].least_gap, c.clearance_cap);
  }
}

}  // namespace gridnav::control
