#pragma once
// The navigator's own picture of the movers: constant-velocity tracks (alpha-beta filters) fed
// by the sensor's detections, associated by nearest neighbour, dropped when unseen too long.
#include <vector>

#include "gridnav/control/dwa.hpp"
#include "gridnav/core/param_table.hpp"
#include "gridnav/sim/sensor.hpp"

namespace gridnav::sim {

struct TrackerParams {
  double alpha = 0.8;  // position gain of the alpha-beta filter, in (0, 1]
  double beta = 0.5;   // velocity gain, in (0, 2); the filter is stable for beta < 4 - 2 alpha
  /// [m] the detections' position noise (standard deviation); 0: each detection's stated sigma.
  /// When it is > 0 the gains are the steady-state Kalman gains of a constant-velocity model with
  /// process_noise (Kalata's tracking index) instead of alpha and beta.
  double measurement_noise = 0.0;
  double process_noise = 0.1;  // [m/s^2] standard deviation of a mover's acceleration
  double gate = 1.0;           // [m] a detection farther than this from a track's prediction starts
                               // a new track
  double lifetime = 2.0;       // [s] a track not seen for this long is dropped (it coasts until then)
  double lane_spacing = 0.25;  // [m] between the remembered positions of a track (its lane)
  int lane_max = 400;          // positions remembered per track (the oldest go first)
  /// [s] a track's motion is forecast this far by replaying its past (the last time it passed
  /// here in this direction: its turn at a lane's end, a loop's corner); 0: constant velocity.
  double forecast_time = 10.0;
  double history_time = 300.0;  // [s] of past positions kept per mover, dropped tracks' too
  double match_radius = 0.3;    // [m] a past position this close, heading the same way, is replayed
  /// [m] a detection this far from its track's prediction (and 4 times farther than the track's
  /// running RMS innovation, the sensor's scatter) is a manoeuvre, a mover turning back at its
  /// lane's end: the velocity restarts from the last two detections instead of being filtered
  /// towards the new one over several cycles; 0: off.
  double maneuver_gate = 0.03;
  /// Throws std::invalid_argument naming a bad value.
  void validate() const;
};

/// The alpha-beta gains of a constant-velocity track, for detections every dt seconds with
/// position noise sigma [m] (> 0) and movers accelerating with standard deviation accel
/// [m/s^2]: the steady-state Kalman filter's (Kalata 1984, from the tracking index
/// accel dt^2 / sigma).
struct AlphaBeta {
  double alpha = 1.0, beta = 2.0;
};
AlphaBeta steady_state_gains(double sigma, double accel, double dt);

/// Every field of TrackerParams, once (name, unit, valid range, help): validate() and the
/// Python properties are made from it.
const std::vector<Param<TrackerParams>>& tracker_param_table();

/// A detected position and when.
struct TimedPoint {
  double t = 0.0;  // [s]
  Point2D p;       // [m]
};

/// One tracked mover: estimated state at `updated`, outline, and where it has been.
struct Track {
  int id = 0;
  Point2D position;         // [m] filtered, at time `updated`
  Point2D velocity;         // [m/s] estimated; zero until the second detection
  Point2D detected;         // [m] the last detection associated
  double innovation = 0.0;  // [m^2] running mean square distance of its detections from prediction
  double radius = 0.5;
  bool box = false;
  Point2D half_extent{0.5, 0.5};
  double updated = 0.0;    // [s] time of the estimate
  double last_seen = 0.0;  // [s]
  int hits = 0;            // detections associated
  /// [m] where it has been seen: positions at least lane_spacing from each other (oldest first).
  /// A mover going back and forth or round a loop comes back along it.
  std::vector<Point2D> lane;
  double lane_speed = 0.0;          // [m/s] the fastest speed estimated (from the fourth detection on)
  std::vector<TimedPoint> history;  // every detection associated, oldest first (history_time)

  /// The track coasted to time t (constant velocity) as DWA predicts with.
  control::MovingObstacle at(double t) const;
};

class MoverTracker {
 public:
  explicit MoverTracker(const TrackerParams& params = {});
  /// Predict every track to obs.t, associate the detections (nearest first, within the gate),
  /// correct, start tracks for the rest, drop the stale ones.
  void update(const std::vector<MoverDetection>& detections, double t);
  const std::vector<Track>& tracks() const { return tracks_; }
  /// Every live track as a moving obstacle at time t, with its forecast (forecast_time).
  std::vector<control::MovingObstacle> predicted(double t, double dt = 0.1) const;
  /// Where track k will be at t + i * dt (i = 0, 1, ...; forecast_time): its past replayed from
  /// the last time it was within match_radius of here heading the same way (its own history, or
  /// a dropped track's of the same outline); empty when it has not been here before.
  std::vector<Point2D> forecast(const Track& k, double t, double dt) const;
  void clear() {
    tracks_.clear();
    retired_.clear();
  }

 private:
  void correct(Track& track, const MoverDetection& d, double t) const;
  void remember(Track& track, Point2D p, double t) const;
  void retire(double t);  // unseen for lifetime: into retired_ (its history kept history_time)

  TrackerParams params_;
  std::vector<Track> tracks_;
  std::vector<Track> retired_;  // dropped tracks, for their history
  int next_id_ = 0;
};

}  // namespace gridnav::sim
