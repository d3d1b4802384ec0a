#include "trace_reading.hpp"

#include <cmath>

#include "gridnav/control/dwa.hpp"

namespace gridnav::report {

namespace {

[[noreturn]] void refuse(const char* key, const std::string& why) {
  throw std::invalid_argument(std::string("not a gridnav trace: ") + key + ": " + why);
}

}  // namespace

double detail::robot_radius(const nlohmann::json& t) {
  if (!t.contains("robot_radius")) return control::RobotParams{}.radius;
  const nlohmann::json& r = t.at("robot_radius");
  if (!r.is_number() || !std::isfinite(r.get<double>()) || !(r.get<double>() > 0.0)) {
    refuse("robot_radius", "a number > 0 [m]");
  }
  return r.get<double>();
}

Footprint detail::robot_outline(const nlohmann::json& t) {
  if (!t.contains("robot_footprint")) return Footprint::disc(robot_radius(t));
  const nlohmann::json& fp = t.at("robot_footprint");
  if (!fp.is_array()) refuse("robot_footprint", "a list of [x, y] vertices in metres");
  std::vector<Point2D> vertices;
  for (const nlohmann::json& v : fp) {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
      refuse("robot_footprint", "each vertex is [x, y] in metres");
    }
    vertices.push_back({v[0].get<double>(), v[1].get<double>()});
  }
  try {
    return Footprint::polygon(std::move(vertices));
  } catch (const std::invalid_argument& e) {
    refuse("robot_footprint", e.what());
  }
}

}  // namespace gridnav::report
