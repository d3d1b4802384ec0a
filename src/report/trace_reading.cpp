#include "trace_reading.hpp"

namespace gridnav::report {

Footprint detail::robot_outline(const nlohmann::json& t) {
  const bool polygon = t.contains("robot_footprint");
  const char* key = polygon ? "robot_footprint: " : "robot_radius: ";
  auto refuse = [&](const std::string& why) {
    throw std::invalid_argument(std::string("not a gridnav trace: ") + key + why);
  };
  std::vector<Point2D> vertices;
  if (polygon) {
    const nlohmann::json& fp = t.at("robot_footprint");
    if (!fp.is_array()) refuse("a list of [x, y] vertices in metres");
    for (const nlohmann::json& v : fp) {
      if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
        refuse("each vertex is [x, y] in metres");
      }
      vertices.push_back({v[0].get<double>(), v[1].get<double>()});
    }
  }
  try {
    return polygon ? Footprint::polygon(std::move(vertices)) : Footprint::disc(t.value("robot_radius", 0.3));
  } catch (const std::invalid_argument& e) {
    refuse(e.what());
  }
  return Footprint::disc(0.3);  // not reached: refuse throws
}

}  // namespace gridnav::report
