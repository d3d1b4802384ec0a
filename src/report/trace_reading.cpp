#include "trace_reading.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

#include "gridnav/control/dwa.hpp"
#include "gridnav/core/grid.hpp"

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

detail::CellView detail::trace_view(const nlohmann::json& t) {
  const nlohmann::json& w = t.at("world");
  const auto width = w.at("width").get<int32_t>(), height = w.at("height").get<int32_t>();
  const double res = w.at("resolution").get<double>();
  const double ox = w.at("origin").at(0).get<double>(), oy = w.at("origin").at(1).get<double>();
  if (width < 1 || height < 1 || int64_t(width) * height > Grid::kMaxCells)
    throw std::invalid_argument("world: " + std::to_string(width) + " x " + std::to_string(height) +
                                " cells is not a grid's size (1.." + std::to_string(Grid::kMaxCells) +
                                " cells)");
  std::vector<uint8_t> blocked(size_t(width) * size_t(height), 0);
  for (const char* key : {"known_cells", "unknown_cells"}) {
    for (const auto& c : w.at(key)) {
      const auto x = c.at(0).get<int64_t>(), y = c.at(1).get<int64_t>();
      if (x >= 0 && y >= 0 && x < width && y < height) blocked[size_t(y) * size_t(width) + size_t(x)] = 1;
    }
  }
  // A point's cell, kept only when it lies on the grid (converted after the test: no float ->
  // integer conversion out of range).
  std::vector<Cell> keep;
  auto add = [&](double x, double y) {
    const double cx = std::floor((x - ox) / res), cy = std::floor((y - oy) / res);
    if (cx >= 0.0 && cy >= 0.0 && cx < double(width) && cy < double(height))
      keep.push_back({int32_t(cx), int32_t(cy)});
  };
  for (const auto& s : t.at("trace")) add(s.at("x").get<double>(), s.at("y").get<double>());
  add(t.at("start").at(0).get<double>(), t.at("start").at(1).get<double>());
  add(t.at("goal").at(0).get<double>(), t.at("goal").at(1).get<double>());
  return occupied_view(
      width, height, [&](int32_t x, int32_t y) { return !blocked[size_t(y) * size_t(width) + size_t(x)]; },
      keep);
}

}  // namespace gridnav::report
