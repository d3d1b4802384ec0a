#pragma once
// What the config readers take from io: its errors and its text and YAML helpers, as
// config::ParseError and config::detail (internal header).
#include "../io/text.hpp"
#include "../io/yaml_nodes.hpp"
#include "gridnav/io/error.hpp"

namespace gridnav::config {

using io::ParseError;
namespace detail {
using namespace io::detail;
}  // namespace detail

}  // namespace gridnav::config
