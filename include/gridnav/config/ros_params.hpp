#pragma once
// ROS parameter files as move_base and nav2 users have them: DWAPlannerROS (dwa_local_planner),
// nav2's DWB controller and the costmaps' inflation layer, read into the navigator's parameters.
#include <string>
#include <vector>

#include "gridnav/sim/navigator.hpp"

namespace gridnav::config {

/// What a parameter file did: each key applied ("FILE:LINE: key -> ours = value") and each key
/// with no counterpart ("FILE:LINE: key: why"), in the files' order.
struct RosParamReport {
  std::vector<std::string> applied;
  std::vector<std::string> unmatched;
};

/// Reads each YAML file (keys found at any depth, so DWAPlannerROS:, controller_server:
/// ros__parameters: FollowPath: and inflation_layer: namespaces all work) and sets over `p`:
/// max_vel_x / max_speed_xy -> robot.v_max, min_vel_x -> robot.v_min, max_rot_vel /
/// max_vel_theta -> robot.omega_max, acc_lim_x -> robot.accel, acc_lim_theta -> robot.alpha,
/// sim_time -> predict_time, vx_samples -> v_samples, vth_samples / vtheta_samples ->
/// omega_samples, controller_frequency -> dt = 1 / f, robot_radius -> robot.radius,
/// xy_goal_tolerance -> goal_tolerance, inflation_radius -> cost_inflation_radius,
/// cost_scaling_factor -> cost_scaling_factor, footprint (a list or nav2's string) ->
/// robot.footprint. Every other key is reported, with the reason for the scoring biases. Throws
/// io::ParseError naming the file, line and key for a value of the wrong type or out of our range;
/// std::invalid_argument when the result is inconsistent (NavigatorParams::validate).
RosParamReport apply_ros_params(const std::vector<std::string>& files, sim::NavigatorParams& p);
/// One file's text (named `name` in errors) applied over `p`, its keys added to `report`; no
/// validate() (apply_ros_params validates once after all the files).
void apply_ros_params_text(const std::string& text, const std::string& name, sim::NavigatorParams& p,
                           RosParamReport& report);

}  // namespace gridnav::config
