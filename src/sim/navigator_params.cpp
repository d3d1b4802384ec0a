// The navigator's parameters described once (sim/navigator.hpp: navigator_param_table), and
// their validation.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "gridnav/sim/navigator.hpp"

namespace gridnav::sim {
namespace {

using N = NavigatorParams;
constexpr double kInf = INFINITY;

using Row = Param<N>;

}  // namespace

const std::vector<Param<NavigatorParams>>& navigator_param_table() {
  static const std::vector<Param<N>> table{
      Row::make_number("inflation", "m", "planning inflation; < 0: robot radius + half a cell", -kInf, kInf,
                       false, false, [](N& n) -> double& { return n.inflation; }),
      Row::make_flag("square_inflation", "inflate by a square window of that half-size (BARN's c-space)",
                     [](N& n) -> bool& { return n.square_inflation; }),
      Row::make_flag("tight_fallback", "no path: plan again with the inflation 0.01 cell smaller",
                     [](N& n) -> bool& { return n.tight_fallback; }),
      Row::make_number("sample_spacing", "m",
                       "spacing of the smoothed reference path (>= 1 mm: bounded work)", 0.001, kInf, false,
                       false, [](N& n) -> double& { return n.sample_spacing; }),
      Row::make_choice(
          "spline",
          "the reference's B-spline: approximate (it cuts the corners) or interpolate (through the control "
          "polygon, the paper's)",
          "approximate or interpolate", [](const N& n) { return smooth::to_string(n.spline); },
          [](N& n, std::string_view s) { n.spline = smooth::parse_spline_kind(std::string(s)); }),
      Row::make_number("lookahead", "m", "the sub-goal is this far along the reference path", 0.0, kInf, true,
                       false, [](N& n) -> double& { return n.lookahead; }),
      Row::make_flag("adaptive_lookahead", "the sub-goal at least abs(v) predict_time + 0.5 m ahead",
                     [](N& n) -> bool& { return n.adaptive_lookahead; }),
      Row::make_number("goal_tolerance", "m", "reached within this distance of the goal", 0.0, kInf, true,
                       false, [](N& n) -> double& { return n.goal_tolerance; }),
      Row::make_number("deviation", "m", "replan when the robot is farther than this from the path", 0.0,
                       kInf, true, false, [](N& n) -> double& { return n.deviation; }),
      Row::make_number("stall_time", "s", "replan when the path left has not shrunk for this long", 0.0, kInf,
                       true, false, [](N& n) -> double& { return n.stall_time; }),
      Row::make_number("stall_progress", "m", "the path left must shrink by this much within stall_time", 0.0,
                       kInf, false, false, [](N& n) -> double& { return n.stall_progress; }),
      Row::make_number("recovery_time", "s", "after a stall, recover for this long (0: no recovery)", 0.0,
                       kInf, false, false, [](N& n) -> double& { return n.recovery_time; }),
      Row::make_number("sensor_range", "m", "unknown cells and movers are seen within this range", 0.0, kInf,
                       false, false, [](N& n) -> double& { return n.sensor_range; }),
      Row::make_flag("line_of_sight", "sensing needs a free line to the cell or mover",
                     [](N& n) -> bool& { return n.line_of_sight; }),
      Row::make_number("track_lifetime", "s", "a mover's track not seen for this long is dropped", 0.0, kInf,
                       false, false, [](N& n) -> double& { return n.tracker.lifetime; }),
      Row::make_number("track_forecast_time", "s",
                       "a mover is forecast this far by replaying its own past from the last time it passed "
                       "here heading the same way (0: constant velocity)",
                       0.0, 100.0, false, false, [](N& n) -> double& { return n.tracker.forecast_time; }),
      Row::make_flag("sensing_speed_limit", "v <= sqrt(2 a (sensor_range - radius - one cell))",
                     [](N& n) -> bool& { return n.sensing_speed_limit; }),
      Row::make_flag("replan", "false: plan once (the ablation 'DWA follows a fixed path')",
                     [](N& n) -> bool& { return n.replan; }),
      Row::make_flag("lane_gate",
                     "wait before a tracked mover's lane unless through in time (off by default)",
                     [](N& n) -> bool& { return n.lane_gate; }),
      Row::make_number("lane_margin_time", "s", "lane gate: time to spare when crossing", 0.0, kInf, false,
                       false, [](N& n) -> double& { return n.lane_margin_time; }),
      Row::make_number("lane_replan_time", "s",
                       "lane gate: after waiting this long, plan with the lane blocked", 0.0, kInf, true,
                       false, [](N& n) -> double& { return n.lane_replan_time; }),
      Row::make_number("lane_hold_distance", "m", "lane gate: wait this far before the lane", 0.0, kInf,
                       false, false, [](N& n) -> double& { return n.lane_hold_distance; }),
      Row::make_number("lane_clearance", "m",
                       "lane gate: a path sample this close to a mover's lane is in it", 0.0, kInf, false,
                       false, [](N& n) -> double& { return n.lane_clearance; }),
      Row::make_number("follow_distance", "m",
                       "behind a mover ahead on its line moving away, closer than this, the robot is no "
                       "faster than the mover (0: off; only with the DWA's evasion)",
                       0.0, kInf, false, false, [](N& n) -> double& { return n.follow_distance; }),
      Row::make_flag("costmap",
                     "nav2's inflation costs: astar and dijkstra add them (JPS ignores them), DWA's "
                     "clearance reads them",
                     [](N& n) -> bool& { return n.costmap; }),
      Row::make_flag("spacetime",
                     "with a tracked mover in the way, the sub-goal is where a space-time search over "
                     "the predicted movers puts the robot spacetime_lead ahead",
                     [](N& n) -> bool& { return n.spacetime; }),
      Row::make_number("spacetime_horizon", "s", "space-time search: the movers are planned against this far",
                       0.5, 10.0, false, false, [](N& n) -> double& { return n.spacetime_horizon; }),
      Row::make_number("spacetime_lead", "s", "space-time search: the sub-goal is its point this far ahead",
                       0.0, 10.0, true, false, [](N& n) -> double& { return n.spacetime_lead; }),
      Row::make_number("spacetime_margin", "m",
                       "space-time search: kept from a mover's outline beyond the robot's radius", 0.0, 5.0,
                       false, false, [](N& n) -> double& { return n.spacetime_margin; }),
      Row::make_number("spacetime_growth", "m/s",
                       "space-time search: the margin grows by this per second of prediction", 0.0, 5.0,
                       false, false, [](N& n) -> double& { return n.spacetime_growth; }),
      Row::make_number("spacetime_period", "s",
                       "space-time search: at most this often (between, the robot follows the last plan)",
                       0.0, 10.0, false, false, [](N& n) -> double& { return n.spacetime_period; }),
      Row::make_flag(
          "spacetime_keeps_path",
          "space-time search: stepping aside on its sub-goal is no deviation (the robot comes back "
          "to the path instead of replanning)",
          [](N& n) -> bool& { return n.spacetime_keeps_path; }),
      Row::make_number("cost_inflation_radius", "m", "costmap: costs fall off out to here from an obstacle",
                       0.0, kInf, false, false, [](N& n) -> double& { return n.cost_inflation_radius; }),
      Row::make_number("cost_scaling_factor", "1/m", "costmap: the costs' exponential fall-off rate", 0.0,
                       kInf, true, false, [](N& n) -> double& { return n.cost_scaling_factor; }),
      Row::make_number("cost_multiplier", "", "costmap: a move costs its length (1 + this x cost / 252)", 0.0,
                       kInf, false, false,
                       [](N& n) -> double& { return n.planner_options.cost.travel_multiplier; }),
  };
  return table;
}

SpaceTimeParams NavigatorParams::spacetime_search(double resolution, double robot_radius) const {
  SpaceTimeParams st;
  st.horizon = spacetime_horizon;
  st.speed = 0.9 * dwa.robot.v_max;
  st.margin = spacetime_margin;
  st.growth = spacetime_growth;
  st.spacing = std::max(resolution, 0.2);
  st.robot_radius = robot_radius;
  return st;
}

void NavigatorParams::validate() const {
  check_ranges(navigator_param_table(), *this, "navigator parameter");
  tracker.validate();
  dwa.validate();
  // The space-time lattice stays within its bound of states on the finest lattice (0.2 m).
  if (spacetime) {
    try {
      spacetime_search(0.0, 0.0).validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("navigator parameter 'spacetime_horizon' with v_max ") +
                                  number_text(dwa.robot.v_max) + ": " + e.what());
    }
  }
}

}  // namespace gridnav::sim
