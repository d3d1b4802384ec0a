#pragma once
// The Dynamic Window Approach for a differential-drive robot: the classic evaluation and the
// paper's improved one (SPEC section 4), each improvement a switch.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gridnav/control/contingency.hpp"
#include "gridnav/control/critics.hpp"
#include "gridnav/control/diff_drive.hpp"
#include "gridnav/control/dynamic_window.hpp"
#include "gridnav/control/moving_obstacle.hpp"
#include "gridnav/control/rollout.hpp"
#include "gridnav/core/clearance.hpp"
#include "gridnav/core/enum_names.hpp"
#include "gridnav/core/footprint.hpp"
#include "gridnav/core/param_table.hpp"

namespace gridnav::control {

/// The robot: a disc with velocity and acceleration limits (Vs and the accelerations of Vd).
struct RobotParams {
  double radius = 0.3;                    // [m] of the robot disc
  double wheel_base = 0.5;                // [m] L, for the wheel speeds
  double v_min = 0.0;                     // [m/s]
  double v_max = 1.0;                     // [m/s]
  double omega_max = 0.3490658503988659;  // [rad/s] = 20 deg/s, both ways
  double accel = 0.2;                     // [m/s^2] linear acceleration and braking
  double alpha = 0.8726646259971648;      // [rad/s^2] = 50 deg/s^2
  /// nav2's footprint: a polygon about the robot's centre in the robot frame ([m], x forward,
  /// y left); empty: the disc of `radius`. With a polygon, `radius` is not used: planning keeps
  /// the inscribed radius, DWA and the simulator check the polygon.
  std::vector<Point2D> footprint;
  /// The outline: Footprint::polygon(footprint), or the disc. Throws std::invalid_argument for a
  /// bad polygon.
  Footprint outline() const {
    return footprint.empty() ? Footprint::disc(radius) : Footprint::polygon(footprint);
  }
  /// [m] the radius planning keeps from obstacles: the disc's, or the polygon's inscribed one.
  double inscribed_radius() const { return footprint.empty() ? radius : outline().inscribed_radius(); }
  /// [m] the disc round the whole robot: the disc's, or the polygon's circumscribed one.
  double bounding_radius() const { return footprint.empty() ? radius : outline().circumscribed_radius(); }
};

/// How each critic's raw scores are scaled over the cycle's admissible rollouts (the SPEC's
/// sigma): Sum divides by the sum of their magnitudes, MinMax maps them onto [0, 1].
enum class Normalization { None, Sum, MinMax };
inline constexpr EnumNames<Normalization, 3> kNormalizationNames{
    {{Normalization::None, "none"}, {Normalization::Sum, "sum"}, {Normalization::MinMax, "minmax"}}};
inline const char* to_string(Normalization n) { return enum_name(kNormalizationNames, n); }
/// Throws std::invalid_argument "must be none, sum or minmax, got '...'".
inline Normalization parse_normalization(std::string_view name, const std::string& what = "") {
  return enum_parse(kNormalizationNames, name, what);
}

/// DWA parameters. The defaults are the SPEC's common MATLAB / PythonRobotics set with the
/// classic evaluation; improved() switches on the paper's four improvements.
struct DwaParams {
  RobotParams robot;
  double v_res = 0.01;                      // [m/s] sampling step of v in the window
  double omega_res = 0.017453292519943295;  // [rad/s] = 1 deg/s
  int v_samples = 0;                        // > 0: this many v samples instead of v_res
  int omega_samples = 0;                    // > 0: this many omega samples instead of omega_res
  double dt = 0.1;                          // [s] control period and rollout step
  double predict_time = 3.0;                // [s] rollout horizon
  double heading_weight = 0.05;             // a
  double clearance_weight = 0.2;            // b
  double velocity_weight = 0.1;             // c
  double clearance_cap = 3.0;               // [m] the clearance term saturates here
  bool braking_constraint = true;           // Va: v <= sqrt(2 d a), |omega| <= sqrt(2 d alpha), d the
                                            // rollout's least free distance (the MATLAB form)
  double obstacle_cell_radius = -1;         // [m] blocked cells are discs of this radius at their
                                            // centres; < 0: half a cell (BARN's cylinders exactly)
  // --- the paper's improvements ---
  bool subgoal_heading = false;  // target orientation: heading to the sub-goal, not the goal
  Normalization normalization = Normalization::Sum;  // sigma, in both evaluations (SPEC 4)
  bool safety_penalty = false;                       // - eps * 1.2 * max(0, d_safe - d_min)
  double penalty_weight = 0.1;                       // eps
  // [ours] Ask no more clearance than the global path keeps ahead (DwaInput::path_clearance),
  // so that a narrow passage on the path does not make stopping (or crawling) score best:
  bool penalty_to_path = false;          // d_safe of the penalty becomes at most that
  bool clearance_to_path = false;        // the clearance cap becomes at most that
  double d_safe = 0.5;                   // [m]
  bool dynamic_velocity_weight = false;  // lambda on the velocity term from the nearest obstacle
  double lambda_min = 0.5;
  double lambda_max = 1.5;
  double d_far = 0.0;  // [m]; <= 0: 2 * d_safe
  // --- [ours] safety among movers (each a switch, on in improved() and paper()) ---
  bool safe_stop = false;          // braking to a stop after the horizon must be safe from the
                                   // predicted movers for stand_time (else MoverAfterStop)
  double stand_time = 3.0;         // [s] after the horizon, braking and then standing
  bool mover_time_critic = false;  // a cost for a short time to collision (rollout + stop)
  double mover_time_weight = 0.2;
  bool evasion = false;               // no admissible rollout because of movers: drive the one that
                                      // meets them last (reversing down to -evasion_reverse)
  double evasion_reverse = 0.0;       // [m/s] <= 0: half of v_max (evasion_reverse_speed())
  bool evasion_manoeuvres = false;    // the evasion also weighs manoeuvres: braking, turning or
                                      // reversing towards a target speed within the accelerations
                                      // (a constant command cannot brake within the horizon)
  bool evasion_off_course = false;    // evading, at the same contact: an escape keeping 0.25 m from the
                                      // movers, then the one that ends least deep in the course of a
                                      // mover heading for the robot (a robot backing along a faster
                                      // mover's line is caught after the horizon)
  bool mover_braking = false;         // Va against the movers where they are now too: the robot can stop
                                      // before a mover that stops dead (or turns back) in front of it
  bool contingency = false;           // the command keeps an escape should a mover forecast at constant
                                      // velocity turn back or aside now (control/contingency.hpp)
  double contingency_reaction = 0.3;  // [s] the robot drives the command this long before it escapes
  double contingency_time = 1.5;      // [s] the escape keeps clear this long
  int contingency_candidates = 30;    // the best-scored commands tried, in order
  bool contingency_longest = false;   // none of them keeps a way out: the one whose escape lasts
                                      // longest, not the best scored
  bool evasion_way_out = false;       // with contingency: evading, at the same contact, the first escape
                                      // (in the evasion's order) that keeps a way out of the turn
                                      // hypotheses (a robot crossing just behind a mover that turns
                                      // back at its waypoint is caught in the open)
  bool evasion_sidestep = false;      // with evasion_manoeuvres: also dash for 1, 2 or 3 s and then
                                      // brake and stand (a robot can wait beside a mover's track:
                                      // a constant escape runs on into the wall beyond it)
  // --- [ours] the goal ---
  bool goal_arrival = false;  // a rollout that passes within half the goal tolerance scores the
                              // best heading (its end, past the goal, points away from it)

