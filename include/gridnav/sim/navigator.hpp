#pragma once
// The hybrid navigator of the paper's Algorithm 1 (SPEC section 5): improved JPS on the known,
// inflated grid -> cubic B-spline -> a sub-goal ahead on the curve -> DWA each cycle -> replan
// when a newly seen obstacle blocks the path, the robot deviates, no velocity is admissible, or
// progress stalls.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gridnav/control/dwa.hpp"
#include "gridnav/core/clearance.hpp"
#include "gridnav/plan/planner.hpp"
#include "gridnav/sim/sensor.hpp"
#include "gridnav/sim/spacetime.hpp"
#include "gridnav/sim/tracker.hpp"
#include "gridnav/sim/world.hpp"
#include "gridnav/smooth/smoother.hpp"

namespace gridnav::sim {

struct NavigatorParams {
  std::string planner = "jps-improved";
  plan::PlannerOptions planner_options;
  control::DwaParams dwa = control::DwaParams::improved();
  double inflation = -1.0;        // [m] planning inflation; < 0: robot radius + half a cell
  bool square_inflation = false;  // inflate by a square window of that half-size (BARN's c-space)
  bool tight_fallback = true;     // no path: plan again with the inflation 0.01 cell smaller
  double sample_spacing = 0.5;    // [m] of the smoothed reference path
  smooth::SplineKind spline = smooth::SplineKind::Approximate;  // how the reference is smoothed
  double lookahead = 1.5;           // [m] the sub-goal is this far along the reference path
  bool adaptive_lookahead = false;  // [ours] and at least |v| * predict_time + 0.5 m
  double goal_tolerance = 0.3;      // [m]
  double deviation = 1.0;           // [m] replan when the robot is farther from the path
  double stall_time = 10.0;         // [s] replan when the path left to drive (along the reference,
  double stall_progress = 0.3;      // [m] from the robot) has not shrunk by this much for stall_time
  double recovery_time = 4.0;       // [s] after a stall, for this long (0: no recovery): the
                                    // sub-goal only max(2 cells, radius) ahead, forward rollouts
                                    // first, and with none free a turn on the spot towards room
  double sensor_range = 3.0;        // [m] unknown cells and movers are seen within this range
  bool line_of_sight = false;       // sensing needs a free line to the cell or mover
  TrackerParams tracker;            // the navigator's own estimate of the movers' velocities
  bool sensing_speed_limit = true;  // v <= sqrt(2 a (sensor_range - radius - one cell))
  bool replan = true;               // false: plan once (the ablation "DWA follows a fixed path")
  // [ours] Crossing movers' lanes: where the path ahead runs through a tracked mover's lane
  // (where it has been seen, and its straight course ahead), the robot crosses only when it can
  // be through before the mover can be there (a place ahead of it in a straight line at its
  // speed, one behind it only after the farthest place of its lane ahead), with lane_margin_time
  // to spare, and otherwise waits before the lane; waiting longer than lane_replan_time, it plans
  // again with the lane blocked. Off by default: measured (README), it does not pay its way yet.
  bool lane_gate = false;
  double lane_margin_time = 3.0;    // [s]
  double lane_replan_time = 15.0;   // [s]
  double lane_hold_distance = 0.5;  // [m] the robot waits this far before the lane (along the path)
  double lane_clearance = 0.2;      // [m] a path sample whose robot would come this close to a
                                    // mover on its lane is in the lane
  // [ours] Following distance: behind a tracked mover ahead on the robot's line that moves away,
  // closer than follow_distance, the robot is no faster than the mover (slower the closer), so
  // that when the mover turns back it has room to turn off its line (the paper's robot needs
  // 5 s to turn 90 degrees, a mover 1 m from it at 0.2 m/s is there in 5 s). 0: off. Only with
  // the DWA's evasion, which backs the stopped robot away (without it, 51 of 100 draws of the
  // standard map collided).
  double follow_distance = 0.0;  // [m] free distance
  // [ours, nav2's] Plan on a costmap: the planning grid's cells keep their lethal meaning, and
  // astar / dijkstra add nav2's inflation costs (from the inflation out to cost_inflation_radius
  // from an obstacle, falling off at cost_scaling_factor), each move weighted by
  // planner_options.cost.travel_multiplier (the JPS family ignores the costs); the DWA's
  // clearance critic reads the same inflation (DwaPlanner::read_costmap).
  bool costmap = false;
  // [ours] Space-time sub-goal (sim/spacetime.hpp): with a tracked mover in the way, a
  // time-expanded search over the next spacetime_horizon seconds (the movers predicted by their
  // tracks, the margin growing by spacetime_growth per second) says where the robot can be out of
  // every predicted sweep; the sub-goal is its point spacetime_lead seconds ahead (5 and 5 s
  // chosen on the dynamic suite's tuning seeds, README; a nearer lead, 1 s, held the robot back
  // behind a sub-goal its rollouts passed: 53% of the hard worlds reached). Off by default, on in
  // the dynamic suite's improved evaluation; on the paper's maps of 1 m cells the lattice is
  // coarse (complex_dynamic: 85 of 100 draws reached instead of 99, the robot backing out of a
  // mover's corridor and replanning a longer route; README).
  bool spacetime = false;
  double spacetime_horizon = 5.0;  // [s]
  double spacetime_lead = 5.0;     // [s]
  double spacetime_margin = 0.1;   // [m] beyond the robot's radius
  double spacetime_growth = 0.1;   // [m/s]
  double spacetime_period = 0.2;   // [s] searched at most this often; between, the last plan
  // [ours] Stepping aside for a mover on the space-time sub-goal is no deviation from the path:
  // the deviation allowance grows to how far off the path the robot is meanwhile, so it comes back
  // to the path instead of replanning from the side way (which may choose another route). Off:
  // not better on the dynamic suite's tuning seeds (README).
  bool spacetime_keeps_path = false;
  double cost_inflation_radius = 0.55;  // [m] from the obstacles' centres (nav2's inflation_radius)
  double cost_scaling_factor = 10.0;    // [1/m]
  /// Throws std::invalid_argument naming a bad value.
  void validate() const;
  /// The space-time search these settings ask for on a grid of this resolution: at 0.9 v_max, on a
  /// lattice of at least 0.2 m, for a robot of this radius.
  SpaceTimeParams spacetime_search(double resolution, double robot_radius) const;
  /// The sensor of a robot with these settings (range and line of sight), with the given noise.
  SensorParams sensor(double position_noise = 0.0, uint64_t seed = 0) const;
};

/// Every number and switch of NavigatorParams, once (name = the scenario's `navigator:` key,
/// unit, valid range, help; track_lifetime is tracker.lifetime). The scenario reader,
/// validate(), the Python properties and `gridnav params` are made from it.
const std::vector<Param<NavigatorParams>>& navigator_param_table();

/// [m/s] The following distance's speed limit for a robot at `pose` (disc of robot_radius):
/// the least over the movers ahead on its line (laterally within their size, the robot's radius
/// and 0.2 m) moving away from it, with a free distance below `distance`, of their speed away
/// times (gap - 0.3) / (distance - 0.3) clamped to [0, 1]; +inf when none (or distance <= 0.3).
double follow_speed_limit(Pose2D pose, const std::vector<control::MovingObstacle>& movers,
                          double robot_radius, double distance);

/// Why the navigator plans again (SPEC section 5, step 5).
enum class ReplanReason {
  None,
  Blocked,       // a newly seen obstacle lies on the path ahead
  Deviation,     // the robot is farther than `deviation` from the path
  NoAdmissible,  // DWA found no admissible velocity
  Stall,         // the path left has not shrunk for stall_time
  MoverLane,     // waiting before a mover's lane for lane_replan_time: plan with the lane blocked
};
/// "blocked", "deviation", "no_admissible", "stall", "mover_lane" ("" for None): the trace's words.
const char* to_string(ReplanReason r);

/// What one control cycle decided.
struct NavigatorStep {
  control::Twist2D command;
  Point2D subgoal;
  bool replanned = false;
  ReplanReason replan_reason = ReplanReason::None;
  std::vector<Cell> revealed;  // static cells newly seen this cycle
  bool no_admissible = false;
  bool no_path = false;                         // a replan found no path (the robot brakes)
  bool evasive = false;                         // DWA evaded the movers (no admissible rollout)
  bool holding = false;                         // waiting before a mover's lane
  bool spacetime = false;                       // the sub-goal is the space-time search's
  std::vector<control::MovingObstacle> movers;  // the tracked movers DWA avoided (at this cycle's t)
  control::DwaResult dwa;                       // this cycle's DWA: every sampled (v, omega), its score
};

/// [s] how far ahead a tracked mover's straight course counts as its lane too.
inline constexpr double kRayTime = 30.0;

class Navigator {
 public:
  /// The navigator takes the world's geometry and its initial known map, never the truth nor
  /// the movers: those it learns from observations.
  Navigator(const World& world, const NavigatorParams& params);

