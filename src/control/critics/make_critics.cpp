#include "gridnav/control/critics.hpp"
#include "gridnav/control/dwa.hpp"

namespace gridnav::control {

std::vector<std::unique_ptr<Critic>> make_critics(const DwaParams& p) {
  std::vector<std::unique_ptr<Critic>> out;
  out.push_back(std::make_unique<HeadingCritic>());
  out.push_back(std::make_unique<ClearanceCritic>());
  out.push_back(std::make_unique<VelocityCritic>());
  if (p.safety_penalty) out.push_back(std::make_unique<SafetyPenaltyCritic>());
  if (p.mover_time_critic) out.push_back(std::make_unique<MoverTimeCritic>());
  return out;
}

}  // namespace gridnav::control