  /// The classic evaluation: the defaults, heading to the sub-goal (as Algorithm 1 hands it).
  /// The rollouts' steps over the horizon: predict_time / dt, at least one.
  int horizon_steps() const { return std::max(1, int(std::lround(predict_time / dt))); }
  static DwaParams classic();
  /// The classic evaluation for the robot of `other`: its robot, control period and horizon
  /// (a baseline sees as far ahead as the method it is compared with).
  static DwaParams classic_for(const DwaParams& other);
  /// All four improvements on.
  static DwaParams improved();
  /// The SPEC's `paper` preset: the improved evaluation with the motion the paper shows
  /// (v_max 0.3 m/s, omega_max 0.3 rad/s).
  static DwaParams paper();
  /// Throws std::invalid_argument naming the first parameter out of range (NaN included).
  void validate() const;
  /// [m/s] How fast evasion may reverse: evasion_reverse, or half of v_max when that is <= 0.
  double evasion_reverse_speed() const { return evasion_reverse > 0.0 ? evasion_reverse : 0.5 * robot.v_max; }
};

/// Every field of RobotParams and of DwaParams (but robot), once: name (the YAML key; robot
/// fields under `robot:`), kind, unit, valid range and help. The YAML reader, validate(), the
/// Python properties and `gridnav params` are made from them.
const std::vector<Param<RobotParams>>& robot_param_table();
const std::vector<Param<DwaParams>>& dwa_param_table();

struct DwaInput {
  Pose2D pose;
  Twist2D velocity;  // current (v, omega)
  Point2D goal;      // [m] the final goal
  Point2D subgoal;   // [m] the current sub-goal (the goal when there is none)
  std::vector<MovingObstacle> movers;
  /// [m/s] a speed limit for this cycle below v_max (e.g. to stop at the goal); +inf: none.
  double v_limit = std::numeric_limits<double>::infinity();
  /// [m] the least free distance along the global path ahead (within the rollouts' reach);
  /// +inf: unknown. Used with DwaParams::penalty_to_path and clearance_to_path.
  double path_clearance = std::numeric_limits<double>::infinity();
  /// Choose among the rollouts that move forward (v > 0) when any of them is admissible: a
  /// navigator's recovery from a stall, where standing still scores best and goes nowhere.
  bool require_motion = false;
  /// [m] the goal is reached this near (DwaParams::goal_arrival); 0: not known.
  double goal_tolerance = 0.0;
  /// Throws std::invalid_argument naming the first field that is not finite (a mover at NaN
  /// was ignored by every check), a mover size <= 0, a v_limit that is NaN or < 0, or a
  /// goal_tolerance < 0.
  void validate() const;
};

/// The raw scores of one critic over the cycle's rollouts (kept for plotting).
struct CriticScores {
  std::string name;
  double weight = 0.0;
  std::vector<double> raw;         // per rollout
  std::vector<double> normalized;  // per rollout (0 for inadmissible ones)
};

struct DwaResult {
  /// Ok: the best admissible rollout. Evasive: none was admissible because of the movers, and
  /// the command is the rollout that meets them last. NoAdmissible: a braking command.
  enum class Status { Ok, Evasive, NoAdmissible };
  Status status = Status::NoAdmissible;
  Twist2D command;                      // the chosen velocity; a braking command on NoAdmissible
  int best = -1;                        // index of the chosen rollout
  std::vector<Twist2D> samples;         // every sampled (v, omega)
  std::vector<uint8_t> admissible;      // per rollout
  std::vector<RolloutVerdict> verdict;  // per rollout: admissible, or why not
  /// per rollout: least free distance [m] (static and movers); the movers' part is measured up
  /// to what the critics and constraints can tell apart (clearance_cap, d_safe, the braking
  /// distance, plus 0.25 m and two steps' travel): beyond that, a value at least that far.
  std::vector<double> min_gap;
  std::vector<double> mover_contact;  // per rollout: [s] first predicted contact with a mover
  std::vector<double> score;          // per rollout (-inf when inadmissible)
  std::vector<CriticScores> critics;  // heading, clearance, velocity[, safety_penalty][, time_to_collision]
  double lambda = 1.0;                // the velocity weight factor used
  double d_near = 0.0;                // [m] free distance at the current pose
  int admissible_count = 0;
  /// With DwaParams::contingency: false when none of the best-scored commands kept an escape
  /// from every turn hypothesis (the best as scored was chosen).
  bool way_out = true;
};

/// One DWA planner for one static map; its buffers are reused across cycles.
class DwaPlanner {
 public:
  /// Validates params (std::invalid_argument on a bad one).
  DwaPlanner(const ClearanceMap& map, const DwaParams& params);
  /// The same planner on `map` after ClearanceMap::add_obstacles changed it in place (revealed
  /// obstacles, say) and returned `changed`: the clearance estimate is made again round the
  /// changed cells, the rest kept. The planner holds no state between cycles, so this plans as a
  /// planner made on `map` does.
  void update_map(const ClearanceMap& map, const std::vector<Cell>& changed);

