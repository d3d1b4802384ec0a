#include "gridnav/experiments/smoothing.hpp"

#include <algorithm>
#include <cmath>

#include "gridnav/smooth/bspline.hpp"

namespace gridnav::experiments {

namespace {

// The least clearance [m] at points 1/10 cell apart along the curve, exact below `cap`.
double dense_clearance(const smooth::SmoothResult& r, const ClearanceMap& m, double cap) {
  double least = 1e300;
  auto along = [&](auto&& point, double length) {
    const auto n = int64_t(std::ceil(10.0 * length / m.resolution())) + 1;
    for (int64_t k = 0; k <= n; ++k) least = std::min(least, m.clearance(point(double(k) / double(n)), cap));
  };
  if (r.fallback || r.control.size() < 2) {
    for (size_t i = 0; i + 1 < r.control.size(); ++i) {
      const Point2D a = r.control[i], b = r.control[i + 1];
      along(
          [&](double t) {
            return Point2D{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
          },
          std::hypot(b.x - a.x, b.y - a.y));
    }
    if (r.control.size() == 1) least = m.clearance(r.control[0], cap);
    return least;
  }
  const smooth::BSpline c(r.control);
  along([&](double u) { return c.point(u); }, 2.0 * r.length);
  return least;
}

}  // namespace

SmoothOutcome smooth_outcome(const smooth::SmoothResult& r, const ClearanceMap& map, double radius_cells) {
  SmoothOutcome o;
  o.fallback = r.fallback;
  o.repaired = r.repaired > 0;
  o.radius_cells = radius_cells;
  const double dense = dense_clearance(r, map, (radius_cells + 1.0) * map.resolution()) / map.resolution();
  o.margin_cells = dense - radius_cells;
  o.violation = dense < radius_cells || r.min_clearance / map.resolution() < radius_cells;
  o.increase = r.length_increase;
  if (std::isfinite(r.max_curvature)) o.curvature = r.max_curvature * map.resolution();
  return o;
}

void SmoothTally::add(const SmoothOutcome& o) {
  if (o.no_path) return;
  radius_cells = o.radius_cells;
  ++paths;
  fallbacks += o.fallback;
  repaired += o.repaired;
  least_margin = std::min(least_margin, o.margin_cells);
  violations += o.violation;
  increase.push_back(o.increase);
  if (o.curvature) curvature.push_back(*o.curvature);
}

void SmoothTally::add(const SmoothTally& o) {
  paths += o.paths;
  fallbacks += o.fallbacks;
  repaired += o.repaired;
  violations += o.violations;
  least_margin = std::min(least_margin, o.least_margin);
  increase.insert(increase.end(), o.increase.begin(), o.increase.end());
  curvature.insert(curvature.end(), o.curvature.begin(), o.curvature.end());
}

double SmoothTally::quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[size_t(q * double(v.size() - 1))];
}

}  // namespace gridnav::experiments
