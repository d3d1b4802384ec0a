#include "gridnav/smooth/smoother.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "gridnav/core/param_table.hpp"
#include "gridnav/smooth/bspline.hpp"

namespace gridnav::smooth {
namespace {

double dist(Point2D a, Point2D b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  return std::sqrt(dx * dx + dy * dy);
}

// The control polygon: every vertex, points at most `spacing` apart along each segment, and for
// a vertex with tightness t > 0 two more points spacing / 2^t from it on its two segments.
std::vector<Point2D> control_polygon(const std::vector<Point2D>& v, double spacing,
                                     const std::vector<int>& tightness) {
  std::vector<Point2D> out;
  out.push_back(v.front());
  for (size_t i = 0; i + 1 < v.size(); ++i) {
    const Point2D a = v[i], b = v[i + 1];
    const double len = dist(a, b);
    // Arc positions (in [0, len]) of the points strictly inside the segment.
    std::vector<double> at;
    const auto pieces = size_t(std::ceil(len / spacing - 1e-9));
    for (size_t j = 1; j < pieces; ++j) at.push_back(len * double(j) / double(pieces));
    if (tightness[i] > 0) at.push_back(std::min(0.45 * len, spacing / std::ldexp(1.0, tightness[i])));
    if (tightness[i + 1] > 0) {
      at.push_back(len - std::min(0.45 * len, spacing / std::ldexp(1.0, tightness[i + 1])));
    }
    std::sort(at.begin(), at.end());
    for (const double t : at) {
      if (t <= 1e-9 || t >= len - 1e-9) continue;
      out.push_back({a.x + (b.x - a.x) * t / len, a.y + (b.y - a.y) * t / len});
    }
    out.push_back(b);
  }
  return out;
}

// Upper bound of |C''(u)| on knot span s: the largest control point of the second-derivative
// curve acting on the span (convex hull property); 0 for a degree-1 curve.
double curvature_bound(const BSpline& c, size_t s) {
  const int p = c.degree();
  if (p < 2) return 0.0;
  const auto& k = c.knots();
  const auto& P = c.control();
  auto q = [&](size_t i) {  // first-derivative control point Q_i
    const double du = k[i + size_t(p) + 1] - k[i + 1];
    const double f = du > 0.0 ? p / du : 0.0;
    return Point2D{f * (P[i + 1].x - P[i].x), f * (P[i + 1].y - P[i].y)};
  };
  double v = 0.0;
  for (size_t i = s - size_t(p); i + 2 <= s; ++i) {  // R_i acts on span s for i in [s-p, s-2]
    const double du = k[i + size_t(p) + 1] - k[i + 2];
    if (du <= 0.0) continue;
    const Point2D a = q(i), b = q(i + 1);
    v = std::max(v, (p - 1) * dist(a, b) / du);
  }
  return v;
}

struct Check {
  bool ok = true;
  double violation_u = 0.0;
  double min_clearance = std::numeric_limits<double>::infinity();  // certified lower bound
};

// Proves that the curve keeps clearance >= r: on a parameter interval the curve stays within
// sqrt(2) * du^2 / 8 * max|C''| of its chord, so the chord's exact clearance less that deviation
// bounds the curve's. Intervals that do not prove it are halved; one whose chord comes closer
// than r (less the deviation) at its finest is a violation.
class Certifier {
 public:
  Certifier(const BSpline& c, const ClearanceMap& map, double radius)
      : c_(c), map_(map), r_(radius), cap_(radius + 2.0 * map.resolution()) {}

  Check run() {
    const auto& k = c_.knots();
    const size_t first = size_t(c_.degree()), last = c_.control().size() - 1;
    for (size_t s = first; s <= last && check_.ok; ++s) {
      const double a = k[s], b = k[s + 1];
      if (b <= a) continue;
      const double bound = curvature_bound(c_, s);
      constexpr int kPieces = 4;
      Point2D p0 = c_.point(a);
      for (int j = 1; j <= kPieces && check_.ok; ++j) {
        const double u0 = a + (b - a) * (j - 1) / kPieces, u1 = a + (b - a) * j / kPieces;
        const Point2D p1 = c_.point(u1);
        interval(u0, u1, p0, p1, bound, 0);
        p0 = p1;
      }
    }
    return check_;
  }

