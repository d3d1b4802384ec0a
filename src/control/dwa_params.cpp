// The DWA's parameters described once (control/dwa.hpp: robot_param_table, dwa_param_table),
// and their validation.
#include <cmath>
#include <stdexcept>
#include <string>

#include "gridnav/control/dwa.hpp"

namespace gridnav::control {
namespace {

using R = RobotParams;
using D = DwaParams;
constexpr double kInf = INFINITY;

// One row per field: name, kind, unit, help, range (lo, hi, lo_open, hi_open), accessor.
Param<R> robot_number(const char* name, const char* unit, const char* help, double lo, bool lo_open,
                      double& (*ref)(R&)) {
  Param<R> p{name, ParamKind::Number, unit, help};
  p.lo = lo;
  p.lo_open = lo_open;
  p.number = ref;
  return p;
}

Param<D> number(const char* name, const char* unit, const char* help, double lo, double hi, bool lo_open,
                bool hi_open, double& (*ref)(D&)) {
  Param<D> p{name, ParamKind::Number, unit, help};
  p.lo = lo;
  p.hi = hi;
  p.lo_open = lo_open;
  p.hi_open = hi_open;
  p.number = ref;
  return p;
}

Param<D> flag(const char* name, const char* help, bool& (*ref)(D&)) {
  Param<D> p{name, ParamKind::Flag, "", help};
  p.flag = ref;
  return p;
}

Param<D> integer(const char* name, const char* help, int& (*ref)(D&)) {
  Param<D> p{name, ParamKind::Integer, "", help};
  p.lo = 0;
  p.hi = 10000;
  p.integer = ref;
  return p;
}

void require(bool ok, const char* key, const char* what, double value) {
  if (!ok) {
    throw std::invalid_argument(std::string("DWA parameter '") + key + "' must be " + what + ", got " +
                                std::to_string(value));
  }
}

}  // namespace

const std::vector<Param<RobotParams>>& robot_param_table() {
  static const std::vector<Param<R>> table{
      robot_number("radius", "m", "radius of the robot's disc", 0.0, false,
                   [](R& r) -> double& { return r.radius; }),
      robot_number("wheel_base", "m", "distance between the wheels (for the wheel speeds)", 0.0, true,
                   [](R& r) -> double& { return r.wheel_base; }),
      robot_number("v_min", "m/s", "slowest linear speed (negative: reversing); <= v_max", -kInf, false,
                   [](R& r) -> double& { return r.v_min; }),
      robot_number("v_max", "m/s", "fastest linear speed", 0.0, true,
                   [](R& r) -> double& { return r.v_max; }),
      robot_number("omega_max", "rad/s", "fastest turn rate, both ways", 0.0, true,
                   [](R& r) -> double& { return r.omega_max; }),
      robot_number("accel", "m/s^2", "linear acceleration and braking", 0.0, true,
                   [](R& r) -> double& { return r.accel; }),
      robot_number("alpha", "rad/s^2", "angular acceleration", 0.0, true,
                   [](R& r) -> double& { return r.alpha; }),
  };
  return table;
}

const std::vector<Param<DwaParams>>& dwa_param_table() {
  static const std::vector<Param<D>> table{
      number("v_res", "m/s", "sampling step of v in the window", 0, kInf, true, false,
             [](D& p) -> double& { return p.v_res; }),
      number("omega_res", "rad/s", "sampling step of omega in the window", 0, kInf, true, false,
             [](D& p) -> double& { return p.omega_res; }),
      integer("v_samples", "> 0: this many v samples instead of v_res",
              [](D& p) -> int& { return p.v_samples; }),
      integer("omega_samples", "> 0: this many omega samples instead of omega_res",
              [](D& p) -> int& { return p.omega_samples; }),
      number("dt", "s", "control period and rollout step", 0, 10, true, false,
             [](D& p) -> double& { return p.dt; }),
      number("predict_time", "s", "rollout horizon; >= dt", 0, 100, true, false,
             [](D& p) -> double& { return p.predict_time; }),
      number("heading_weight", "", "a: weight of the heading term", 0, kInf, false, false,
             [](D& p) -> double& { return p.heading_weight; }),
      number("clearance_weight", "", "b: weight of the clearance term", 0, kInf, false, false,
             [](D& p) -> double& { return p.clearance_weight; }),
      number("velocity_weight", "", "c: weight of the velocity term", 0, kInf, false, false,
             [](D& p) -> double& { return p.velocity_weight; }),
      number("clearance_cap", "m", "the clearance term saturates here", 0, kInf, true, false,
             [](D& p) -> double& { return p.clearance_cap; }),
      flag("braking_constraint", "Va: only velocities that can stop within the rollout's least free distance",
           [](D& p) -> bool& { return p.braking_constraint; }),
      number("obstacle_cell_radius", "m", "blocked cells are discs of this radius; < 0: half a cell", -kInf,
             kInf, false, false, [](D& p) -> double& { return p.obstacle_cell_radius; }),
      flag("subgoal_heading", "heading to the sub-goal, not the final goal",
           [](D& p) -> bool& { return p.subgoal_heading; }),
      [] {
        Param<D> p{"normalization", ParamKind::Choice, "",
                   "sigma: how each term is scaled over the rollouts"};
        p.get_choice = [](const D& d) { return to_string(d.normalization); };
        p.set_choice = [](D& d, std::string_view s) { d.normalization = parse_normalization(s); };
        p.choices = "none, sum or minmax";
        return p;
      }(),
      flag("safety_penalty", "- eps * 1.2 * max(0, d_safe - d_min)",
           [](D& p) -> bool& { return p.safety_penalty; }),
      number("penalty_weight", "", "eps: weight of the safety penalty", 0, kInf, false, false,
             [](D& p) -> double& { return p.penalty_weight; }),
      flag("penalty_to_path", "the penalty's d_safe is at most the path's own clearance ahead",
           [](D& p) -> bool& { return p.penalty_to_path; }),
      flag("clearance_to_path", "the clearance cap is at most the path's own clearance ahead",
           [](D& p) -> bool& { return p.clearance_to_path; }),
      number("d_safe", "m", "safe distance of the penalty", 0, kInf, false, false,
             [](D& p) -> double& { return p.d_safe; }),
      flag("dynamic_velocity_weight", "lambda on the velocity term from the nearest obstacle",
           [](D& p) -> bool& { return p.dynamic_velocity_weight; }),
      number("lambda_min", "", "lambda next to an obstacle", 0, kInf, false, false,
             [](D& p) -> double& { return p.lambda_min; }),
      number("lambda_max", "", "lambda in the open; >= lambda_min", -kInf, kInf, false, false,
             [](D& p) -> double& { return p.lambda_max; }),
      number("d_far", "m", "lambda reaches lambda_max here; > d_safe, or <= 0 for 2 d_safe", -kInf, kInf,
             false, false, [](D& p) -> double& { return p.d_far; }),
      flag("safe_stop", "braking to a stop after the horizon must be safe from the predicted movers",
           [](D& p) -> bool& { return p.safe_stop; }),
      number("stand_time", "s", "after the horizon, braking and then standing", 0, 100, false, false,
             [](D& p) -> double& { return p.stand_time; }),
      flag("mover_time_critic", "a cost for a short time to collision with a mover",
           [](D& p) -> bool& { return p.mover_time_critic; }),
      number("mover_time_weight", "", "weight of the time-to-collision cost", 0, kInf, false, false,
             [](D& p) -> double& { return p.mover_time_weight; }),
      flag("evasion", "no admissible rollout because of movers: drive the one that meets them last",
           [](D& p) -> bool& { return p.evasion; }),
      number("evasion_reverse", "m/s", "reversing speed allowed when evading; <= 0: half of v_max", -kInf,
             kInf, false, false, [](D& p) -> double& { return p.evasion_reverse; }),
      flag("mover_braking", "Va against the movers where they are now too",
           [](D& p) -> bool& { return p.mover_braking; }),
  };
  return table;
}

void DwaParams::validate() const {
  // The ranges of the tables, then the rules between fields.
  check_ranges(robot_param_table(), robot, "DWA parameter", "robot.");
  require(robot.v_min <= robot.v_max, "robot.v_min", "<= v_max [m/s]", robot.v_min);
  for (const Param<D>& f : dwa_param_table()) {
    if (f.kind != ParamKind::Number && f.kind != ParamKind::Integer) continue;
    const double v =
        f.kind == ParamKind::Number ? f.number(const_cast<D&>(*this)) : f.integer(const_cast<D&>(*this));
    const std::string name = f.name;
    if (name == "predict_time") {
      require(f.in_range(v) && v >= dt, "predict_time", "in [dt, 100] [s]", v);
    } else if (name == "lambda_max") {
      require(std::isfinite(v) && v >= lambda_min, "lambda_max", ">= lambda_min", v);
    } else if (name == "d_far") {
      require(std::isfinite(v) && (v <= 0.0 || v > d_safe), "d_far", "> d_safe [m] (or <= 0 for 2 d_safe)",
              v);
    } else {
      require(f.in_range(v), f.name, f.range_text().c_str(), v);
    }
  }
}

}  // namespace gridnav::control
