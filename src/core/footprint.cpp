#include "gridnav/core/footprint.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace gridnav {
namespace {

double cross(Point2D o, Point2D a, Point2D b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// Whether segments ab and cd share a point (touching counts).
bool segments_meet(Point2D a, Point2D b, Point2D c, Point2D d) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  auto on = [](Point2D p, Point2D q, Point2D r, double c) {  // r on segment pq, given collinear
    return c == 0.0 && std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
           r.y <= std::max(p.y, q.y);
  };
  return on(c, d, a, d1) || on(c, d, b, d2) || on(a, b, c, d3) || on(a, b, d, d4);
}

double segment_distance(Point2D a, Point2D b, Point2D c, Point2D d) {
  if (segments_meet(a, b, c, d)) return 0.0;
  return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d),
                   point_segment_distance(c, a, b), point_segment_distance(d, a, b)});
}

bool inside(const std::vector<Point2D>& poly, Point2D q) {  // crossing number; boundary either way
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Point2D a = poly[i], b = poly[j];
    if ((a.y > q.y) != (b.y > q.y) && q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

std::string point_text(Point2D p) {
  auto n = [](double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  };
  return "[" + n(p.x) + ", " + n(p.y) + "]";
}

// Throws when two edges that are not neighbours meet (or neighbours overlap beyond their vertex).
void check_simple(const std::vector<Point2D>& v) {
  const size_t n = v.size();
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      const bool neighbours = j == i + 1 || (i == 0 && j == n - 1);
      const Point2D a = v[i], b = v[(i + 1) % n], c = v[j], d = v[(j + 1) % n];
      if (neighbours) {
        // They share one vertex; they must not fold back onto each other.
        const Point2D shared = j == i + 1 ? b : a, other1 = j == i + 1 ? a : b, other2 = j == i + 1 ? d : c;
        const double cr = cross(shared, other1, other2);
        const double dot =
            (other1.x - shared.x) * (other2.x - shared.x) + (other1.y - shared.y) * (other2.y - shared.y);
        if (cr == 0.0 && dot > 0.0) {
          throw std::invalid_argument("footprint: edges " + std::to_string(i) + " and " + std::to_string(j) +
                                      " fold back onto each other");
        }
        continue;
      }
      if (segments_meet(a, b, c, d)) {
        throw std::invalid_argument("footprint: edges " + std::to_string(i) + " (" + point_text(a) + " to " +
                                    point_text(b) + ") and " + std::to_string(j) + " (" + point_text(c) +
                                    " to " + point_text(d) +
                                    ") cross: the polygon must not intersect itself");
      }
    }
  }
}

}  // namespace

double point_segment_distance(Point2D p, Point2D a, Point2D b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  const double t = len2 > 0.0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

Footprint Footprint::disc(double r) {
  if (!(r > 0.0) || !std::isfinite(r))
    throw std::invalid_argument("footprint: a disc's radius must be > 0 and finite");
  Footprint f;
  f.inscribed_ = f.circumscribed_ = r;
  return f;
}

Footprint Footprint::polygon(std::vector<Point2D> v) {
  if (v.size() < 3) {
    throw std::invalid_argument("footprint: a polygon needs at least 3 vertices, got " +
                                std::to_string(v.size()));
  }
  if (v.size() > kMaxVertices) {
    throw std::invalid_argument("footprint: at most " + std::to_string(kMaxVertices) + " vertices, got " +
                                std::to_string(v.size()));
  }
  for (size_t i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i].x) || !std::isfinite(v[i].y) || std::abs(v[i].x) > 1e3 ||
        std::abs(v[i].y) > 1e3) {
      throw std::invalid_argument("footprint: vertex " + std::to_string(i) +
                                  " must be finite and within 1000 m");
    }
  }
  check_simple(v);
  double area2 = 0.0;
  for (size_t i = 0; i < v.size(); ++i) area2 += cross({0, 0}, v[i], v[(i + 1) % v.size()]);
  if (area2 == 0.0) throw std::invalid_argument("footprint: the polygon has no area");
  if (area2 < 0.0) std::reverse(v.begin(), v.end());
  Footprint f;
  f.vertices_ = std::move(v);
  const double d = polygon_point_distance(f.vertices_, {0.0, 0.0});
  if (!(d < 0.0)) {
    throw std::invalid_argument("footprint: the robot's centre (0, 0) must lie inside the polygon");
  }
  f.inscribed_ = -d;
  for (const Point2D p : f.vertices_) f.circumscribed_ = std::max(f.circumscribed_, std::hypot(p.x, p.y));
  return f;
}

void Footprint::place(Pose2D pose, std::vector<Point2D>& out) const {
  const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
  out.resize(vertices_.size());
  for (size_t i = 0; i < vertices_.size(); ++i) {
    const Point2D p = vertices_[i];
    out[i] = {pose.x + c * p.x - s * p.y, pose.y + s * p.x + c * p.y};
  }
}

std::string Footprint::describe() const {
  auto n = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    return std::string(b);
  };
  if (is_disc()) return "disc of radius " + n(inscribed_) + " m";
  return "polygon of " + std::to_string(vertices_.size()) + " vertices (inscribed " + n(inscribed_) +
         " m, circumscribed " + n(circumscribed_) + " m)";
}

double polygon_point_distance(const std::vector<Point2D>& poly, Point2D q) {
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < poly.size(); ++i)
    d = std::min(d, point_segment_distance(q, poly[i], poly[(i + 1) % poly.size()]));
  return inside(poly, q) ? -d : d;
}

double polygon_box_distance(const std::vector<Point2D>& poly, Point2D c, Point2D h) {
  const std::vector<Point2D> box{
      {c.x - h.x, c.y - h.y}, {c.x + h.x, c.y - h.y}, {c.x + h.x, c.y + h.y}, {c.x - h.x, c.y + h.y}};
  // One inside the other (with no edges meeting): overlap.
  if (inside(poly, c)) return 0.0;
  for (const Point2D p : poly) {
    if (std::abs(p.x - c.x) <= h.x && std::abs(p.y - c.y) <= h.y) return 0.0;
  }
  double d = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < poly.size(); ++i) {
    const Point2D a = poly[i], b = poly[(i + 1) % poly.size()];
    for (size_t k = 0; k < 4; ++k) d = std::min(d, segment_distance(a, b, box[k], box[(k + 1) % 4]));
  }
  return d;
}

double footprint_disc_gap(const Footprint& f, Pose2D pose, Point2D centre, double radius) {
  if (f.is_disc()) return std::hypot(centre.x - pose.x, centre.y - pose.y) - f.inscribed_radius() - radius;
  std::vector<Point2D> placed;
  f.place(pose, placed);
  return polygon_point_distance(placed, centre) - radius;
}

double footprint_box_gap(const Footprint& f, Pose2D pose, Point2D centre, Point2D half) {
  if (f.is_disc()) {
    const double ex = std::abs(pose.x - centre.x) - half.x, ey = std::abs(pose.y - centre.y) - half.y;
    const double r = f.inscribed_radius();
    if (ex <= 0.0 && ey <= 0.0) return std::max(ex, ey) - r;
    return std::hypot(std::max(ex, 0.0), std::max(ey, 0.0)) - r;
  }
  std::vector<Point2D> placed;
  f.place(pose, placed);
  return polygon_box_distance(placed, centre, half);
}

}  // namespace gridnav