 private:
  void interval(double u0, double u1, Point2D p0, Point2D p1, double bound, int depth) {
    if (!check_.ok) return;
    const double du = u1 - u0;
    const double deviation = std::sqrt(2.0) * du * du / 8.0 * bound;
    // O(1) first: the endpoints' lower bounds and the 1-Lipschitz clearance.
    double lo0 = 0, hi0 = 0, lo1 = 0, hi1 = 0;
    map_.bounds(p0, lo0, hi0);
    map_.bounds(p1, lo1, hi1);
    const double chord = dist(p0, p1);
    double lower = std::min(lo0, lo1) - chord / 2.0 - deviation;
    if (lower < cap_) {
      lower = map_.segment_clearance(p0, p1, cap_) - deviation;
    }
    if (lower >= r_) {
      check_.min_clearance = std::min(check_.min_clearance, lower);
      return;
    }
    if (depth >= 24 || deviation <= 1e-12) {  // the chord itself comes too close
      check_.ok = false;
      check_.violation_u = 0.5 * (u0 + u1);
      return;
    }
    const double um = 0.5 * (u0 + u1);
    const Point2D pm = c_.point(um);
    interval(u0, um, p0, pm, bound, depth + 1);
    interval(um, u1, pm, p1, bound, depth + 1);
  }

  const BSpline& c_;
  const ClearanceMap& map_;
  double r_, cap_;
  Check check_;
};

void polyline_samples(const std::vector<Point2D>& v, double spacing, SmoothResult& out) {
  out.samples.clear();
  double s0 = 0.0;  // arc length at the start of segment i
  for (size_t i = 0; i + 1 < v.size(); ++i) {
    const double len = dist(v[i], v[i + 1]);
    const double yaw = std::atan2(v[i + 1].y - v[i].y, v[i + 1].x - v[i].x);
    double s = out.samples.empty() ? 0.0 : out.samples.back().s + spacing;
    for (; s < s0 + len - 1e-9; s += spacing) {
      const double t = (s - s0) / len;
      out.samples.push_back(
          {{v[i].x + t * (v[i + 1].x - v[i].x), v[i].y + t * (v[i + 1].y - v[i].y), yaw}, s, 0.0});
    }
    s0 += len;
    if (out.samples.empty()) out.samples.push_back({{v[i].x, v[i].y, yaw}, 0.0, 0.0});
  }
  const double yaw = out.samples.back().pose.yaw;
  out.samples.push_back({{v.back().x, v.back().y, yaw}, s0, 0.0});
  out.length = s0;
}

// Arc length of c over [a, b]: 3-point Gauss-Legendre quadrature of the speed |C'(u)| (the
// pieces are a sixteenth of a knot span, where the speed is nearly polynomial).
double arc(const BSpline& c, double a, double b) {
  static constexpr double x[3] = {0.0, -0.7745966692414834, 0.7745966692414834};
  static constexpr double w[3] = {0.8888888888888888, 0.5555555555555556, 0.5555555555555556};
  const double h = 0.5 * (b - a), m = 0.5 * (a + b);
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    const Point2D d = c.derivative(m + h * x[i]);
    sum += w[i] * std::sqrt(d.x * d.x + d.y * d.y);
  }
  return sum * h;
}

void curve_samples(const BSpline& c, double spacing, SmoothResult& out) {
  // Arc length table: 16 pieces a knot span, each integrated by quadrature.
  const size_t spans = c.control().size() - size_t(c.degree());
  const size_t n = 16 * spans;
  std::vector<double> us(n + 1), ss(n + 1);
  out.max_curvature = 0.0;
  for (size_t i = 0; i <= n; ++i) {
    us[i] = double(i) / double(n);
    ss[i] = i == 0 ? 0.0 : ss[i - 1] + arc(c, us[i - 1], us[i]);
    out.max_curvature = std::max(out.max_curvature, std::abs(c.curvature(us[i])));
  }
  out.length = ss[n];
  out.samples.clear();
  auto sample_at = [&](double u, double s) {
    Point2D p, d1, d2;
    c.evaluate(u, p, d1, d2);
    const double speed = std::sqrt(d1.x * d1.x + d1.y * d1.y);
    const double k = speed > 1e-12 ? (d1.x * d2.y - d1.y * d2.x) / (speed * speed * speed) : 0.0;
    out.samples.push_back({{p.x, p.y, std::atan2(d1.y, d1.x)}, s, k});
  };
  size_t j = 0;
  for (double s = 0.0; s < out.length - 1e-9; s += spacing) {
    while (j + 1 < n && ss[j + 1] < s) ++j;
    // Linear guess in the table, then Newton steps on S(u) = s.
    double u = us[j] + (ss[j + 1] > ss[j] ? (s - ss[j]) / (ss[j + 1] - ss[j]) : 0.0) * (us[j + 1] - us[j]);
    for (int it = 0; it < 2; ++it) {
      const Point2D d = c.derivative(u);
      const double speed = std::sqrt(d.x * d.x + d.y * d.y);
      if (speed < 1e-12) break;
      u = std::clamp(u - (ss[j] + arc(c, us[j], u) - s) / speed, us[j], us[j + 1]);
    }
    sample_at(u, s);
  }
  sample_at(1.0, out.length);
}

// The polyline's least clearance: a segment can pass closer than both of its ends, so each
// segment's own (exact below its ends' clearance, which bounds it from above).
double polyline_clearance(const std::vector<Point2D>& v, const ClearanceMap& map) {
  double least = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < v.size(); ++i) {
    const double ends = std::min(map.clearance(v[i]), map.clearance(v[i + 1]));
    least = std::min(least, map.segment_clearance(v[i], v[i + 1], ends + 1e-9));
  }
  return least;
}

}  // namespace

