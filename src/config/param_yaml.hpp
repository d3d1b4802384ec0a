#pragma once
// One row of a parameter table read from YAML (internal header of the config readers).
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "gridnav/core/param_table.hpp"
#include "io_shared.hpp"

namespace gridnav::config::detail {

/// The node's value into f's field of p, or an io::ParseError at the node's line naming `key`:
/// a wrong type, NaN, a value out of f's range, an unknown choice.
template <class P>
void read_param(const Param<P>& f, P& p, const YAML::Node& n, const std::string& key,
                const std::string& file) {
  const auto fail = [&](const std::string& what) { throw ParseError(file, line_of(n), what); };
  switch (f.kind) {
    case ParamKind::Number: {
      const double v = yaml_number(n, key, file);
      if (!f.in_range(v)) fail("'" + key + "' must be " + f.range_text());
      f.number(p) = v;
      return;
    }
    case ParamKind::Flag:
      f.flag(p) = yaml_bool(n, key, file);
      return;
    case ParamKind::Integer: {
      const double v = yaml_number(n, key, file);
      if (v != std::floor(v) || !f.in_range(v)) fail("'" + key + "' must be " + f.range_text());
      f.integer(p) = int(v);
      return;
    }
    case ParamKind::Choice:
      try {
        f.set_choice(p, n.IsScalar() ? n.Scalar() : "");
      } catch (const std::invalid_argument& e) {
        fail("'" + key + "' " + e.what());
      }
      return;
  }
}

}  // namespace gridnav::config::detail
