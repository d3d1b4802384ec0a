#pragma once
// The dynamic window of DWA (SPEC section 4): the velocity limits Vs intersected with what the
// accelerations reach within one cycle, Vd, sampled on a grid (Va is checked per rollout).
#include <algorithm>
#include <cmath>

#include "gridnav/control/diff_drive.hpp"

namespace gridnav::control {

struct DwaParams;

struct VelocityWindow {
  double v_lo = 0.0, v_hi = 0.0;  // [m/s]
  double w_lo = 0.0, w_hi = 0.0;  // [rad/s]
  int nv = 1, nw = 1;             // samples of v and of omega
  double v_res = 0.0, w_res = 0.0;
  bool fixed_v = false, fixed_w = false;  // nv / nw evenly spread instead of a resolution step

  int size() const { return nv * nw; }
  /// [m/s] the fastest |v| of the window, and [rad/s] the fastest |omega|.
  double top_speed() const { return std::max(std::abs(v_lo), std::abs(v_hi)); }
  double top_turn() const { return std::max(std::abs(w_lo), std::abs(w_hi)); }
  /// The i-th sample, v-major: i = iv * nw + iw.
  Twist2D sample(int i) const;
};

/// Vs (v_min..min(v_max, v_limit), |omega| <= omega_max) intersected with Vd (current +- the
/// accelerations times dt); a current speed beyond the limits gives the nearest edge. v_min
/// overrides the parameters' (the evasive window reaches further back).
VelocityWindow dynamic_window(const DwaParams& p, Twist2D current, double v_limit, double v_min);

}  // namespace gridnav::control
