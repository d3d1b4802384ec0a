#pragma once
// DWA parameters from YAML, range-checked, with presets.
#include <string>
#include <string_view>

#include "gridnav/control/dwa.hpp"

namespace gridnav::config {

/// Parses DWA parameters: an optional `preset` (classic, improved, paper; default classic), then
/// any field of control::DwaParams by its name (robot fields under `robot:`), SI units and
/// radians. Unknown keys, wrong types, NaN and out-of-range values are a ParseError naming the
/// key and its line.
control::DwaParams parse_dwa_params(std::string_view yaml, const std::string& name);
control::DwaParams read_dwa_params(const std::string& path);
/// The same keys (and `preset`, which replaces `base` first) applied on top of `base`: e.g.
/// "{stand_time: 2, robot: {v_max: 0.5}}" from the command line.
control::DwaParams override_dwa_params(const control::DwaParams& base, std::string_view yaml,
                                       const std::string& name);
/// The named preset; throws std::invalid_argument listing the names for an unknown one.
control::DwaParams dwa_preset(std::string_view preset);

}  // namespace gridnav::config
