#include "gridnav/report/encounters.hpp"

#include <cmath>

#include "trace_reading.hpp"

namespace gridnav::report {

std::vector<sim::Encounter> detail::encounters_of(const nlohmann::json& t, double distance) {
  std::vector<control::MovingObstacle> outlines;
  for (const nlohmann::json& m : t.at("world").at("movers")) {
    control::MovingObstacle o;
    o.box = m.at("shape").get<std::string>() == "box";
    if (o.box) {
      o.half_extent = {m.at("half_extent").at(0).get<double>(), m.at("half_extent").at(1).get<double>()};
    } else {
      o.radius = m.at("radius").get<double>();
    }
    outlines.push_back(o);
  }
  std::vector<sim::TraceStep> steps;
  for (const nlohmann::json& s : t.at("trace")) {
    sim::TraceStep step;
    step.t = s.at("t").get<double>();
    step.pose = {s.at("x").get<double>(), s.at("y").get<double>(), 0.0};
    step.command = {s.at("v").get<double>(), s.at("omega").get<double>()};
    for (const nlohmann::json& p : s.at("movers"))
      step.movers.push_back({p.at(0).get<double>(), p.at(1).get<double>()});
    steps.push_back(std::move(step));
  }
  // The run without movers, where the trace has it with its places: [t, v, omega, x, y].
  std::vector<sim::TraceStep> alone;
  if (t.contains("without_movers")) {
    for (const nlohmann::json& q : t.at("without_movers")) {
      if (q.size() < 5) break;
      sim::TraceStep a;
      a.t = q.at(0).get<double>();
      a.command = {q.at(1).get<double>(), q.at(2).get<double>()};
      a.pose = {q.at(3).get<double>(), q.at(4).get<double>(), 0.0};
      alone.push_back(a);
    }
  }
  return sim::mover_encounters(outlines, steps, detail::robot_radius(t), distance, &alone);
}

std::vector<Encounter> mover_encounters(const std::string& trace_json_text, double distance) {
  if (!(distance > 0.0 && std::isfinite(distance))) {
    throw std::invalid_argument("the encounter distance must be a positive number [m]");
  }
  const nlohmann::json t = detail::parse_trace(trace_json_text);
  return detail::reading_trace([&] { return detail::encounters_of(t, distance); });
}

}  // namespace gridnav::report
