#pragma once
// The episode's encounters with movers: the stretches when a mover came near the robot, and how
// the robot drove through them (the paper's Figure 10 reads them as "slows" and "steers").
#include <vector>

#include "gridnav/control/moving_obstacle.hpp"
#include "gridnav/sim/episode.hpp"
#include "gridnav/sim/world.hpp"

namespace gridnav::sim {

/// A stretch of an episode when a mover was near the robot (surface to surface, within the
/// distance mover_encounters was given), and how the robot drove through it.
struct Encounter {
  int mover = 0;            // index in the world's movers
  double t_begin = 0.0;     // [s]
  double t_end = 0.0;       // [s]
  double min_distance = 0;  // [m] surface to surface
  double v_before = 0.0;    // [m/s] at t_begin
  double v_min = 0.0;       // [m/s] least during the stretch
  double omega_peak = 0.0;  // [rad/s] largest |omega| during the stretch
  /// Attributed: compared with the same scenario run without movers, step by step at the nearest
  /// place that run passed (else with the robot's own speed before the stretch).
  bool attributed = false;
  double v_alone = 0.0;           // [m/s] the run without movers where this one was slowest
  double omega_difference = 0.0;  // [rad/s] the largest |omega - omega there|
  bool slowed = false;            // below 0.8 of the run without movers' speed there (v_min < 0.8 v_before)
  bool steered = false;           // omega differing from it by more than 0.05 rad/s (omega_peak > 0.2 rad/s)
};

/// The encounters of a trace, in time order: `outlines` are the movers' shapes (their positions
/// are each step's TraceStep::movers), the robot a disc of robot_radius. Throws
/// std::invalid_argument for a distance that is not a positive number, or a step with another
/// number of movers than outlines. With `alone` (the trace of the same scenario without movers,
/// non-empty), each encounter is attributed against it (Encounter::attributed).
std::vector<Encounter> mover_encounters(const std::vector<control::MovingObstacle>& outlines,
                                        const std::vector<TraceStep>& trace, double robot_radius,
                                        double distance = 2.0, const std::vector<TraceStep>* alone = nullptr);
/// The same for an episode of `world` run with record_trace.
std::vector<Encounter> mover_encounters(const World& world, const EpisodeResult& episode, double robot_radius,
                                        double distance = 2.0, const std::vector<TraceStep>* alone = nullptr);

/// [1/s] How often the angular acceleration changes sign, per second of the trace (steps where
/// omega does not change are skipped): the v/omega chatter of a run. 0 for fewer than 3 steps.
double angular_chatter(const std::vector<TraceStep>& trace);

}  // namespace gridnav::sim