  const DwaParams& params() const { return params_; }
  /// The clearance critic reads a costmap's inflation costs from now on (validated; the map's
  /// obstacles are this planner's, so only the inflation's parameters are needed).
  void read_costmap(const CostmapParams& costmap);
  /// One control cycle: sample the window, roll out, judge, score, choose.
  DwaResult plan(const DwaInput& input);
  /// The rollout of one command from a pose: predict_time / dt poses after the start (the same
  /// roll_out as plan's).
  std::vector<Pose2D> rollout(Pose2D start, Twist2D command) const;
  /// Free distance [m] of the robot disc at p to static obstacles (a polygon robot: its
  /// inscribed disc).
  double static_gap(Point2D p) const { return clearance_(p) - cell_radius_ - footprint_.inscribed_radius(); }
  /// Free distance [m] of the robot's outline at `pose` to static obstacles: the disc's, or the
  /// polygon's, exact within kExactBand of the obstacles (beyond, the circumscribed disc's: a
  /// lower bound).
  double static_gap(Pose2D pose) const {
    return footprint_.is_disc() ? static_gap(Point2D{pose.x, pose.y}) : polygon_static_gap(pose);
  }
  static constexpr double kExactBand = 0.25;  // [m]

 private:
  double polygon_static_gap(Pose2D pose) const;
  RolloutSetup setup(const DwaInput& in, double d_near) const;
  /// Rolls out every sample of the window and judges it (verdict, admissible).
  std::vector<Rollout> judge(const VelocityWindow& window, const RolloutSetup& setup) const;
  /// [m] the least gap of the window's rollouts is measured exactly below this (cull_movers).
  double exact_gap(const VelocityWindow& window, const RolloutSetup& setup) const;
  /// [m] the same after the horizon, where the gaps decide only the contact.
  double exact_after(const VelocityWindow& window, const RolloutSetup& setup) const;
  void score(const DwaInput& in, const std::vector<Rollout>& rollouts, DwaResult& out) const;
  bool evade(const DwaInput& in, const RolloutSetup& setup, DwaResult& out) const;
  /// Contingency: among the best-scored commands, the first that keeps a way out of every turn
  /// hypothesis becomes the best (src/control/contingency.cpp).
  void keep_way_out(const DwaInput& in, const RolloutSetup& setup, DwaResult& out) const;
  /// [s] how long the command keeps clear of every turn hypothesis: its reaction time and then its
  /// best escape, at most way_out_horizon() (a way out); it stops once below `beat`.
  double way_out_time(const RolloutSetup& setup, Twist2D u, const std::vector<TurnHypothesis>& hypotheses,
                      double beat) const;
  /// [s] contingency_reaction + contingency_time, in whole steps.
  double way_out_horizon() const;
  /// The turn hypotheses of the movers that could reach the robot within the contingency's time.
  std::vector<TurnHypothesis> hypotheses(const DwaInput& in) const;
  /// evasion_way_out: from `best` on in the evasion's order, the first escape at its contact that
  /// keeps a way out (`best` when none of contingency_candidates does).
  int escape_keeping_way_out(const DwaInput& in, const RolloutSetup& setup,
                             const std::vector<Rollout>& rollouts, const std::vector<double>& depth,
                             std::vector<char> ruled_out, int best) const;
  /// An escape manoeuvre against the predicted movers: from the current velocity towards
  /// `target` within the accelerations, over the horizon and the stand steps; its command is the
  /// velocity after the first step. After `hold` steps it brakes to a stop and stands.
  Rollout escape_rollout(const RolloutSetup& setup, Twist2D target, int hold = -1) const;
  /// The escapes the evasion weighs beside the window's constant commands.
  std::vector<Rollout> escape_rollouts(const RolloutSetup& setup) const;

  ClearanceEstimator clearance_;
  Grid grid_;  // the map's blocked cells, for the polygon's exact gap
  double resolution_ = 1.0;
  Point2D origin_;
  bool border_ = false;
  Footprint footprint_;
  DwaParams params_;
  double cell_radius_;
  int steps_;
  int stand_steps_;
  std::vector<std::unique_ptr<Critic>> critics_;
  std::vector<Point2D> centres_;  // the movers' centres at every step of this cycle (plan)
  NearbyMovers nearby_;           // the movers near enough at each step of this cycle (plan)
  std::optional<CostmapParams> costmap_;
};

}  // namespace gridnav::control
