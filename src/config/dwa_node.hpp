#pragma once
// The DWA parameters' YAML mapping, shared by the DWA and scenario readers (internal header).
#include <yaml-cpp/yaml.h>

#include <string>

#include "gridnav/control/dwa.hpp"

namespace gridnav::config::detail {

/// A mapping of DWA parameters (see parse_dwa_params); errors name the file `name`.
control::DwaParams parse_dwa_node(const YAML::Node& root, const std::string& name);
/// The keys of root applied on top of p (a `preset` key replaces p first).
control::DwaParams apply_dwa_node(control::DwaParams p, const YAML::Node& root, const std::string& name);

}  // namespace gridnav::config::detail