const char* to_string(SplineKind k) { return k == SplineKind::Interpolate ? "interpolate" : "approximate"; }

SplineKind parse_spline_kind(const std::string& name) {
  if (name == "approximate") return SplineKind::Approximate;
  if (name == "interpolate") return SplineKind::Interpolate;
  throw std::invalid_argument("the spline must be approximate or interpolate, got '" + name + "'");
}

SmoothResult smooth_path(const std::vector<Cell>& waypoints, const ClearanceMap& map,
                         const SmoothOptions& o) {
  if (waypoints.empty()) throw std::invalid_argument("smooth_path: the path is empty");
  if (!(o.densify > 0.0) || !std::isfinite(o.densify) || !(o.sample_spacing > 0.0) ||
      !std::isfinite(o.sample_spacing) || !(o.radius >= 0.0) || !std::isfinite(o.radius) ||
      o.max_repairs < 0 || !(o.keep_path_clearance >= 0.0) || !std::isfinite(o.keep_path_clearance)) {
    throw std::invalid_argument(
        "smooth_path: densify and sample_spacing must be finite and > 0, radius and keep_path_clearance "
        "finite and >= 0, max_repairs >= 0");
  }
  std::vector<Point2D> v;
  for (const Cell c : waypoints) {
    const Point2D p = map.centre(c);
    if (v.empty() || dist(v.back(), p) > 1e-12) v.push_back(p);
  }
  SmoothResult out;
  for (size_t i = 0; i + 1 < v.size(); ++i) out.polyline_length += dist(v[i], v[i + 1]);
  // Bounded work: the samples (and the densified control points) of the path.
  constexpr double kMaxSamples = 1e7;
  if (out.polyline_length / o.sample_spacing > kMaxSamples ||
      out.polyline_length / (o.densify * map.resolution()) > kMaxSamples) {
    throw std::invalid_argument("smooth_path: a path of " + number_text(out.polyline_length) +
                                " m sampled every " + number_text(o.sample_spacing) + " m (densify " +
                                number_text(o.densify) + " cells) gives more than 1e7 points; raise them");
  }
  if (v.size() == 1) {
    out.samples.push_back({{v[0].x, v[0].y, 0.0}, 0.0, 0.0});
    out.control = out.through = v;
    out.min_clearance = map.clearance(v[0]);
    return out;
  }
  std::vector<int> tightness(v.size(), 0);
  const double spacing = o.densify * map.resolution();
  double radius = o.radius;
  if (o.keep_path_clearance > 0.0) {
    radius = std::max(radius, std::min(polyline_clearance(v, map), o.keep_path_clearance) - 1e-9);
  }
  for (;;) {
    out.through = control_polygon(v, spacing, tightness);
    const BSpline curve =
        o.spline == SplineKind::Interpolate ? interpolating(out.through) : BSpline(out.through);
    out.control = curve.control();
    const Check check = Certifier(curve, map, radius).run();
    if (check.ok) {
      out.min_clearance = check.min_clearance;
      curve_samples(curve, o.sample_spacing, out);
      // The ends exactly (an interpolating curve meets them within rounding).
      out.samples.front().pose.x = v.front().x;
      out.samples.front().pose.y = v.front().y;
      out.samples.back().pose.x = v.back().x;
      out.samples.back().pose.y = v.back().y;
      break;
    }
    // Tighten the vertex nearest the violation (the corner the curve cut).
    const Point2D bad = curve.point(check.violation_u);
    size_t nearest = 0;
    for (size_t i = 1; i < v.size(); ++i) {
      if (dist(v[i], bad) < dist(v[nearest], bad)) nearest = i;
    }
    if (tightness[nearest] >= o.max_repairs) {
      out.fallback = true;
      out.control = out.through = v;
      polyline_samples(v, o.sample_spacing, out);
      out.max_curvature = std::numeric_limits<double>::infinity();  // corners
      out.min_clearance = polyline_clearance(v, map);
      break;
    }
    ++tightness[nearest];
  }
  out.repaired = int(std::count_if(tightness.begin(), tightness.end(), [](int t) { return t > 0; }));
  out.length_increase = out.polyline_length > 0.0 ? out.length / out.polyline_length - 1.0 : 0.0;
  return out;
}

}  // namespace gridnav::smooth