  /// Plans the first path from the start; false when none exists.
  bool start(Pose2D pose, Point2D goal);
  /// One control cycle at time obs.t (throws std::logic_error before start()): take in the observation,
  /// decide, maybe replan.
  NavigatorStep step(const Observation& obs, Pose2D pose, control::Twist2D velocity);

  const std::vector<smooth::PathSample>& reference() const { return reference_; }
  const std::vector<Cell>& jump_points() const { return jump_points_; }
  const Grid& belief() const { return belief_; }
  int replans() const { return replans_; }
  /// False after the last (re)plan found no path on the known map.
  bool has_path() const { return has_path_; }
  /// Keep the expanded nodes of each plan (for pictures and the replay page); off by default.
  void record_search(bool on) { record_search_ = on; }
  /// The expanded nodes of the last plan, with record_search(true).
  const std::vector<Cell>& expanded() const { return expanded_; }
  /// The movers as the navigator believes them to be.
  const MoverTracker& tracker() const { return tracker_; }

 private:
  // The stages of one cycle, in order.
  ReplanReason update_belief(const Observation& obs);
  ReplanReason track_progress(Point2D p);
  ReplanReason check_stall(Point2D p, double t);
  ReplanReason lane_gate(Point2D p, double t, double v);
  double hold_limit(Point2D p) const;
  /// [m] along the reference: where the robot at p is (never behind the sample reached).
  double arc_position(Point2D p) const;
  void replan(ReplanReason why, Pose2D pose, double t, NavigatorStep& out);
  Point2D choose_subgoal(control::Twist2D velocity, double t) const;
  double speed_limit(Point2D p) const;
  /// The space-time search's sub-goal when a tracked mover is in the way (else false).
  bool spacetime_subgoal(Point2D p, double t, NavigatorStep& out);
  SpaceTimePath search_spacetime(Point2D p, const std::vector<control::MovingObstacle>& movers);
  double path_clearance() const;
  void recover_by_turning(Pose2D pose, control::Twist2D velocity, Point2D subgoal, NavigatorStep& out) const;

