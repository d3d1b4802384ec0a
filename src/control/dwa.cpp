#include "gridnav/control/dwa.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace gridnav::control {
namespace {

constexpr double kPi = std::numbers::pi;

void require(bool ok, const char* key, const char* what, double value) {
  if (!ok) {
    throw std::invalid_argument(std::string("DWA parameter '") + key + "' must be " + what + ", got " +
                                std::to_string(value));
  }
}

// Scales each admissible entry of raw into out by the chosen normalization.
// sigma of a term: out = (raw - offset) / scale over the admissible rollouts, with the scale
// (and offset) taken from `basis` (the term itself, or a term in the same unit).
void normalize(const std::vector<double>& raw, const std::vector<double>& basis,
               const std::vector<uint8_t>& ok, Normalization n, std::vector<double>& out) {
  out.assign(raw.size(), 0.0);
  double sum = 0.0, lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (size_t i = 0; i < basis.size(); ++i) {
    if (!ok[i]) continue;
    sum += std::abs(basis[i]);  // |.|: a term with both signs (reversing speeds) cannot sum to ~0
    lo = std::min(lo, basis[i]);
    hi = std::max(hi, basis[i]);
  }
  const bool self = &raw == &basis;
  for (size_t i = 0; i < raw.size(); ++i) {
    if (!ok[i]) continue;
    switch (n) {
      case Normalization::None:
        out[i] = raw[i];
        break;
      case Normalization::Sum:
        out[i] = sum != 0.0 ? raw[i] / sum : 0.0;
        break;
      case Normalization::MinMax:
        out[i] = hi > lo ? (raw[i] - (self ? lo : 0.0)) / (hi - lo) : 0.0;
        break;
    }
  }
}

}  // namespace

DwaParams DwaParams::improved() {
  DwaParams p;
  p.subgoal_heading = true;
  p.safety_penalty = true;
  p.penalty_to_path = true;
  p.dynamic_velocity_weight = true;
  return p;
}

DwaParams DwaParams::paper() {
  DwaParams p = improved();
  p.robot.v_max = 0.3;
  p.robot.omega_max = 0.3;
  return p;
}

void DwaParams::validate() const {
  auto finite = [](double v) { return std::isfinite(v); };
  require(finite(robot.radius) && robot.radius >= 0.0, "robot.radius", ">= 0 [m]", robot.radius);
  require(finite(robot.wheel_base) && robot.wheel_base > 0.0, "robot.wheel_base", "> 0 [m]",
          robot.wheel_base);
  require(finite(robot.v_max) && robot.v_max > 0.0, "robot.v_max", "> 0 [m/s]", robot.v_max);
  require(finite(robot.v_min) && robot.v_min <= robot.v_max, "robot.v_min", "<= v_max [m/s]", robot.v_min);
  require(finite(robot.omega_max) && robot.omega_max > 0.0, "robot.omega_max", "> 0 [rad/s]",
          robot.omega_max);
  require(finite(robot.accel) && robot.accel > 0.0, "robot.accel", "> 0 [m/s^2]", robot.accel);
  require(finite(robot.alpha) && robot.alpha > 0.0, "robot.alpha", "> 0 [rad/s^2]", robot.alpha);
  require(finite(v_res) && v_res > 0.0, "v_res", "> 0 [m/s]", v_res);
  require(finite(omega_res) && omega_res > 0.0, "omega_res", "> 0 [rad/s]", omega_res);
  require(v_samples >= 0 && v_samples <= 10000, "v_samples", "in 0..10000", v_samples);
  require(omega_samples >= 0 && omega_samples <= 10000, "omega_samples", "in 0..10000", omega_samples);
  require(finite(dt) && dt > 0.0 && dt <= 10.0, "dt", "in (0, 10] [s]", dt);
  require(finite(predict_time) && predict_time >= dt && predict_time <= 100.0, "predict_time",
          "in [dt, 100] [s]", predict_time);
  require(finite(heading_weight) && heading_weight >= 0.0, "heading_weight", ">= 0", heading_weight);
  require(finite(clearance_weight) && clearance_weight >= 0.0, "clearance_weight", ">= 0", clearance_weight);
  require(finite(velocity_weight) && velocity_weight >= 0.0, "velocity_weight", ">= 0", velocity_weight);
  require(finite(clearance_cap) && clearance_cap > 0.0, "clearance_cap", "> 0 [m]", clearance_cap);
  require(finite(obstacle_cell_radius), "obstacle_cell_radius", "finite [m]", obstacle_cell_radius);
  require(finite(penalty_weight) && penalty_weight >= 0.0, "penalty_weight", ">= 0", penalty_weight);
  require(finite(d_safe) && d_safe >= 0.0, "d_safe", ">= 0 [m]", d_safe);
  require(finite(lambda_min) && lambda_min >= 0.0, "lambda_min", ">= 0", lambda_min);
  require(finite(lambda_max) && lambda_max >= lambda_min, "lambda_max", ">= lambda_min", lambda_max);
  require(finite(d_far) && (d_far <= 0.0 || d_far > d_safe), "d_far", "> d_safe [m] (or <= 0 for 2 d_safe)",
          d_far);
}

