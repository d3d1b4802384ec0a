#pragma once
// The DWA parameters' YAML mapping, shared by the DWA and scenario readers (internal header).
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "gridnav/control/dwa.hpp"

namespace gridnav::config::detail {

/// A mapping of DWA parameters (see parse_dwa_params); errors name the file `name`.
control::DwaParams parse_dwa_node(const YAML::Node& root, const std::string& name);
/// The keys of root applied on top of p (a `preset` key replaces p first).
control::DwaParams apply_dwa_node(control::DwaParams p, const YAML::Node& root, const std::string& name);
/// A footprint polygon: a list of [x, y] pairs, or nav2's string of one; a ParseError at n's line
/// naming `key` for anything else or a polygon Footprint::polygon refuses.
std::vector<Point2D> read_footprint(const YAML::Node& n, const std::string& key, const std::string& file);

}  // namespace gridnav::config::detail
