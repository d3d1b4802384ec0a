#include "gridnav/core/costmap.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "gridnav/core/distance_field.hpp"

namespace gridnav {

void CostmapParams::validate() const {
  const auto bad = [](const char* key, const std::string& rule) {
    throw std::invalid_argument(std::string("costmap parameter '") + key + "' must be " + rule);
  };
  if (!std::isfinite(inscribed_radius) || inscribed_radius < 0.0)
    bad("inscribed_radius", "finite and >= 0 [m]");
  if (!std::isfinite(inflation_radius) || inflation_radius < inscribed_radius) {
    bad("inflation_radius", "finite and >= inscribed_radius [m]");
  }
  if (!std::isfinite(cost_scaling_factor) || cost_scaling_factor <= 0.0) {
    bad("cost_scaling_factor", "finite and > 0 [1/m]");
  }
}

uint8_t inflation_cost(double distance, const CostmapParams& p) {
  if (distance <= 0.0) return kLethalCost;
  if (distance <= p.inscribed_radius) return kInscribedCost;
  if (distance > p.inflation_radius) return kFreeCost;
  const double c = (kInscribedCost - 1) * std::exp(-p.cost_scaling_factor * (distance - p.inscribed_radius));
  return uint8_t(c);  // nav2 truncates
}

Costmap::Costmap(const Grid& obstacles, double resolution, const CostmapParams& params, const Grid* unknown)
    : width_(obstacles.width()), height_(obstacles.height()), resolution_(resolution), params_(params) {
  params_.validate();
  if (!std::isfinite(resolution) || resolution <= 0.0) {
    throw std::invalid_argument("a costmap's resolution must be finite and > 0 [m/cell]");
  }
  if (unknown && (unknown->width() != width_ || unknown->height() != height_)) {
    throw std::invalid_argument("the unknown cells' grid must have the obstacles' size");
  }
  const DistanceField field(obstacles, false, false);  // distances only
  costs_.resize(size_t(width_) * size_t(height_));
  for (int32_t y = 0; y < height_; ++y) {
    for (int32_t x = 0; x < width_; ++x) {
      uint8_t c =
          obstacles.blocked(x, y) ? kLethalCost : inflation_cost(field.distance(x, y) * resolution, params_);
      if (unknown && unknown->blocked(x, y) && c != kLethalCost &&
          !(params_.inflate_unknown && c != kFreeCost)) {
        c = kUnknownCost;
      }
      costs_[size_t(y) * size_t(width_) + size_t(x)] = c;
    }
  }
}

Grid Costmap::lethal(bool allow_unknown) const {
  Grid g{width_, height_};
  for (int32_t y = 0; y < height_; ++y) {
    for (int32_t x = 0; x < width_; ++x) {
      const uint8_t c = cost(x, y);
      if (c == kUnknownCost ? !allow_unknown : c >= kInscribedCost) g.set_blocked(x, y, true);
    }
  }
  return g;
}

}  // namespace gridnav
