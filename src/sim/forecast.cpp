// A track's forecast by replaying its own past: a mover that goes back and forth, or round a
// loop, comes back the way it went, and turns where it turned before. Constant velocity is the
// right guess on a mover's first pass and wrong at every turn after it (most of the collisions
// left in the dynamic suites came within 1.5 s of a mover turning at a waypoint).
#include <algorithm>
#include <cmath>

#include "gridnav/sim/tracker.hpp"

namespace gridnav::sim {
namespace {

constexpr double kMinSpeed = 0.02;  // [m/s] a slower track is forecast at constant velocity
constexpr double kSameWay = 0.9;    // cosine between the heading now and then
constexpr double kGap = 0.5;        // [s] a longer gap between detections ends a replay
constexpr int kSpan = 3;            // detections either side for a past heading

struct Match {
  const std::vector<TimedPoint>* history = nullptr;
  size_t index = 0;
  double distance = INFINITY;
};

// The unit heading of the history at i, from its neighbours (zero when it stood still).
Point2D heading_at(const std::vector<TimedPoint>& h, size_t i) {
  const size_t a = i >= size_t(kSpan) ? i - size_t(kSpan) : 0;
  const size_t b = std::min(h.size() - 1, i + size_t(kSpan));
  const double dx = h[b].p.x - h[a].p.x, dy = h[b].p.y - h[a].p.y, n = std::hypot(dx, dy);
  if (!(n > 1e-6) || h[b].t - h[a].t > 2.0 * kSpan * kGap) return {0.0, 0.0};
  return {dx / n, dy / n};
}

// The closest detection within `radius` of p heading along `dir`, on the latest earlier pass
// through here: searched from index `end` back, stopping once a match is followed (further back)
// by a detection farther than `pass` from p.
void match_pass(const std::vector<TimedPoint>& h, size_t end, Point2D p, Point2D dir, double radius,
                double pass, Match& best) {
  bool found = false;
  for (size_t i = end; i-- > 0;) {
    const double d = std::hypot(h[i].p.x - p.x, h[i].p.y - p.y);
    if (found && d > pass) return;
    if (d > radius || d >= best.distance) continue;
    const Point2D u = heading_at(h, i);
    if (u.x * dir.x + u.y * dir.y < kSameWay) continue;
    best = {&h, i, d};
    found = true;
  }
}

// Where the current pass began: the latest detection farther than `pass` from p.
size_t current_pass_start(const std::vector<TimedPoint>& h, Point2D p, double pass) {
  for (size_t i = h.size(); i-- > 0;) {
    if (std::hypot(h[i].p.x - p.x, h[i].p.y - p.y) > pass) return i + 1;
  }
  return 0;
}

}  // namespace

std::vector<Point2D> MoverTracker::forecast(const Track& k, double t, double dt) const {
  const double speed = std::hypot(k.velocity.x, k.velocity.y);
  if (!(params_.forecast_time > 0.0) || k.hits < 3 || !(speed > kMinSpeed) || !(dt > 0.0)) return {};
  const Point2D p = k.at(t).position, dir{k.velocity.x / speed, k.velocity.y / speed};
  const double pass = std::max(1.0, 4.0 * params_.match_radius);
  Match best;
  match_pass(k.history, current_pass_start(k.history, p, pass), p, dir, params_.match_radius, pass, best);
  if (!best.history) {
    // A mover that went out of sight and came back is a new track: its old one's history.
    for (const Track& r : retired_) {
      const bool same = r.box == k.box && std::abs(r.radius - k.radius) < 0.05 &&
                        std::abs(r.half_extent.x - k.half_extent.x) < 0.05 &&
                        std::abs(r.half_extent.y - k.half_extent.y) < 0.05;
      if (same) match_pass(r.history, r.history.size(), p, dir, params_.match_radius, pass, best);
    }
  }
  if (!best.history) return {};
  // Replay from the match, shifted to start here; where the history ends or has a gap, go on at
  // the last replayed velocity.
  const std::vector<TimedPoint>& h = *best.history;
  const TimedPoint& from = h[best.index];
  const Point2D shift{p.x - from.p.x, p.y - from.p.y};
  const auto n = size_t(std::ceil(params_.forecast_time / dt)) + 1;
  std::vector<Point2D> out;
  out.reserve(n);
  size_t j = best.index;
  Point2D last = p, velocity = k.velocity;
  for (size_t i = 0; i < n; ++i) {
    const double when = from.t + double(i) * dt;
    while (j + 1 < h.size() && h[j + 1].t <= when && h[j + 1].t - h[j].t <= kGap) ++j;
    const bool inside = j + 1 < h.size() && h[j + 1].t - h[j].t <= kGap;
    if (!inside) {
      if (i > 0) last = {last.x + velocity.x * dt, last.y + velocity.y * dt};
      out.push_back(last);
      continue;
    }
    const double f = (when - h[j].t) / (h[j + 1].t - h[j].t);
    const Point2D q{h[j].p.x + f * (h[j + 1].p.x - h[j].p.x) + shift.x,
                    h[j].p.y + f * (h[j + 1].p.y - h[j].p.y) + shift.y};
    if (i > 0) velocity = {(q.x - last.x) / dt, (q.y - last.y) / dt};
    last = q;
    out.push_back(q);
  }
  return out;
}

}  // namespace gridnav::sim
