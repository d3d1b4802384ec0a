#include "gridnav/sim/sensor.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace gridnav::sim {

void SensorParams::validate() const {
  auto check = [](bool ok, const char* key) {
    if (!ok) throw std::invalid_argument(std::string("sensor parameter '") + key + "' is out of range");
  };
  check(std::isfinite(range) && range >= 0.0, "range");
  check(std::isfinite(position_noise) && position_noise >= 0.0, "position_noise");
}

Sensor::Sensor(const World& world, const SensorParams& params)
    : world_(world), params_(params), reported_(world.known), rng_(params.seed) {
  params_.validate();
}

double Sensor::gaussian() {
  // Box-Muller on 53-bit uniforms: the same numbers on every platform (std::normal_distribution
  // is not specified to the bit).
  const double u1 = (double(rng_() >> 11) + 1.0) * 0x1.0p-53;
  const double u2 = double(rng_() >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

Observation Sensor::observe(Point2D p, double t) {
  Observation o;
  o.t = t;
  o.revealed = sense_static(world_, reported_, p, params_.range, params_.line_of_sight);
  const Cell none{-1, -1};
  for (const Mover& m : world_.movers) {
    const Point2D c = m.position(t);
    // In range when any of its body is: the free distance from a point robot.
    if (mover_gap(m, p, 0.0, t) > params_.range) continue;
    if (params_.line_of_sight && !line_of_sight(world_, p, c, none)) continue;
    MoverDetection d{c, m.radius, m.box, m.half_extent, params_.position_noise};
    if (params_.position_noise > 0.0) {
      d.position.x += params_.position_noise * gaussian();
      d.position.y += params_.position_noise * gaussian();
    }
    o.movers.push_back(d);
  }
  return o;
}

}  // namespace gridnav::sim
