#include "gridnav/config/dwa_params.hpp"

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <stdexcept>

#include "../io/text.hpp"
#include "../io/yaml_nodes.hpp"
#include "dwa_node.hpp"
#include "gridnav/io/error.hpp"

namespace gridnav::config {

using io::ParseError;
namespace detail {
using namespace io::detail;
}  // namespace detail

namespace {

using detail::line_of;

// Readers of one scalar, with the key in their errors.
double number(const YAML::Node& n, const std::string& key, const std::string& file) {
  return detail::yaml_number(n, key, file);
}
bool boolean(const YAML::Node& n, const std::string& key, const std::string& file) {
  return detail::yaml_bool(n, key, file);
}

std::map<std::string, std::function<void(control::DwaParams&, const YAML::Node&, const std::string&)>>
fields() {
  using P = control::DwaParams;
  std::map<std::string, std::function<void(P&, const YAML::Node&, const std::string&)>> f;
#define GRIDNAV_NUMBER(path, key) \
  f[key] = [](P& p, const YAML::Node& n, const std::string& file) { p.path = number(n, key, file); }
#define GRIDNAV_BOOL(path, key) \
  f[key] = [](P& p, const YAML::Node& n, const std::string& file) { p.path = boolean(n, key, file); }
  GRIDNAV_NUMBER(robot.radius, "robot.radius");
  GRIDNAV_NUMBER(robot.wheel_base, "robot.wheel_base");
  GRIDNAV_NUMBER(robot.v_min, "robot.v_min");
  GRIDNAV_NUMBER(robot.v_max, "robot.v_max");
  GRIDNAV_NUMBER(robot.omega_max, "robot.omega_max");
  GRIDNAV_NUMBER(robot.accel, "robot.accel");
  GRIDNAV_NUMBER(robot.alpha, "robot.alpha");
  GRIDNAV_NUMBER(v_res, "v_res");
  GRIDNAV_NUMBER(omega_res, "omega_res");
  GRIDNAV_NUMBER(dt, "dt");
  GRIDNAV_NUMBER(predict_time, "predict_time");
  GRIDNAV_NUMBER(heading_weight, "heading_weight");
  GRIDNAV_NUMBER(clearance_weight, "clearance_weight");
  GRIDNAV_NUMBER(velocity_weight, "velocity_weight");
  GRIDNAV_NUMBER(clearance_cap, "clearance_cap");
  GRIDNAV_NUMBER(obstacle_cell_radius, "obstacle_cell_radius");
  GRIDNAV_NUMBER(penalty_weight, "penalty_weight");
  GRIDNAV_NUMBER(d_safe, "d_safe");
  GRIDNAV_NUMBER(lambda_min, "lambda_min");
  GRIDNAV_NUMBER(lambda_max, "lambda_max");
  GRIDNAV_NUMBER(d_far, "d_far");
  GRIDNAV_BOOL(braking_constraint, "braking_constraint");
  GRIDNAV_BOOL(subgoal_heading, "subgoal_heading");
  GRIDNAV_BOOL(safety_penalty, "safety_penalty");
  GRIDNAV_BOOL(penalty_to_path, "penalty_to_path");
  GRIDNAV_BOOL(clearance_to_path, "clearance_to_path");
  GRIDNAV_BOOL(dynamic_velocity_weight, "dynamic_velocity_weight");
  GRIDNAV_BOOL(safe_stop, "safe_stop");
  GRIDNAV_NUMBER(stand_time, "stand_time");
  GRIDNAV_BOOL(mover_time_critic, "mover_time_critic");
  GRIDNAV_NUMBER(mover_time_weight, "mover_time_weight");
  GRIDNAV_BOOL(evasion, "evasion");
  GRIDNAV_BOOL(mover_braking, "mover_braking");
  GRIDNAV_NUMBER(evasion_reverse, "evasion_reverse");
#undef GRIDNAV_NUMBER
#undef GRIDNAV_BOOL
  auto count = [](const char* key) {
    return [key](P& p, const YAML::Node& n, const std::string& file) {
      const double v = number(n, key, file);
      if (v != double(int64_t(v)) || v < 0 || v > 10000) {
        throw ParseError(file, line_of(n), std::string("'") + key + "' must be an integer in 0..10000");
      }
      (std::string(key) == "v_samples" ? p.v_samples : p.omega_samples) = int(v);
    };
  };
  f["v_samples"] = count("v_samples");
  f["omega_samples"] = count("omega_samples");
  f["normalization"] = [](P& p, const YAML::Node& n, const std::string& file) {
    try {
      p.normalization = control::parse_normalization(n.IsScalar() ? n.Scalar() : "");
    } catch (const std::invalid_argument& e) {
      throw ParseError(file, line_of(n), std::string("'normalization' ") + e.what());
    }
  };
  return f;
}

}  // namespace

control::DwaParams dwa_preset(std::string_view preset) {
  if (preset == "classic" || preset == "default") return control::DwaParams::classic();
  if (preset == "improved") return control::DwaParams::improved();
  if (preset == "paper") return control::DwaParams::paper();
  throw std::invalid_argument("unknown DWA preset '" + std::string(preset) +
                              "' (known: classic, improved, paper)");
}

control::DwaParams parse_dwa_params(std::string_view yaml, const std::string& name) {
  return detail::parse_dwa_node(detail::load_yaml(yaml, name), name);
}

control::DwaParams detail::parse_dwa_node(const YAML::Node& root, const std::string& name) {
  return apply_dwa_node(control::DwaParams::classic(), root, name);
}

control::DwaParams override_dwa_params(const control::DwaParams& base, std::string_view yaml,
                                       const std::string& name) {
  return detail::apply_dwa_node(base, detail::load_yaml(yaml, name), name);
}

control::DwaParams detail::apply_dwa_node(control::DwaParams p, const YAML::Node& root,
                                          const std::string& name) {
  if (root.IsNull()) return p;
  if (!root.IsMap()) throw ParseError(name, 0, "expected a YAML mapping of DWA parameters");
  if (const YAML::Node preset = root["preset"]) {
    try {
      p = dwa_preset(preset.IsScalar() ? preset.Scalar() : "");
    } catch (const std::invalid_argument& e) {
      throw ParseError(name, line_of(preset), e.what());
    }
  }
  const auto known = fields();
  std::map<std::string, int64_t> lines;
  auto apply = [&](const std::string& key, const YAML::Node& value) {
    const auto it = known.find(key);
    if (it == known.end()) {
      throw ParseError(name, line_of(value), "unknown key '" + key + "'");
    }
    it->second(p, value, name);
    lines[key] = line_of(value);
  };
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    if (key == "preset") continue;
    if (key == "robot") {
      if (!kv.second.IsMap()) throw ParseError(name, line_of(kv.second), "'robot' must be a mapping");
      for (const auto& r : kv.second) apply("robot." + r.first.Scalar(), r.second);
      continue;
    }
    apply(key, kv.second);
  }
  try {
    p.validate();
  } catch (const std::invalid_argument& e) {
    // The message names the key: point at its line when the file set it.
    const std::string what = e.what();
    const size_t a = what.find('\''), b = what.find('\'', a + 1);
    const std::string key =
        a != std::string::npos && b != std::string::npos ? what.substr(a + 1, b - a - 1) : "";
    const auto it = lines.find(key);
    throw ParseError(name, it != lines.end() ? it->second : 0, what);
  }
  return p;
}

control::DwaParams read_dwa_params(const std::string& path) {
  return parse_dwa_params(detail::read_file(path, 1 << 20), path);
}

}  // namespace gridnav::config
