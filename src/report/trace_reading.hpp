#pragma once
// Reading a trace's JSON back (internal header of report): its errors as ours, and the
// encounters of a read trace.
#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>
#include <vector>

#include "gridnav/core/footprint.hpp"
#include "gridnav/sim/encounters.hpp"

namespace gridnav::report::detail {

/// The JSON of a trace; std::invalid_argument "not a trace (JSON): ..." for a syntax error.
inline nlohmann::json parse_trace(const std::string& text) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("not a trace (JSON): ") + e.what());
  }
}

/// Runs `body` turning the JSON library's errors (a missing field, a wrong type) into ours.
template <class Body>
auto reading_trace(Body&& body) {
  try {
    return body();
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("not a gridnav trace: ") + e.what());
  }
}

/// The robot's outline of a read trace: its `robot_footprint` polygon (robot frame), or the disc
/// of robot_radius() (RobotParams' default when the trace has neither). std::invalid_argument "not a gridnav
/// trace: robot_footprint: ..." for a polygon Footprint::polygon refuses.
Footprint robot_outline(const nlohmann::json& t);
/// [m] the trace's robot_radius: a traced robot's disc (the pictures, the encounters); a trace
/// without one is of a robot of RobotParams' default radius. Throws std::invalid_argument for one
/// that is not a finite number > 0.
double robot_radius(const nlohmann::json& t);

/// sim::mover_encounters on a read trace (its world's movers, its steps).
std::vector<sim::Encounter> encounters_of(const nlohmann::json& t, double distance);

}  // namespace gridnav::report::detail
