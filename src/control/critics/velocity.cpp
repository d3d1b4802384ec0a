#include "gridnav/control/critics.hpp"
#include "gridnav/control/dwa.hpp"

namespace gridnav::control {

double VelocityCritic::lambda(const DwaParams& p, double d_near) {
  if (!p.dynamic_velocity_weight) return 1.0;
  const double far = p.d_far > 0.0 ? p.d_far : 2.0 * p.d_safe;
  if (d_near <= p.d_safe) return p.lambda_min;
  if (d_near >= far) return p.lambda_max;
  return p.lambda_min + (p.lambda_max - p.lambda_min) * (d_near - p.d_safe) / (far - p.d_safe);
}

double VelocityCritic::weight(const CriticContext& c) const {
  return c.params.velocity_weight * lambda(c.params, c.d_near);
}

void VelocityCritic::score(const CriticContext& c, std::vector<double>& raw) const {
  for (size_t i = 0; i < raw.size(); ++i) {
    if (c.admissible[i]) raw[i] = c.rollouts[i].command.v;
  }
}

}  // namespace gridnav::control
