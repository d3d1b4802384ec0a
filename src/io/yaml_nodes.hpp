#pragma once
// YAML sub-documents shared by the readers (internal header).
#include <yaml-cpp/yaml.h>

#include <string>

#include "gridnav/control/dwa.hpp"

namespace gridnav::io::detail {

/// A mapping of DWA parameters (see parse_dwa_params); errors name `file`.
control::DwaParams parse_dwa_node(const YAML::Node& node, const std::string& file);

}  // namespace gridnav::io::detail
