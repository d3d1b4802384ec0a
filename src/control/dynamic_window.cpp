#include "gridnav/control/dynamic_window.hpp"

#include <algorithm>
#include <cmath>

#include "gridnav/control/dwa.hpp"

namespace gridnav::control {
namespace {

int count(double lo, double hi, double res, int fixed) {
  if (fixed > 0) return fixed;
  return int(std::floor((hi - lo) / res + 1e-9)) + 1;
}

double value(double lo, double hi, double res, int n, bool fixed, int i) {
  if (fixed) return n > 1 ? lo + (hi - lo) * i / (n - 1) : 0.5 * (lo + hi);
  return lo + res * i;
}

}  // namespace

Twist2D VelocityWindow::sample(int i) const {
  const int iv = i / nw, iw = i % nw;
  return {value(v_lo, v_hi, v_res, nv, fixed_v, iv), value(w_lo, w_hi, w_res, nw, fixed_w, iw)};
}

VelocityWindow dynamic_window(const DwaParams& p, Twist2D current, double v_limit, double v_min) {
  const RobotParams& r = p.robot;
  VelocityWindow w;
  const double v_cap = std::min(r.v_max, v_limit);
  w.v_lo = std::max(v_min, current.v - r.accel * p.dt);
  w.v_hi = std::max(std::min(v_cap, current.v + r.accel * p.dt), v_min);
  w.w_lo = std::max(-r.omega_max, current.omega - r.alpha * p.dt);
  w.w_hi = std::min(r.omega_max, current.omega + r.alpha * p.dt);
  w.v_lo = std::min(w.v_lo, w.v_hi);  // a current speed beyond the limits: the nearest edge
  w.w_lo = std::min(w.w_lo, w.w_hi);
  w.v_res = p.v_res;
  w.w_res = p.omega_res;
  w.fixed_v = p.v_samples > 0;
  w.fixed_w = p.omega_samples > 0;
  w.nv = count(w.v_lo, w.v_hi, p.v_res, p.v_samples);
  w.nw = count(w.w_lo, w.w_hi, p.omega_res, p.omega_samples);
  return w;
}

}  // namespace gridnav::control
