#include "gridnav/sim/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>

namespace gridnav::sim {
namespace {
constexpr double kInnovationGain = 0.1;  // of the running mean square innovation per detection
}  // namespace

const std::vector<Param<TrackerParams>>& tracker_param_table() {
  using T = TrackerParams;
  using Row = Param<T>;
  constexpr double kInf = INFINITY;
  static const std::vector<Row> table{
      Row::make_number("alpha", "", "position gain of the alpha-beta filter", 0.0, 1.0, true, false,
                       [](T& p) -> double& { return p.alpha; }),
      Row::make_number("beta", "", "velocity gain (stable for beta < 4 - 2 alpha)", 0.0, 4.0, true, true,
                       [](T& p) -> double& { return p.beta; }),
      Row::make_number("measurement_noise", "m",
                       "position noise of the detections (0: each detection's stated sigma); when > 0 "
                       "the gains are the steady-state Kalman gains instead of alpha and beta",
                       0.0, kInf, false, false, [](T& p) -> double& { return p.measurement_noise; }),
      Row::make_number("process_noise", "m/s^2", "standard deviation of a mover's acceleration (with noise)",
                       0.0, kInf, true, false, [](T& p) -> double& { return p.process_noise; }),
      Row::make_number("gate", "m", "a detection farther than this from every prediction starts a new track",
                       0.0, kInf, true, false, [](T& p) -> double& { return p.gate; }),
      Row::make_number("lifetime", "s", "a track not seen for this long is dropped (it coasts until then)",
                       0.0, kInf, false, false, [](T& p) -> double& { return p.lifetime; }),
      Row::make_number("lane_spacing", "m", "between the remembered positions of a track (its lane)", 0.0,
                       kInf, true, false, [](T& p) -> double& { return p.lane_spacing; }),
      Row::make_integer("lane_max", "positions remembered per track (the oldest go first)", 2, 100000,
                        [](T& p) -> int& { return p.lane_max; }),
      Row::make_number("forecast_time", "s",
                       "a track's motion is forecast this far by replaying its past from the last time it "
                       "passed here heading the same way (0: constant velocity)",
                       0.0, 100.0, false, false, [](T& p) -> double& { return p.forecast_time; }),
      Row::make_number("history_time", "s", "past positions kept per mover (dropped tracks' too)", 0.0,
                       3600.0, false, false, [](T& p) -> double& { return p.history_time; }),
      Row::make_number("match_radius", "m", "a past position this close, heading the same way, is replayed",
                       0.0, kInf, true, false, [](T& p) -> double& { return p.match_radius; }),
      Row::make_number("maneuver_gate", "m",
                       "a detection this far from its prediction restarts the track's velocity from the "
                       "last two detections (a mover turning back); 0: off",
                       0.0, kInf, false, false, [](T& p) -> double& { return p.maneuver_gate; }),
  };
  return table;
}

void TrackerParams::validate() const {
  check_ranges(tracker_param_table(), *this, "tracker parameter");
  if (!(beta < 4.0 - 2.0 * alpha)) {
    throw std::invalid_argument("tracker parameter 'beta' must be < 4 - 2 alpha (" +
                                number_text(4.0 - 2.0 * alpha) + ") for a stable filter, got " +
                                number_text(beta));
  }
}

AlphaBeta steady_state_gains(double sigma, double accel, double dt) {
  const double lambda = accel * dt * dt / sigma;  // the tracking index
  const double r = (4.0 + lambda - std::sqrt(8.0 * lambda + lambda * lambda)) / 4.0;
  AlphaBeta g;
  g.alpha = 1.0 - r * r;
  g.beta = 2.0 * (2.0 - g.alpha) - 4.0 * std::sqrt(1.0 - g.alpha);
  return g;
}

control::MovingObstacle Track::at(double t) const {
  const double dt = t - updated;
  control::MovingObstacle o = control::MovingObstacle::outline(radius, box, half_extent);
  o.position = {position.x + velocity.x * dt, position.y + velocity.y * dt};
  o.velocity = velocity;
  return o;
}

MoverTracker::MoverTracker(const TrackerParams& params) : params_(params) { params_.validate(); }

void MoverTracker::correct(Track& k, const MoverDetection& d, double t) const {
  const double dt = t - k.updated;
  const Point2D pred{k.position.x + k.velocity.x * dt, k.position.y + k.velocity.y * dt};
  const Point2D r{d.position.x - pred.x, d.position.y - pred.y};
  // A manoeuvre: farther from the prediction than the gate and than 4 times the track's usual
  // innovation (a noisy sensor's scatter is no manoeuvre).
  const double e = std::hypot(r.x, r.y);
  const bool maneuver = params_.maneuver_gate > 0.0 && k.hits >= 3 &&
                        e > std::max(params_.maneuver_gate, 4.0 * std::sqrt(k.innovation));
  if (k.hits >= 2 && !maneuver) k.innovation += kInnovationGain * (e * e - k.innovation);
  if ((k.hits == 1 || maneuver) && dt > 0.0) {
    // Two-point start (and restart): the velocity from the last two detections.
    k.velocity = {(d.position.x - k.detected.x) / dt, (d.position.y - k.detected.y) / dt};
    k.position = d.position;
  } else {
    const double sigma = params_.measurement_noise > 0.0 ? params_.measurement_noise : d.sigma;
    const AlphaBeta g = sigma > 0.0 && dt > 0.0 ? steady_state_gains(sigma, params_.process_noise, dt)
                                                : AlphaBeta{params_.alpha, params_.beta};
    k.position = {pred.x + g.alpha * r.x, pred.y + g.alpha * r.y};
    if (dt > 0.0) {
      k.velocity.x += g.beta / dt * r.x;
      k.velocity.y += g.beta / dt * r.y;
    }
  }
  k.radius = d.radius;
  k.box = d.box;
  k.half_extent = d.half_extent;
  k.detected = d.position;
  k.updated = k.last_seen = t;
  ++k.hits;
  if (k.hits >= 4) k.lane_speed = std::max(k.lane_speed, std::hypot(k.velocity.x, k.velocity.y));
  const bool known = std::any_of(k.lane.begin(), k.lane.end(), [&](Point2D q) {
    return std::hypot(d.position.x - q.x, d.position.y - q.y) < params_.lane_spacing;
  });
  if (!known) {
    k.lane.push_back(d.position);
    if (int(k.lane.size()) > params_.lane_max) k.lane.erase(k.lane.begin());
  }
  remember(k, d.position, t);
}

void MoverTracker::remember(Track& k, Point2D p, double t) const {
  if (!(params_.forecast_time > 0.0)) return;
  k.history.push_back({t, p});
  const auto old = std::find_if(k.history.begin(), k.history.end(),
                                [&](const TimedPoint& h) { return t - h.t <= params_.history_time; });
  k.history.erase(k.history.begin(), old);
}

void MoverTracker::update(const std::vector<MoverDetection>& detections, double t) {
  // Gated pairs, nearest first; each track and detection is used once.
  std::vector<std::tuple<double, size_t, size_t>> pairs;
  for (size_t k = 0; k < tracks_.size(); ++k) {
    const Point2D p = tracks_[k].at(t).position;
    for (size_t d = 0; d < detections.size(); ++d) {
      const double e = std::hypot(detections[d].position.x - p.x, detections[d].position.y - p.y);
      if (e <= params_.gate) pairs.emplace_back(e, k, d);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<uint8_t> track_used(tracks_.size(), 0), detection_used(detections.size(), 0);
  for (const auto& [e, k, d] : pairs) {
    if (track_used[k] || detection_used[d]) continue;
    track_used[k] = detection_used[d] = 1;
    correct(tracks_[k], detections[d], t);
  }
  for (size_t d = 0; d < detections.size(); ++d) {
    if (detection_used[d]) continue;
    const MoverDetection& m = detections[d];
    Track k;
    k.id = next_id_++;
    k.position = k.detected = m.position;
    k.radius = m.radius;
    k.box = m.box;
    k.half_extent = m.half_extent;
    k.updated = k.last_seen = t;
    k.hits = 1;
    k.lane = {m.position};
    remember(k, m.position, t);
    tracks_.push_back(std::move(k));
  }
  retire(t);
}

void MoverTracker::retire(double t) {
  for (Track& k : tracks_) {
    if (t - k.last_seen > params_.lifetime && !k.history.empty()) retired_.push_back(std::move(k));
  }
  std::erase_if(tracks_, [&](const Track& k) { return t - k.last_seen > params_.lifetime; });
  std::erase_if(retired_, [&](const Track& k) { return t - k.last_seen > params_.history_time; });
}

std::vector<control::MovingObstacle> MoverTracker::predicted(double t, double dt) const {
  std::vector<control::MovingObstacle> out;
  out.reserve(tracks_.size());
  for (const Track& k : tracks_) {
    control::MovingObstacle o = k.at(t);
    std::vector<Point2D> f = forecast(k, t, dt);
    if (!f.empty()) {
      o.future = std::make_shared<const std::vector<Point2D>>(std::move(f));
      o.future_dt = dt;
    }
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace gridnav::sim
