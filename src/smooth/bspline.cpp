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

BSpline::BSpline(std::vector<Point2D> control, std::vector<double> knots, int degree)
    : control_(std::move(control)), knots_(std::move(knots)), p_(degree) {
  if (control_.size() < 2) throw std::invalid_argument("BSpline needs at least two control points");
  if (p_ < 1 || p_ > 3 || size_t(p_) >= control_.size())
    throw std::invalid_argument("BSpline degree must be 1, 2 or 3 and below the number of control points");
  for (const Point2D& c : control_) {
    if (!std::isfinite(c.x) || !std::isfinite(c.y))
      throw std::invalid_argument("BSpline control point with a non-finite coordinate");
  }
  const size_t m = control_.size() + size_t(p_);  // knots 0..m
  bool ok = knots_.size() == m + 1;
  for (size_t i = 0; ok && i <= m; ++i) {
    ok = std::isfinite(knots_[i]) && (i == 0 || knots_[i] >= knots_[i - 1]) &&
         (i > size_t(p_) || knots_[i] == 0.0) && (i < m - size_t(p_) || knots_[i] == 1.0);
  }
  if (!ok)
    throw std::invalid_argument(
        "BSpline knots: control points + degree + 1 of them, non-decreasing, clamped to 0 and 1");
}

std::vector<double> chord_parameters(const std::vector<Point2D>& q) {
  std::vector<double> u(q.size(), 0.0);
  double total = 0.0;
  for (size_t k = 1; k < q.size(); ++k) total += std::hypot(q[k].x - q[k - 1].x, q[k].y - q[k - 1].y);
  for (size_t k = 1; k < q.size(); ++k)
    u[k] = u[k - 1] + std::hypot(q[k].x - q[k - 1].x, q[k].y - q[k - 1].y) / total;
  u.back() = 1.0;
  return u;
}

BSpline interpolating(const std::vector<Point2D>& q, int degree) {
  if (q.size() < 2) throw std::invalid_argument("an interpolating B-spline needs at least two points");
  for (size_t k = 0; k < q.size(); ++k) {
    if (!std::isfinite(q[k].x) || !std::isfinite(q[k].y))
      throw std::invalid_argument("an interpolating B-spline through a non-finite point");
    if (k > 0 && std::hypot(q[k].x - q[k - 1].x, q[k].y - q[k - 1].y) <= 1e-12)
      throw std::invalid_argument("an interpolating B-spline through two coinciding consecutive points");
  }
  const size_t n = q.size() - 1;
  const int p = int(std::min<size_t>(size_t(std::clamp(degree, 1, 3)), n));
  const std::vector<double> u = chord_parameters(q);
  std::vector<double> knots(n + size_t(p) + 2, 0.0);
  for (size_t j = 1; j + size_t(p) <= n; ++j) {  // averaging: the interior knots
    double sum = 0.0;
    for (size_t i = j; i < j + size_t(p); ++i) sum += u[i];
    knots[j + size_t(p)] = sum / p;
  }
  for (size_t j = n + 1; j < knots.size(); ++j) knots[j] = 1.0;
  // The collocation system N P = Q, row k the basis at u_k: band of width p on each side.
  const BSpline shape(std::vector<Point2D>(n + 1), knots, p);
  const size_t w = 2 * size_t(p) + 1;
  std::vector<double> band((n + 1) * w, 0.0);  // row k, column c at k * w + (c - k + p)
  auto at = [&](size_t k, size_t c) -> double& { return band[k * w + (c + size_t(p) - k)]; };
  for (size_t k = 0; k <= n; ++k) {
    const size_t s = shape.span(u[k]);
    double N[3][4];
    shape.basis(s, u[k], 0, N);
    for (int j = 0; j <= p; ++j) {
      const size_t c = s - size_t(p) + size_t(j);
      if (c + size_t(p) < k || c > k + size_t(p)) {  // cannot happen with averaged knots
        if (N[0][j] != 0.0) throw std::logic_error("interpolating B-spline: a basis function off the band");
        continue;
      }
      at(k, c) = N[0][j];
    }
  }
  std::vector<Point2D> rhs = q;
  for (size_t k = 0; k <= n; ++k) {  // forward elimination
    const double pivot = at(k, k);
    if (!(std::abs(pivot) > 1e-300))
      throw std::invalid_argument("an interpolating B-spline: a singular system");
    for (size_t r = k + 1; r <= std::min(n, k + size_t(p)); ++r) {
      const double f = at(r, k) / pivot;
      if (f == 0.0) continue;
      for (size_t c = k; c <= std::min(n, k + size_t(p)); ++c) at(r, c) -= f * at(k, c);
      rhs[r].x -= f * rhs[k].x;
      rhs[r].y -= f * rhs[k].y;
    }
  }
  std::vector<Point2D> control(n + 1);
  for (size_t k = n + 1; k-- > 0;) {  // back substitution
    Point2D v = rhs[k];
    for (size_t c = k + 1; c <= std::min(n, k + size_t(p)); ++c) {
      v.x -= at(k, c) * control[c].x;
      v.y -= at(k, c) * control[c].y;
    }
    control[k] = {v.x / at(k, k), v.y / at(k, k)};
  }
  control.front() = q.front();  // exactly, not a rounding error off them
  control.back() = q.back();
  return BSpline(std::move(control), std::move(knots), p);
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