double gap(const MovingObstacle& o, Point2D p, double t, double robot_radius) {
  const double cx = o.position.x + o.velocity.x * t, cy = o.position.y + o.velocity.y * t;
  const double dx = p.x - cx, dy = p.y - cy;
  if (!o.box) return std::sqrt(dx * dx + dy * dy) - o.radius - robot_radius;
  const double ex = std::abs(dx) - o.half_extent.x, ey = std::abs(dy) - o.half_extent.y;
  if (ex <= 0.0 && ey <= 0.0) return std::max(ex, ey) - robot_radius;  // inside: penetration
  const double ox = std::max(ex, 0.0), oy = std::max(ey, 0.0);
  return std::sqrt(ox * ox + oy * oy) - robot_radius;
}

DwaPlanner::DwaPlanner(const ClearanceMap& map, const DwaParams& params) : map_(map), params_(params) {
  params_.validate();
  clearance_ = ClearanceEstimator(map);
  cell_radius_ = params_.obstacle_cell_radius < 0.0 ? 0.5 * map.resolution() : params_.obstacle_cell_radius;
  steps_ = std::max(1, int(std::lround(params_.predict_time / params_.dt)));
}

double DwaPlanner::static_gap(Point2D p) const { return clearance_(p) - cell_radius_ - params_.robot.radius; }

std::vector<Pose2D> DwaPlanner::rollout(Pose2D start, Twist2D command) const {
  std::vector<Pose2D> out;
  out.reserve(size_t(steps_));
  Pose2D p = start;
  for (int k = 0; k < steps_; ++k) {
    p = step_pose(p, command, params_.dt);
    out.push_back(p);
  }
  return out;
}

