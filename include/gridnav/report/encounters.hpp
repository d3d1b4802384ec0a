#pragma once
// The encounters with movers of a trace written by trace_json (sim::mover_encounters read back).
#include <string>
#include <vector>

#include "gridnav/sim/encounters.hpp"

namespace gridnav::report {

using Encounter = sim::Encounter;

/// The encounters of a trace (the JSON of trace_json), in time order. Throws
/// std::invalid_argument for text that is not a trace, or a distance that is not positive.
std::vector<Encounter> mover_encounters(const std::string& trace_json_text, double distance = 2.0);

}  // namespace gridnav::report
