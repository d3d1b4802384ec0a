#include "gridnav/smooth/bspline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gridnav::smooth {

BSpline::BSpline(std::vector<Point2D> control, int degree) : control_(std::move(control)) {
  if (control_.size() < 2) throw std::invalid_argument("BSpline needs at least two control points");
  if (degree < 1 || degree > 3) throw std::invalid_argument("BSpline degree must be 1, 2 or 3");
  for (const Point2D& c : control_) {
    if (!std::isfinite(c.x) || !std::isfinite(c.y)) {
      throw std::invalid_argument("BSpline control point with a non-finite coordinate");
    }
  }
  const size_t n = control_.size() - 1;
  p_ = int(std::min<size_t>(size_t(degree), n));
  const size_t m = n + size_t(p_) + 1;  // knots 0..m
  knots_.assign(m + 1, 0.0);
  const size_t interior = n - size_t(p_);  // number of interior knots
  for (size_t j = 1; j <= interior; ++j) knots_[size_t(p_) + j] = double(j) / double(interior + 1);
  for (size_t j = m - size_t(p_); j <= m; ++j) knots_[j] = 1.0;
}

size_t BSpline::span(double u) const {
  const size_t n = control_.size() - 1;
  if (u >= knots_[n + 1]) return n;  // u = 1: the last non-empty span
  if (u <= knots_[size_t(p_)]) return size_t(p_);
  // knots_[s] <= u < knots_[s + 1], s in [p, n]
  const auto it = std::upper_bound(knots_.begin() + p_, knots_.begin() + std::ptrdiff_t(n) + 1, u);
  return size_t(it - knots_.begin()) - 1;
}

void BSpline::basis(size_t s, double u, int ders, double out[3][4]) const {
  const int p = p_;
  double ndu[4][4];
  double left[4], right[4];
  ndu[0][0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    left[j] = u - knots_[s + 1 - size_t(j)];
    right[j] = knots_[s + size_t(j)] - u;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];  // lower triangle: knot differences
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  for (int j = 0; j <= p; ++j) out[0][j] = ndu[j][p];
  ders = std::min(ders, p);
  double a[2][4];
  for (int r = 0; r <= p; ++r) {
    int s1 = 0, s2 = 1;
    a[0][0] = 1.0;
    for (int k = 1; k <= ders; ++k) {
      double d = 0.0;
      const int rk = r - k, pk = p - k;
      if (r >= k) {
        a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
        d = a[s2][0] * ndu[rk][pk];
      }
      const int j1 = rk >= -1 ? 1 : -rk;
      const int j2 = (r - 1 <= pk) ? k - 1 : p - r;
      for (int j = j1; j <= j2; ++j) {
        a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
        d += a[s2][j] * ndu[rk + j][pk];
      }
      if (r <= pk) {
        a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
        d += a[s2][k] * ndu[r][pk];
      }
      out[k][r] = d;
      std::swap(s1, s2);
    }
  }
  int factor = p;
  for (int k = 1; k <= ders; ++k) {
    for (int j = 0; j <= p; ++j) out[k][j] *= factor;
    factor *= p - k;
  }
  for (int k = ders + 1; k <= 2; ++k) {
    for (int j = 0; j <= p; ++j) out[k][j] = 0.0;
  }
}

Point2D BSpline::eval(double u, int order) const {
  u = std::clamp(u, 0.0, 1.0);
  const size_t s = span(u);
  double n[3][4];
  basis(s, u, order, n);
  Point2D c{0.0, 0.0};
  for (int j = 0; j <= p_; ++j) {
    const Point2D& q = control_[s - size_t(p_) + size_t(j)];
    c.x += n[order][j] * q.x;
    c.y += n[order][j] * q.y;
  }
  return c;
}

void BSpline::evaluate(double u, Point2D& c, Point2D& d1, Point2D& d2) const {
  u = std::clamp(u, 0.0, 1.0);
  const size_t s = span(u);
  double n[3][4];
  basis(s, u, 2, n);
  Point2D* out[3] = {&c, &d1, &d2};
  for (int k = 0; k < 3; ++k) {
    Point2D v{0.0, 0.0};
    for (int j = 0; j <= p_; ++j) {
      const Point2D& q = control_[s - size_t(p_) + size_t(j)];
      v.x += n[k][j] * q.x;
      v.y += n[k][j] * q.y;
    }
    *out[k] = v;
  }
}

double BSpline::curvature(double u) const {
  Point2D c, d1, d2;
  evaluate(u, c, d1, d2);
  const double speed = std::sqrt(d1.x * d1.x + d1.y * d1.y);
  if (speed < 1e-12) return 0.0;
  return (d1.x * d2.y - d1.y * d2.x) / (speed * speed * speed);
}

double BSpline::heading(double u) const {
  const Point2D d1 = derivative(u);
  return std::atan2(d1.y, d1.x);
}

}  // namespace gridnav::smooth
