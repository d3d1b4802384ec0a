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

using RobotRow = Param<R>;
using Row = Param<D>;

void require(bool ok, const char* key, const char* what, double value) {
  if (!ok) {
    throw std::invalid_argument(std::string("DWA parameter '") + key + "' must be " + what + ", got " +
                                number_text(value));
  }
}

// The work a cycle implies, bounded (a tiny dt or v_res would hang the tool or exhaust memory
// before anything else failed): rollout steps, velocity samples, and their product.
constexpr double kMaxSteps = 10000;          // predict_time / dt, stand_time / dt
constexpr double kMaxSamples = 100000;       // velocities in the dynamic window
constexpr double kMaxPoseChecks = 20000000;  // samples x (steps + stand steps)

void check_work(const D& p) {
  const double steps = std::round(p.predict_time / p.dt), stand = std::round(p.stand_time / p.dt);
  auto refuse = [](const std::string& what) { throw std::invalid_argument("DWA parameters: " + what); };
  if (steps > kMaxSteps) {
    refuse("predict_time / dt = " + number_text(steps) + " rollout steps; at most " + number_text(kMaxSteps));
  }
  if (stand > kMaxSteps) {
    refuse("stand_time / dt = " + number_text(stand) + " steps; at most " + number_text(kMaxSteps));
  }
  const double escape = std::round((p.contingency_reaction + p.contingency_time) / p.dt);
  if (escape > kMaxSteps) {
    refuse("(contingency_reaction + contingency_time) / dt = " + number_text(escape) + " steps; at most " +
           number_text(kMaxSteps));
  }
  // The window spans at most 2 accel dt (2 alpha dt) and the speeds allowed (evading reverses to
  // half of v_max, or evasion_reverse).
  const R& r = p.robot;
  const double reverse = p.evasion_reverse_speed();
  const double v_span = std::min(2.0 * r.accel * p.dt, r.v_max - std::min(r.v_min, -reverse));
  const double w_span = std::min(2.0 * r.alpha * p.dt, 2.0 * r.omega_max);
  const double nv = p.v_samples > 0 ? p.v_samples : std::floor(v_span / p.v_res) + 1.0;
  const double nw = p.omega_samples > 0 ? p.omega_samples : std::floor(w_span / p.omega_res) + 1.0;
  if (nv * nw > kMaxSamples) {
    refuse("the dynamic window holds up to " + number_text(nv) + " x " + number_text(nw) +
           " velocity samples (v_res, omega_res, v_samples, omega_samples); at most " +
           number_text(kMaxSamples));
  }
  if (nv * nw * (steps + stand) > kMaxPoseChecks) {
    refuse(number_text(nv * nw) + " velocity samples x " + number_text(steps + stand) +
           " steps a cycle; at most " + number_text(kMaxPoseChecks) + " poses to check");
  }
}

}  // namespace

const std::vector<Param<RobotParams>>& robot_param_table() {
  static const std::vector<Param<R>> table{
      RobotRow::make_number("radius", "m", "radius of the robot's disc", 0.0, kInf, true, false,
                            [](R& r) -> double& { return r.radius; }),
      RobotRow::make_number("wheel_base", "m", "distance between the wheels (for the wheel speeds)", 0.0,
                            kInf, true, false, [](R& r) -> double& { return r.wheel_base; }),
      RobotRow::make_number("v_min", "m/s", "slowest linear speed (negative: reversing); <= v_max", -kInf,
                            kInf, false, false, [](R& r) -> double& { return r.v_min; }),
      RobotRow::make_number("v_max", "m/s", "fastest linear speed", 0.0, kInf, true, false,
                            [](R& r) -> double& { return r.v_max; }),
      RobotRow::make_number("omega_max", "rad/s", "fastest turn rate, both ways", 0.0, kInf, true, false,
                            [](R& r) -> double& { return r.omega_max; }),
      RobotRow::make_number("accel", "m/s^2", "linear acceleration and braking", 0.0, kInf, true, false,
                            [](R& r) -> double& { return r.accel; }),
      RobotRow::make_number("alpha", "rad/s^2", "angular acceleration", 0.0, kInf, true, false,
                            [](R& r) -> double& { return r.alpha; }),
  };
  return table;
}

