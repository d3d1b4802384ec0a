#pragma once
// YAML sub-documents shared by the readers (internal header).
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <string_view>

namespace gridnav::io::detail {

/// The 1-based line of a node (0 when unknown).
int64_t line_of(const YAML::Node& n);
/// The document; a syntax error is a ParseError with its line.
YAML::Node load_yaml(std::string_view text, const std::string& file);
/// A finite number, or a ParseError "'key' must be a finite number" at the node's line.
double yaml_number(const YAML::Node& n, const std::string& key, const std::string& file);
/// true/True/1 or false/False/0, or a ParseError "'key' must be true or false".
bool yaml_bool(const YAML::Node& n, const std::string& key, const std::string& file);

}  // namespace gridnav::io::detail
