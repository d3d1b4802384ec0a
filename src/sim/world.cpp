#include "gridnav/sim/world.hpp"

#include "gridnav/control/dwa.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace gridnav::sim {
namespace {

double dist(Point2D a, Point2D b) { return std::hypot(b.x - a.x, b.y - a.y); }

// The route as a closed walk: for back and forth, there and back again.
std::vector<Point2D> route(const Mover& m) {
  std::vector<Point2D> r = m.waypoints;
  if (m.loop) {
    r.push_back(m.waypoints.front());
  } else {
    for (size_t i = m.waypoints.size() - 1; i-- > 0;) r.push_back(m.waypoints[i]);
  }
  return r;
}

// Position and direction of travel at distance s along the closed walk.
void locate(const std::vector<Point2D>& r, double s, Point2D& at, Point2D& dir) {
  double total = 0.0;
  for (size_t i = 0; i + 1 < r.size(); ++i) total += dist(r[i], r[i + 1]);
  s = std::fmod(s, total);
  if (s < 0) s += total;
  for (size_t i = 0; i + 1 < r.size(); ++i) {
    const double len = dist(r[i], r[i + 1]);
    if (len <= 0.0) continue;
    if (s <= len || i + 2 == r.size()) {
      const double t = std::min(s / len, 1.0);
      at = {r[i].x + t * (r[i + 1].x - r[i].x), r[i].y + t * (r[i + 1].y - r[i].y)};
      dir = {(r[i + 1].x - r[i].x) / len, (r[i + 1].y - r[i].y) / len};
      return;
    }
    s -= len;
  }
}

}  // namespace

void Mover::validate() const {
  if (waypoints.size() < 2) throw std::invalid_argument("a mover needs at least two waypoints");
  double length = 0.0;
  for (size_t i = 0; i < waypoints.size(); ++i) {
    if (!(std::abs(waypoints[i].x) <= kMaxCoordinate) || !(std::abs(waypoints[i].y) <= kMaxCoordinate)) {
      throw std::invalid_argument("a mover waypoint must be finite and within +-1e7 m");
    }
    if (i > 0) length += dist(waypoints[i - 1], waypoints[i]);
  }
  if (!(length > 0.0)) throw std::invalid_argument("a mover's route has zero length");
  if (!std::isfinite(speed) || !(speed > 0.0)) throw std::invalid_argument("mover speed must be > 0");
  if (!std::isfinite(phase)) throw std::invalid_argument("mover phase must be finite");
  if (box ? !(half_extent.x > 0.0 && half_extent.y > 0.0 && std::isfinite(half_extent.x) &&
              std::isfinite(half_extent.y))
          : !(radius > 0.0 && std::isfinite(radius))) {
    throw std::invalid_argument("a mover's size must be finite and > 0");
  }
}

Point2D Mover::position(double t) const {
  Point2D at, dir;
  locate(route(*this), phase + speed * t, at, dir);
  return at;
}

Point2D Mover::velocity(double t) const {
  Point2D at, dir;
  locate(route(*this), phase + speed * t, at, dir);
  return {dir.x * speed, dir.y * speed};
}

double mover_gap(const Mover& m, Point2D p, double r, double t) {
  // The same disc and box geometry the DWA predicts with.
  return control::shape_gap(control::MovingObstacle::outline(m.radius, m.box, m.half_extent), m.position(t),
                            p, r);
}

double mover_gap(const Mover& m, Pose2D pose, const Footprint& f, double t) {
  if (f.is_disc()) return mover_gap(m, Point2D{pose.x, pose.y}, f.inscribed_radius(), t);
  return m.box ? footprint_box_gap(f, pose, m.position(t), m.half_extent)
               : footprint_disc_gap(f, pose, m.position(t), m.radius);
}

Cell World::cell_at(Point2D p) const { return gridnav::cell_at(p, origin, resolution); }

double World::static_gap(Pose2D pose, const Footprint& f, double cap) const {
  if (f.is_disc()) return static_gap(Point2D{pose.x, pose.y}, f.inscribed_radius(), cap);
  std::vector<Point2D> placed;
  f.place(pose, placed);
  // The map edge (a rectangle): the polygon's nearest point to it is a vertex.
  const double w = truth.width() * resolution, h = truth.height() * resolution;
  double best = std::numeric_limits<double>::infinity();
  for (const Point2D v : placed) {
    const double lx = v.x - origin.x, ly = v.y - origin.y;
    best = std::min({best, lx, ly, w - lx, h - ly});
  }
  if (best <= 0.0) return best;
  // Every blocked cell within reach of the circumscribed disc plus cap.
  const double reach = f.circumscribed_radius() + std::min(cap, best) + resolution;
  const double half = 0.5 * resolution;
  for_blocked_cells_near(
      truth, resolution, origin, {pose.x, pose.y}, reach, false, [&](int32_t x, int32_t y) {
        const Point2D c = centre({x, y});
        best = std::min(best, cell_shape == CellShape::Disc ? polygon_point_distance(placed, c) - half
                                                            : polygon_box_distance(placed, c, {half, half}));
      });
  return std::min(best, cap);
}

double World::gap(Pose2D pose, const Footprint& f, double t, double cap) const {
  if (f.is_disc()) return gap(Point2D{pose.x, pose.y}, f.inscribed_radius(), t, cap);
  double g = static_gap(pose, f, cap);
  for (const Mover& m : movers) g = std::min(g, mover_gap(m, pose, f, t));
  return g;
}