  bool replan_from(Pose2D pose, const std::vector<Cell>& closed = {});
  void adopt(const std::vector<Cell>& waypoints, Point2D from);
  /// The cells a mover's lane covers, inflated like the map.
  std::vector<Cell> lane_cells(const Track& k) const;
  /// The maps from the belief: all of them, or with `added` (the cells just revealed) the
  /// planning grid updated where they inflate (the same grid) and the clearance estimate where
  /// their nearest obstacles changed.
  void rebuild_maps(const std::vector<Cell>* added = nullptr);
  Grid inflated(double radius) const;
  /// The square inflation's half-window [cells] for `radius` [m].
  int32_t square_cells(double radius) const;
  /// planning_ updated for one more obstacle cell of the belief.
  void add_to_planning(Cell c);
  /// The configured global planner on `grid` (with the costmap's costs when there is one).
  std::unique_ptr<plan::GlobalPlanner> planner_on(const Grid& grid) const;
  Cell free_cell_near(Cell c) const;
  Cell cell_of(Point2D p) const;
  double remaining(Point2D p) const;

  NavigatorParams params_;
  double resolution_;
  Point2D origin_;
  CellShape shape_;
  Grid belief_;
  Grid planning_;
  bool planning_tight_ = false;       // planning_ is the tight fallback's (not inflated(inflation_))
  std::unique_ptr<Costmap> costmap_;  // with params.costmap: the costs astar / dijkstra add
  double inflation_ = 0.0;
  double robot_reach_ = 0.0;  // [m] the robot's bounding radius (a polygon's circumscribed), once
  std::unique_ptr<ClearanceMap> clearance_;
  std::unique_ptr<control::DwaPlanner> dwa_;
  Point2D goal_;
  std::vector<smooth::PathSample> reference_;
  std::vector<Cell> jump_points_;
  std::vector<Cell> expanded_;
  bool record_search_ = false;
  size_t progress_ = 0;               // index of the reference sample the robot has reached
  double deviation_allowance_ = 0.0;  // [m] how far off the path the robot was when it was planned
  double off_path_ = 0.0;             // [m] how far off the path the robot is (this cycle's)
  int replans_ = 0;
  bool has_path_ = false;
  bool started_ = false;  // start() ran: step() has a goal
  double stall_since_ = 0.0;
  double recover_until_ = -1.0;
  double stall_best_ = 1e300;
  MoverTracker tracker_;
  std::unique_ptr<SpaceTimePlanner> spacetime_;  // with the goal's cost to go on planning_
  bool spacetime_stale_ = true;                  // planning_ changed: the cost to go is old
  SpaceTimePath spacetime_path_;                 // the last search's plan (ok and constrained, or none)
  double spacetime_at_ = -1e300;                 // [s] when it was searched
  double hold_s_ = -1.0;      // [m] along the reference: wait here (< 0: no lane to wait for)
  double hold_since_ = -1.0;  // [s]
  int hold_track_ = -1;       // the track whose lane the robot waits for
  int crossing_track_ = -1;   // the track whose lane the robot has started to cross
};

}  // namespace gridnav::sim
