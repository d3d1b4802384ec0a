#include <algorithm>

#include "gridnav/control/critics.hpp"
#include "gridnav/control/dwa.hpp"

namespace gridnav::control {

// Scaled by the clearance term's sigma (both are metres): under Sum the terms are O(1 / rollouts),
// and a raw penalty would swamp them next to any obstacle (the robot then only backs away); its
// own sum would blow millimetres up to the size of every other term.
double SafetyPenaltyCritic::weight(const CriticContext& c) const { return -c.params.penalty_weight; }

void SafetyPenaltyCritic::score(const CriticContext& c, std::vector<double>& raw) const {
  for (size_t i = 0; i < raw.size(); ++i) {
    if (c.admissible[i]) raw[i] = 1.2 * std::max(0.0, c.d_safe - c.rollouts[i].least_gap);
  }
}

}  // namespace gridnav::control
