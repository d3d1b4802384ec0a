#include <algorithm>

#include "gridnav/control/critics.hpp"
#include "gridnav/control/dwa.hpp"

namespace gridnav::control {

double MoverTimeCritic::weight(const CriticContext& c) const { return -c.params.mover_time_weight; }

void MoverTimeCritic::score(const CriticContext& c, std::vector<double>& raw) const {
  const double horizon = c.stand_horizon;
  if (!(horizon > 0.0)) return;
  for (size_t i = 0; i < raw.size(); ++i) {
    if (c.admissible[i]) raw[i] = (horizon - std::min(c.rollouts[i].mover_contact, horizon)) / horizon;
  }
}

}  // namespace gridnav::control