double World::static_gap(Point2D p, double r, double cap) const {
  // The map edge: the robot must stay inside.
  const double w = truth.width() * resolution, h = truth.height() * resolution;
  const double lx = p.x - origin.x, ly = p.y - origin.y;
  double best = std::min({lx, ly, w - lx, h - ly}) - r;
  if (best <= 0.0) return best;
  // Every blocked cell within reach of the disc plus cap.
  const double reach = r + std::min(cap, best) + resolution;
  const double half = 0.5 * resolution;
  for_blocked_cells_near(truth, resolution, origin, p, reach, false, [&](int32_t x, int32_t y) {
    const double cx = (x + 0.5) * resolution, cy = (y + 0.5) * resolution;
    double d = 0.0;
    if (cell_shape == CellShape::Disc) {
      d = std::hypot(lx - cx, ly - cy) - half;
    } else {
      const double ex = std::abs(lx - cx) - half, ey = std::abs(ly - cy) - half;
      d = ex <= 0.0 && ey <= 0.0 ? std::max(ex, ey) : std::hypot(std::max(ex, 0.0), std::max(ey, 0.0));
    }
    best = std::min(best, d - r);
  });
  return std::min(best, cap);
}

double World::gap(Point2D p, double r, double t, double cap) const {
  double g = static_gap(p, r, cap);
  for (const Mover& m : movers) g = std::min(g, mover_gap(m, p, r, t));
  return g;
}

void World::validate() const {
  if (truth.empty() || known.width() != truth.width() || known.height() != truth.height()) {
    throw std::invalid_argument("world: the known and true grids must have the same size");
  }
  for (int32_t y = 0; y < truth.height(); ++y) {
    for (int32_t x = 0; x < truth.width(); ++x) {
      if (known.blocked(x, y) && !truth.blocked(x, y)) {
        throw std::invalid_argument("world: known obstacle at cell (" + std::to_string(x) + ", " +
                                    std::to_string(y) + ") is not in the true map");
      }
    }
  }
  if (!(resolution > 0.0) || !(resolution <= kMaxResolution)) {
    throw std::invalid_argument("world: resolution must be in (0, 1000] m");
  }
  const double far_x = origin.x + truth.width() * resolution, far_y = origin.y + truth.height() * resolution;
  for (const double v : {origin.x, origin.y, far_x, far_y}) {
    if (!(std::abs(v) <= kMaxCoordinate))
      throw std::invalid_argument("world: the map must lie within +-1e7 m");
  }
  for (const Mover& m : movers) m.validate();
}

bool line_of_sight(const World& world, Point2D from, Point2D to, Cell target) {
  const double len = std::hypot(to.x - from.x, to.y - from.y);
  const int n = int(std::ceil(4.0 * len / world.resolution));
  // The sample's cell coordinates stepped by additions (no division a sample); where one is
  // within 1e-7 cell of a cell edge (the additions err by far less), the cell is taken the exact
  // way, as World::cell_at takes it: the same cells.
  const double ux = (from.x - world.origin.x) / world.resolution,
               uy = (from.y - world.origin.y) / world.resolution;
  const double sx = (to.x - from.x) / world.resolution / n, sy = (to.y - from.y) / world.resolution / n;
  auto clear_of_edges = [](double u) {
    const double frac = u - std::floor(u);
    return std::abs(u) < 1e9 && frac > 1e-7 && frac < 1.0 - 1e-7;
  };
  for (int k = 1; k < n; ++k) {
    const double ax = ux + k * sx, ay = uy + k * sy;
    Cell on{int32_t(std::floor(ax)), int32_t(std::floor(ay))};
    if (!clear_of_edges(ax) || !clear_of_edges(ay)) {
      const double f = double(k) / n;
      on = world.cell_at({from.x + f * (to.x - from.x), from.y + f * (to.y - from.y)});
    }
    if (!(on == target) && world.truth.in_bounds(on) && world.truth.blocked(on)) return false;
  }
  return true;
}

std::vector<Cell> sense_static(const World& world, Grid& belief, Point2D p, double range,
                               bool line_of_sight_only) {
  std::vector<Cell> found;
  const Cell c = world.cell_at(p);
  const auto reach = int32_t(std::ceil(range / world.resolution)) + 1;
  for (int32_t y = std::max(0, c.y - reach); y <= std::min(world.truth.height() - 1, c.y + reach); ++y) {
    for (int32_t x = std::max(0, c.x - reach); x <= std::min(world.truth.width() - 1, c.x + reach); ++x) {
      if (!world.truth.blocked(x, y) || belief.blocked(x, y)) continue;
      const Point2D q = world.centre({x, y});
      // Farther than the range by more than hypot's rounding: out before the hypot (the same
      // cells are seen, sooner).
      const double dx = q.x - p.x, dy = q.y - p.y;
      if (dx * dx + dy * dy > range * range * (1.0 + 1e-9)) continue;
      if (std::hypot(dx, dy) > range) continue;
      if (line_of_sight_only && !line_of_sight(world, p, q, {x, y})) continue;
      belief.set_blocked(x, y, true);
      found.push_back({x, y});
    }
  }
  return found;
}

}  // namespace gridnav::sim
