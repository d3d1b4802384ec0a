#include "gridnav/config/ros_params.hpp"

#include "dwa_node.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <map>
#include <string>

#include "io_shared.hpp"

namespace gridnav::config {
namespace {

using N = sim::NavigatorParams;

// One counterpart: where the value goes and how a ROS value becomes ours (the navigator's
// validate() then checks the whole).
struct Counterpart {
  const char* ours;
  std::function<double(N&, double)> set;  // returns our value
  bool any_sign = false;                  // min_vel_x may be < 0 (reversing); the rest must be > 0
};

const std::map<std::string, Counterpart>& counterparts() {
  static const std::map<std::string, Counterpart> table{
      {"max_vel_x", {"robot.v_max", [](N& p, double v) { return double(p.dwa.robot.v_max = v); }}},
      {"max_speed_xy", {"robot.v_max", [](N& p, double v) { return double(p.dwa.robot.v_max = v); }}},
      {"min_vel_x", {"robot.v_min", [](N& p, double v) { return double(p.dwa.robot.v_min = v); }, true}},
      {"max_rot_vel", {"robot.omega_max", [](N& p, double v) { return double(p.dwa.robot.omega_max = v); }}},
      {"max_vel_theta",
       {"robot.omega_max", [](N& p, double v) { return double(p.dwa.robot.omega_max = v); }}},
      {"acc_lim_x", {"robot.accel", [](N& p, double v) { return double(p.dwa.robot.accel = v); }}},
      {"acc_lim_theta", {"robot.alpha", [](N& p, double v) { return double(p.dwa.robot.alpha = v); }}},
      {"sim_time", {"predict_time", [](N& p, double v) { return double(p.dwa.predict_time = v); }}},
      {"vx_samples", {"v_samples", [](N& p, double v) { return double(p.dwa.v_samples = int(v)); }}},
      {"vth_samples", {"omega_samples", [](N& p, double v) { return double(p.dwa.omega_samples = int(v)); }}},
      {"vtheta_samples",
       {"omega_samples", [](N& p, double v) { return double(p.dwa.omega_samples = int(v)); }}},
      {"controller_frequency",
       {"dt (1 / controller_frequency)", [](N& p, double v) { return double(p.dwa.dt = 1.0 / v); }}},
      {"robot_radius", {"robot.radius", [](N& p, double v) { return double(p.dwa.robot.radius = v); }}},
      {"xy_goal_tolerance", {"goal_tolerance", [](N& p, double v) { return double(p.goal_tolerance = v); }}},
      {"inflation_radius",
       {"cost_inflation_radius", [](N& p, double v) { return double(p.cost_inflation_radius = v); }}},
      {"cost_scaling_factor",
       {"cost_scaling_factor", [](N& p, double v) { return double(p.cost_scaling_factor = v); }}},
  };
  return table;
}

// Why a key we read has no counterpart, when there is more to say than "none".
std::string no_counterpart(const std::string& key) {
  static const std::string bias =
      "scoring bias: our critics score heading, clearance and velocity, normalized";
  static const std::map<std::string, std::string> why{
      {"path_distance_bias", bias},
      {"goal_distance_bias", bias},
      {"occdist_scale", bias},
  };
  const auto it = why.find(key);
  return it != why.end() ? it->second : "no counterpart";
}

// The sample counts are whole numbers; the rest are finite and positive unless the row says not.
double ros_value(const YAML::Node& n, const std::string& key, const Counterpart& c, const std::string& file) {
  const double v = detail::yaml_number(n, key, file);
  const bool count = key.ends_with("_samples");
  if ((count && (v != std::floor(v) || v < 1.0 || v > 10000.0)) || (!c.any_sign && !(v > 0.0))) {
    throw ParseError(file, detail::line_of(n),
                     "'" + key + "' must be " + (count ? "a whole number 1..10000" : "a number > 0"));
  }
  return v;
}

void walk(const YAML::Node& node, const std::string& file, N& p, RosParamReport& out) {
  for (const auto& kv : node) {
    if (!kv.first.IsScalar()) {  // YAML allows a list or a mapping as a key ("? [a, b]: 1")
      throw ParseError(file, detail::line_of(kv.first), "a parameter's name must be a plain word");
    }
    const std::string key = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    const std::string at = file + ":" + std::to_string(detail::line_of(v)) + ": " + key;
    if (v.IsMap()) {
      walk(v, file, p, out);  // a namespace: DWAPlannerROS, ros__parameters, inflation_layer, ...
      continue;
    }
    if (key == "footprint") {  // nav2's string "[[x, y], ...]" or a list
      p.dwa.robot.footprint = detail::read_footprint(v, key, file);
      out.applied.push_back(at + " -> robot.footprint = " + p.dwa.robot.outline().describe());
      continue;
    }
    const auto it = counterparts().find(key);
    if (it == counterparts().end()) {
      out.unmatched.push_back(at + ": " + no_counterpart(key));
      continue;
    }
    const double ours = it->second.set(p, ros_value(v, key, it->second, file));
    out.applied.push_back(at + " -> " + it->second.ours + " = " + number_text(ours));
  }
}

}  // namespace

void apply_ros_params_text(const std::string& text, const std::string& name, sim::NavigatorParams& p,
                           RosParamReport& report) {
  const YAML::Node root = detail::load_yaml(text, name);
  if (!root.IsMap()) throw ParseError(name, 0, "expected a YAML mapping of ROS parameters");
  walk(root, name, p, report);
}

RosParamReport apply_ros_params(const std::vector<std::string>& files, sim::NavigatorParams& p) {
  RosParamReport out;
  for (const std::string& file : files)
    apply_ros_params_text(detail::read_file(file, uint64_t(1) << 24), file, p, out);
  p.validate();
  return out;
}

}  // namespace gridnav::config
