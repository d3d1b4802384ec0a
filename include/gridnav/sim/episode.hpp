#pragma once
// One navigation episode in a simulated world, and its result and trace.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "gridnav/control/diff_drive.hpp"
#include "gridnav/sim/navigator.hpp"
#include "gridnav/sim/world.hpp"

namespace gridnav::sim {

struct EpisodeSpec {
  Pose2D start;
  Point2D goal;
  double time_limit = 200.0;  // [s]
  double d_safe = 0.5;        // [m] time closer than this is reported
  bool record_trace = true;
  /// With the trace: each plan's expanded nodes and each cycle's rollouts (up to
  /// kRolloutsKept of them), for the replay page. Larger traces.
  bool record_search = false;
  double sensor_noise = 0.0;  // [m] standard deviation of the detected movers' positions
  uint64_t seed = 0;          // of the sensor noise
};

/// One sampled velocity of a control cycle, kept for the replay page.
struct RolloutRecord {
  control::Twist2D command;
  bool admissible = false;
  bool chosen = false;
};
inline constexpr size_t kRolloutsKept = 32;

/// One control cycle of the trace.
struct TraceStep {
  double t = 0.0;
  Pose2D pose;
  control::Twist2D command;
  control::WheelSpeeds wheels;
  Point2D subgoal;
  double gap = 0.0;  // [m] free distance to everything after the step
  bool replanned = false;
  std::string replan_reason;
  std::vector<Cell> revealed;                    // static cells first seen this cycle
  std::vector<Point2D> movers;                   // mover positions at t
  std::vector<control::MovingObstacle> tracked;  // the navigator's tracks (position, velocity)
  bool evasive = false;                          // DWA evaded movers (no admissible rollout)
  bool holding = false;                          // waiting before a mover's lane
  std::vector<RolloutRecord> rollouts;           // with record_search: an even subset, the chosen one too
};

/// A global plan the navigator made: the first one (t = 0, reason "start") and every replan.
struct PlanRecord {
  double t = 0.0;
  std::string reason;
  bool found = false;  // false: no path (the robot brakes)
  std::vector<Cell> jump_points;
  std::vector<Point2D> reference;  // the smoothed path's samples [m]
  std::vector<Cell> expanded;      // with record_search: the search's expanded nodes
};

/// A contact between the robot and an obstacle (the episode ends at the first).
struct Contact {
  double t = 0.0;            // [s]
  int mover = -1;            // index of the mover hit, -1 for a static obstacle or the map edge
  double robot_speed = 0.0;  // [m/s] |v| at contact
  /// The robot drove into it: it moved (|v| > 1 cm/s) and its motion closed the gap. Otherwise
  /// it stood still or moved away and was hit.
  bool robot_moving_towards = false;
};

struct EpisodeResult {
  bool success = false, collision = false, timeout = false;
  bool no_path = false;  // no path on the known map: at the start, or still at the end
  double time_s = 0.0;
  double path_length = 0.0;      // [m] driven
  double min_clearance = 0.0;    // [m] least free distance over the run
  double time_below_safe = 0.0;  // [s] with free distance < d_safe
  int replans = 0;
  int steps = 0;
  // [us] the navigator's control cycle: mean, the median, the 95th and 99th percentiles (nearest
  // rank) and the slowest
  double mean_cycle_us = 0.0, p50_cycle_us = 0.0, p95_cycle_us = 0.0, p99_cycle_us = 0.0, max_cycle_us = 0.0;
  std::vector<double> cycle_us;   // [us] each control cycle's compute (the navigator's step)
  std::vector<Contact> contacts;  // empty, or the contact that ended the run
  std::vector<TraceStep> trace;
  std::vector<PlanRecord> plans;  // recorded with the trace
};

/// At most this many control cycles an episode (time_limit / dt): a trace of a million cycles
/// is about 0.5 GB.
inline constexpr double kMaxEpisodeCycles = 1e6;
/// Throws std::invalid_argument for an episode whose time_limit / dt exceeds kMaxEpisodeCycles
/// ("time_limit ... at most ..."), or whose time_limit or d_safe is not a finite number > 0.
void check_episode(const EpisodeSpec& spec, const NavigatorParams& params);

/// Runs the navigator from spec.start until it is within goal_tolerance of the goal, collides,
/// or runs out of time. The robot moves on exact arcs; collision is checked between steps by
/// certified subdivision (free distance is 1-Lipschitz in time with the robot's and the
/// movers' speeds). Deterministic: the same world and spec give the same trace.
/// `interrupt_check`, when set, is called before each control cycle; throwing stops the episode
/// with that exception (the Python module checks for Ctrl-C there).
EpisodeResult run_episode(const World& world, const EpisodeSpec& spec, const NavigatorParams& params,
                          const std::function<void()>& interrupt_check = {});

}  // namespace gridnav::sim