DwaResult DwaPlanner::plan(const DwaInput& in) {
  const DwaParams& P = params_;
  const RobotParams& R = P.robot;
  DwaResult out;
  // The dynamic window: Vs intersected with Vd (Va is checked per rollout below).
  const double v_cap = std::min(R.v_max, in.v_limit);
  double vlo = std::max(R.v_min, in.velocity.v - R.accel * P.dt);
  const double vhi = std::max(std::min(v_cap, in.velocity.v + R.accel * P.dt), R.v_min);
  double wlo = std::max(-R.omega_max, in.velocity.omega - R.alpha * P.dt);
  const double whi = std::min(R.omega_max, in.velocity.omega + R.alpha * P.dt);
  vlo = std::min(vlo, vhi);  // a current speed beyond the limits: the nearest edge
  wlo = std::min(wlo, whi);
  auto count = [](double lo, double hi, double res, int fixed) {
    if (fixed > 0) return fixed;
    return int(std::floor((hi - lo) / res + 1e-9)) + 1;
  };
  const int nv = count(vlo, vhi, P.v_res, P.v_samples);
  const int nw = count(wlo, whi, P.omega_res, P.omega_samples);
  auto value = [](double lo, double hi, double res, int n, int fixed, int i) {
    if (fixed > 0) return n > 1 ? lo + (hi - lo) * i / (n - 1) : 0.5 * (lo + hi);
    return lo + res * i;
  };
  const size_t n = size_t(nv) * size_t(nw);
  out.samples.resize(n);
  out.admissible.assign(n, 0);
  out.min_gap.assign(n, 0.0);
  out.score.assign(n, -std::numeric_limits<double>::infinity());
  std::vector<double> heading(n, 0.0), clearance(n, 0.0), velocity(n, 0.0), penalty(n, 0.0);
  const Point2D target = P.subgoal_heading ? in.subgoal : in.goal;
  // What the path ahead allows: no more clearance is asked for than it keeps.
  const double path = in.path_clearance > 0.0 ? in.path_clearance : std::numeric_limits<double>::infinity();
  const double cap = P.clearance_to_path ? std::min(P.clearance_cap, path) : P.clearance_cap;
  const double d_safe = P.penalty_to_path ? std::min(P.d_safe, path) : P.d_safe;

  // Free distance now, for lambda.
  const Point2D here{in.pose.x, in.pose.y};
  out.d_near = static_gap(here);
  double max_mover_speed = 0.0;
  for (const MovingObstacle& o : in.movers) {
    out.d_near = std::min(out.d_near, gap(o, here, 0.0, R.radius));
    max_mover_speed = std::max(max_mover_speed, std::hypot(o.velocity.x, o.velocity.y));
  }

  for (int iv = 0; iv < nv; ++iv) {
    const double v = value(vlo, vhi, P.v_res, nv, P.v_samples, iv);
    for (int iw = 0; iw < nw; ++iw) {
      const double w = value(wlo, whi, P.omega_res, nw, P.omega_samples, iw);
      const size_t i = size_t(iv) * size_t(nw) + size_t(iw);
      out.samples[i] = {v, w};
      // Roll out with the SPEC model; cos and sin advance by a fixed rotation each step.
      const double c_step = std::cos(w * P.dt), s_step = std::sin(w * P.dt);
      double c = std::cos(in.pose.yaw), s = std::sin(in.pose.yaw);
      double x = in.pose.x, y = in.pose.y;
      double least = std::numeric_limits<double>::infinity();
      // Between two poses the free distance cannot dip below (g_prev + g - travel) / 2 (it is
      // 1-Lipschitz in the robot's position and in the movers' positions): the rollout's
      // least gap counts that too, so no obstacle corner hides between samples.
      double previous = out.d_near;
      const double travel = (std::abs(v) + max_mover_speed) * P.dt;
      for (int k = 1; k <= steps_; ++k) {
        const double c2 = c * c_step - s * s_step;
        s = s * c_step + c * s_step;
        c = c2;
        x += v * P.dt * c;
        y += v * P.dt * s;
        double g = static_gap({x, y});
        for (const MovingObstacle& o : in.movers) g = std::min(g, gap(o, {x, y}, k * P.dt, R.radius));
        least = std::min({least, g, (previous + g - travel) / 2.0});
        previous = g;
        if (least <= 0.0) break;  // collides: inadmissible
      }
      out.min_gap[i] = least;
      bool ok = least > 0.0;
      if (ok && P.braking_constraint) {
        ok = std::abs(v) <= std::sqrt(2.0 * least * R.accel) &&
             std::abs(w) <= std::sqrt(2.0 * least * R.alpha);
      }
      out.admissible[i] = ok ? 1 : 0;
      if (!ok) continue;
      ++out.admissible_count;
      const double end_yaw = in.pose.yaw + w * P.dt * steps_;
      const double to_target = std::atan2(target.y - y, target.x - x);
      heading[i] = kPi - std::abs(wrap_angle(to_target - end_yaw));
      clearance[i] = std::min(least, cap);
      velocity[i] = v;
    }
  }
  if (P.safety_penalty) {
    for (size_t i = 0; i < n; ++i) {
      if (out.admissible[i]) penalty[i] = 1.2 * std::max(0.0, d_safe - out.min_gap[i]);
    }
  }

  out.lambda = 1.0;
  if (P.dynamic_velocity_weight) {
    const double far = P.d_far > 0.0 ? P.d_far : 2.0 * P.d_safe;
    if (out.d_near <= P.d_safe) {
      out.lambda = P.lambda_min;
    } else if (out.d_near >= far) {
      out.lambda = P.lambda_max;
    } else {
      out.lambda = P.lambda_min + (P.lambda_max - P.lambda_min) * (out.d_near - P.d_safe) / (far - P.d_safe);
    }
  }
  out.critics.push_back({"heading", P.heading_weight, std::move(heading), {}});
  out.critics.push_back({"clearance", P.clearance_weight, std::move(clearance), {}});
  out.critics.push_back({"velocity", P.velocity_weight * out.lambda, std::move(velocity), {}});
  for (CriticScores& c : out.critics) normalize(c.raw, c.raw, out.admissible, P.normalization, c.normalized);
  if (P.safety_penalty) {
    // Scaled by the clearance term's sigma (both are metres): under Sum the terms are
    // O(1 / rollouts), and a raw penalty would swamp them next to any obstacle (the robot then
    // only backs away); its own sum would blow millimetres up to the size of every other term.
    out.critics.push_back({"safety_penalty", -P.penalty_weight, std::move(penalty), {}});
    normalize(out.critics.back().raw, out.critics[1].raw, out.admissible, P.normalization,
              out.critics.back().normalized);
  }
  // Forward: faster than a thousandth of v_res (v samples are lo + i v_res, so "zero" may be a
  // rounding error either side of it).
  const double moving = 1e-3 * P.v_res;
  bool any_forward = false;
  for (size_t i = 0; i < n && in.require_motion; ++i) {
    any_forward = any_forward || (out.admissible[i] && out.samples[i].v > moving);
  }
  for (size_t i = 0; i < n; ++i) {
    if (!out.admissible[i]) continue;
    if (any_forward && out.samples[i].v <= moving) continue;
    double g = 0.0;
    for (const CriticScores& c : out.critics) g += c.weight * c.normalized[i];
    out.score[i] = g;
    if (out.best < 0 || g > out.score[size_t(out.best)]) out.best = int(i);
  }
  if (out.best >= 0) {
    out.status = DwaResult::Status::Ok;
    out.command = out.samples[size_t(out.best)];
  } else {
    // No admissible velocity: brake as hard as the limits allow, on the same arc (the curvature
    // the last cycle chose and checked), turning in place slows down on its own.
    out.status = DwaResult::Status::NoAdmissible;
    const double v = in.velocity.v, w = in.velocity.omega;
    out.command.v = v > 0.0 ? std::max(0.0, v - R.accel * P.dt) : std::min(0.0, v + R.accel * P.dt);
    if (std::abs(v) > 1e-9) {
      out.command.omega = w * out.command.v / v;
    } else {
      out.command.omega = w > 0.0 ? std::max(0.0, w - R.alpha * P.dt) : std::min(0.0, w + R.alpha * P.dt);
    }
  }
  return out;
}

}  // namespace gridnav::control
