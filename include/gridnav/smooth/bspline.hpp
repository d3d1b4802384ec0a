#pragma once
// Clamped uniform B-spline curves in the plane (Cox-de Boor).
#include <cstddef>
#include <vector>

#include "gridnav/core/types.hpp"

namespace gridnav::smooth {

/// C(u) = sum_i P_i N_{i,p}(u), u in [0, 1], on a clamped uniform knot vector: p + 1 zeros, the
/// interior knots evenly spaced, p + 1 ones. Guarantees: C(0) = P_0 and C(1) = P_n exactly; with
/// p = 3 the curve is C2 (positions, tangents and curvature continuous); it lies in the convex
/// hull of every p + 1 consecutive control points.
class BSpline {
 public:
  /// Degree min(3, n) for n + 1 control points (a line for two points); throws
  /// std::invalid_argument for fewer than two points or a non-finite coordinate.
  explicit BSpline(std::vector<Point2D> control, int degree = 3);
  /// With a clamped knot vector of its own: control.size() + degree + 1 non-decreasing knots,
  /// degree + 1 zeros first and degree + 1 ones last (std::invalid_argument otherwise).
  BSpline(std::vector<Point2D> control, std::vector<double> knots, int degree);

  int degree() const { return p_; }
  const std::vector<Point2D>& control() const { return control_; }
  const std::vector<double>& knots() const { return knots_; }

  Point2D point(double u) const { return eval(u, 0); }
  /// dC/du and d2C/du2.
  Point2D derivative(double u) const { return eval(u, 1); }
  Point2D second_derivative(double u) const { return eval(u, 2); }
  /// C(u), C'(u) and C''(u) from one basis evaluation.
  void evaluate(double u, Point2D& c, Point2D& d1, Point2D& d2) const;
  /// Signed curvature [1/unit] (positive turning left); 0 where the tangent vanishes.
  double curvature(double u) const;
  /// Direction of the tangent [rad].
  double heading(double u) const;
  /// The index of the knot span holding u: knots[s] <= u < knots[s + 1] (the last span at u = 1).
  size_t span(double u) const;
  /// The basis functions N_{span-p..span, p}(u) and their first `ders` derivatives (the NURBS
  /// Book's DersBasisFuns, a triangular form of the Cox-de Boor recursion).
  void basis(size_t span, double u, int ders, double out[3][4]) const;

 private:
  Point2D eval(double u, int order) const;
  std::vector<Point2D> control_;
  std::vector<double> knots_;
  int p_ = 3;
};

/// The cubic (degree min(3, n)) B-spline through `points` (the NURBS Book's global interpolation,
/// 9.2.1): chord-length parameters, knots by averaging them, the control points solved from the
/// banded collocation system (totally positive: eliminated without pivoting). C(u_k) = points[k]
/// within rounding; the first and last control points are the end points. Throws std::invalid_argument for
/// fewer than two points, a non-finite one or two consecutive points that coincide.
BSpline interpolating(const std::vector<Point2D>& points, int degree = 3);

/// The chord-length parameter of each point (0 first, 1 last), as interpolating() uses them.
std::vector<double> chord_parameters(const std::vector<Point2D>& points);

}  // namespace gridnav::smooth
