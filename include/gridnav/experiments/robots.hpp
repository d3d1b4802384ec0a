#pragma once
// The suites' robots as data: experiments/robots/*.yaml (each parameter's reason kept beside it
// as a comment), compiled into the library. suite_navigator, barn_navigator, mrpb_navigator and
// dynamic_navigator are these presets.
#include <string>
#include <vector>

#include "gridnav/sim/navigator.hpp"

namespace gridnav::experiments {

/// The presets compiled in, sorted: barn, dynamic, mrpb, suite.
std::vector<std::string> robot_preset_names();

/// One preset's YAML text; throws std::invalid_argument naming the presets there are.
const std::string& robot_preset_text(const std::string& name);

/// A preset's navigator for the classic or the improved evaluation: the evaluation's DWA preset
/// (DwaParams::classic() or improved()) in default NavigatorParams, then the preset's `base:`
/// (itself a preset), then the preset's own keys (config::apply_robot_preset).
sim::NavigatorParams robot_preset(const std::string& name, bool improved);

}  // namespace gridnav::experiments