// One row per parameter, in the struct's order: the longest function in src/ on purpose (a table
// read row by row; split, it would no longer read as the struct does).
const std::vector<Param<DwaParams>>& dwa_param_table() {
  static const std::vector<Param<D>> table{
      Row::make_number("v_res", "m/s", "sampling step of v in the window", 0, kInf, true, false,
                       [](D& p) -> double& { return p.v_res; }),
      Row::make_number("omega_res", "rad/s", "sampling step of omega in the window", 0, kInf, true, false,
                       [](D& p) -> double& { return p.omega_res; }),
      Row::make_integer("v_samples", "> 0: this many v samples instead of v_res", 0, 10000,
                        [](D& p) -> int& { return p.v_samples; }),
      Row::make_integer("omega_samples", "> 0: this many omega samples instead of omega_res", 0, 10000,
                        [](D& p) -> int& { return p.omega_samples; }),
      Row::make_number("dt", "s", "control period and rollout step", 0, 10, true, false,
                       [](D& p) -> double& { return p.dt; }),
      Row::make_number("predict_time", "s", "rollout horizon; >= dt", 0, 100, true, false,
                       [](D& p) -> double& { return p.predict_time; }),
      Row::make_number("heading_weight", "", "a: weight of the heading term", 0, kInf, false, false,
                       [](D& p) -> double& { return p.heading_weight; }),
      Row::make_number("clearance_weight", "", "b: weight of the clearance term", 0, kInf, false, false,
                       [](D& p) -> double& { return p.clearance_weight; }),
      Row::make_number("velocity_weight", "", "c: weight of the velocity term", 0, kInf, false, false,
                       [](D& p) -> double& { return p.velocity_weight; }),
      Row::make_number("clearance_cap", "m", "the clearance term saturates here", 0, kInf, true, false,
                       [](D& p) -> double& { return p.clearance_cap; }),
      Row::make_flag("braking_constraint",
                     "Va: only velocities that can stop within the rollout's least free distance",
                     [](D& p) -> bool& { return p.braking_constraint; }),
      Row::make_number("obstacle_cell_radius", "m",
                       "blocked cells are discs of this radius; < 0: half a cell", -kInf, kInf, false, false,
                       [](D& p) -> double& { return p.obstacle_cell_radius; }),
      Row::make_flag("subgoal_heading", "heading to the sub-goal, not the final goal",
                     [](D& p) -> bool& { return p.subgoal_heading; }),
      Row::make_choice(
          "normalization", "sigma: how each term is scaled over the rollouts", "none, sum or minmax",
          [](const D& d) { return to_string(d.normalization); },
          [](D& d, std::string_view s) { d.normalization = parse_normalization(s); }),
      Row::make_flag("safety_penalty", "- eps * 1.2 * max(0, d_safe - d_min)",
                     [](D& p) -> bool& { return p.safety_penalty; }),
      Row::make_number("penalty_weight", "", "eps: weight of the safety penalty", 0, kInf, false, false,
                       [](D& p) -> double& { return p.penalty_weight; }),
      Row::make_flag("penalty_to_path", "the penalty's d_safe is at most the path's own clearance ahead",
                     [](D& p) -> bool& { return p.penalty_to_path; }),
      Row::make_flag("clearance_to_path", "the clearance cap is at most the path's own clearance ahead",
                     [](D& p) -> bool& { return p.clearance_to_path; }),
      Row::make_number("d_safe", "m", "safe distance of the penalty", 0, kInf, false, false,
                       [](D& p) -> double& { return p.d_safe; }),
      Row::make_flag("dynamic_velocity_weight", "lambda on the velocity term from the nearest obstacle",
                     [](D& p) -> bool& { return p.dynamic_velocity_weight; }),
      Row::make_number("lambda_min", "", "lambda next to an obstacle", 0, kInf, false, false,
                       [](D& p) -> double& { return p.lambda_min; }),
      Row::make_number("lambda_max", "", "lambda in the open; >= lambda_min", -kInf, kInf, false, false,
                       [](D& p) -> double& { return p.lambda_max; }),
      Row::make_number("d_far", "m", "lambda reaches lambda_max here; > d_safe, or <= 0 for 2 d_safe", -kInf,
                       kInf, false, false, [](D& p) -> double& { return p.d_far; }),
      Row::make_flag("safe_stop",
                     "braking to a stop after the horizon must be safe from the predicted movers",
                     [](D& p) -> bool& { return p.safe_stop; }),
      Row::make_number("stand_time", "s", "after the horizon, braking and then standing", 0, 100, false,
                       false, [](D& p) -> double& { return p.stand_time; }),
      Row::make_flag("mover_time_critic", "a cost for a short time to collision with a mover",
                     [](D& p) -> bool& { return p.mover_time_critic; }),
      Row::make_number("mover_time_weight", "", "weight of the time-to-collision cost", 0, kInf, false, false,
                       [](D& p) -> double& { return p.mover_time_weight; }),
      Row::make_flag("evasion", "no admissible rollout because of movers: drive the one that meets them last",
                     [](D& p) -> bool& { return p.evasion; }),
      Row::make_number("evasion_reverse", "m/s", "reversing speed allowed when evading; <= 0: half of v_max",
                       -kInf, kInf, false, false, [](D& p) -> double& { return p.evasion_reverse; }),
      Row::make_flag("evasion_manoeuvres",
                     "evading, also weigh braking, turning and reversing manoeuvres within the accelerations",
                     [](D& p) -> bool& { return p.evasion_manoeuvres; }),
      Row::make_flag("evasion_off_course",
                     "evading, at the same contact prefer the end out of an oncoming mover's course",
                     [](D& p) -> bool& { return p.evasion_off_course; }),
      Row::make_flag("mover_braking", "Va against the movers where they are now too",
                     [](D& p) -> bool& { return p.mover_braking; }),
      Row::make_flag(
          "contingency",
          "the command keeps an escape should a mover forecast at constant velocity turn back or aside now",
          [](D& p) -> bool& { return p.contingency; }),
      Row::make_number("contingency_reaction", "s",
                       "contingency: the command is driven this long before the escape", 0, 10, false, false,
                       [](D& p) -> double& { return p.contingency_reaction; }),
      Row::make_number("contingency_time", "s", "contingency: the escape keeps clear this long", 0, 100, true,
                       false, [](D& p) -> double& { return p.contingency_time; }),
      Row::make_integer("contingency_candidates", "contingency: the best-scored commands tried, in order", 1,
                        1000, [](D& p) -> int& { return p.contingency_candidates; }),
      Row::make_flag(
          "contingency_longest",
          "contingency: with no way out, the command whose escape lasts longest, not the best scored",
          [](D& p) -> bool& { return p.contingency_longest; }),
      Row::make_flag("evasion_way_out",
                     "with contingency: evading, at the same contact, the first escape that keeps a way out",
                     [](D& p) -> bool& { return p.evasion_way_out; }),
      Row::make_flag(
          "evasion_sidestep",
          "with evasion_manoeuvres: also dash for 1, 2 or 3 s, then brake and stand beside the track",
          [](D& p) -> bool& { return p.evasion_sidestep; }),
      Row::make_flag("goal_arrival",
                     "a rollout that passes within half the goal tolerance scores the best heading (its end, "
                     "past the goal, points away from it)",
                     [](D& p) -> bool& { return p.goal_arrival; }),
  };
  return table;
}

void DwaParams::validate() const {
  // The ranges of the tables, then the rules between fields.
  check_ranges(robot_param_table(), robot, "DWA parameter", "robot.");
  if (!robot.footprint.empty()) {
    try {
      (void)robot.outline();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("DWA parameter 'robot.footprint': ") + e.what());
    }
  }
  require(robot.v_min <= robot.v_max, "robot.v_min", "<= v_max [m/s]", robot.v_min);
  check_ranges(dwa_param_table(), *this, "DWA parameter");
  require(predict_time >= dt, "predict_time", "in [dt, 100] [s]", predict_time);
  check_work(*this);
  require(lambda_max >= lambda_min, "lambda_max", ">= lambda_min", lambda_max);
  require(d_far <= 0.0 || d_far > d_safe, "d_far", "> d_safe [m] (or <= 0 for 2 d_safe)", d_far);
}

}  // namespace gridnav::control
