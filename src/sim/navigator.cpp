#include "gridnav/sim/navigator.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>

#include "gridnav/core/distance_field.hpp"

namespace gridnav::sim {
namespace {
double dist(Point2D a, Point2D b) { return std::hypot(b.x - a.x, b.y - a.y); }
Point2D xy(const Pose2D& p) { return {p.x, p.y}; }
}  // namespace

SensorParams NavigatorParams::sensor(double position_noise, uint64_t seed) const {
  return {sensor_range, line_of_sight, position_noise, seed};
}

Navigator::Navigator(const World& world, const NavigatorParams& params)
    : params_(params),
      resolution_(world.resolution),
      origin_(world.origin),
      shape_(world.cell_shape),
      belief_(world.known),
      tracker_(params.tracker) {
  params_.validate();
  robot_reach_ = params_.dwa.robot.bounding_radius();
  // DWA sees blocked cells as discs: for squares, the circumscribed disc (never optimistic).
  params_.dwa.obstacle_cell_radius = resolution_ * (shape_ == CellShape::Square ? std::sqrt(0.5) : 0.5);
  rebuild_maps();
}

Grid Navigator::inflated(double radius) const {
  // The map edge is an obstacle for planning as it is for DWA.
  return params_.square_inflation ? inflate_square(belief_, square_cells(radius), true)
                                  : inflate(belief_, radius / resolution_, true);
}

int32_t Navigator::square_cells(double radius) const {
  return int32_t(std::floor(radius / resolution_ + 1e-9));
}

void Navigator::add_to_planning(Cell c) {
  if (params_.square_inflation) {
    inflate_square_add(planning_, c, square_cells(inflation_));
  } else {
    inflate_add(planning_, c, inflation_ / resolution_);
  }
}

void Navigator::rebuild_maps(const std::vector<Cell>* added) {
  inflation_ =
      params_.inflation >= 0.0 ? params_.inflation : params_.dwa.robot.inscribed_radius() + 0.5 * resolution_;
  if (added != nullptr && !planning_tight_ && planning_.width() == belief_.width() &&
      planning_.height() == belief_.height()) {
    for (const Cell& c : *added) add_to_planning(c);  // inflated(inflation_) of the new belief, exactly
  } else {
    planning_ = inflated(inflation_);
    planning_tight_ = false;
  }
  if (params_.costmap) {
    CostmapParams c;
    c.inscribed_radius = inflation_;  // the planning grid's cells: lethal for the planner anyway
    // nav2's rule: the costs reach at least the circumscribed radius, so a polygon robot's plan
    // pays for passing where its corners would come near a wall.
    c.inflation_radius = std::max({inflation_, params_.cost_inflation_radius, robot_reach_});
    c.cost_scaling_factor = params_.cost_scaling_factor;
    costmap_ = std::make_unique<Costmap>(belief_, resolution_, c);
  }
  // The map edge is an obstacle for the robot (leaving the map is a collision). Revealed cells
  // update the map in place, its distance field and the DWA's estimate where they change it.
  if (added != nullptr && dwa_ && clearance_ && clearance_->grid().width() == belief_.width() &&
      clearance_->grid().height() == belief_.height()) {
    dwa_->update_map(*clearance_, clearance_->add_obstacles(*added));
  } else {
    clearance_ = std::make_unique<ClearanceMap>(belief_, resolution_, origin_, true);
    dwa_ = std::make_unique<control::DwaPlanner>(*clearance_, params_.dwa);
  }
  spacetime_stale_ = true;
  if (costmap_) dwa_->read_costmap(costmap_->params());  // the clearance critic reads the same inflation
}

Cell Navigator::free_cell_near(Cell c) const {
  // The nearest free cell of the planning grid (breadth first, 8-connected), for a robot that
  // sits inside the inflation after a replan near obstacles.
  if (planning_.passable(c)) return c;
  std::vector<uint8_t> seen(size_t(planning_.cell_count()), 0);
  std::queue<Cell> q;
  auto idx = [&](Cell k) { return size_t(k.y) * size_t(planning_.width()) + size_t(k.x); };
  if (!planning_.in_bounds(c)) return c;
  q.push(c);
  seen[idx(c)] = 1;
  while (!q.empty()) {
    const Cell k = q.front();
    q.pop();
    if (planning_.passable(k)) return k;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell n{k.x + dx, k.y + dy};
        if (!planning_.in_bounds(n) || seen[idx(n)]) continue;
        seen[idx(n)] = 1;
        q.push(n);
      }
    }
  }
  return c;
}

Cell Navigator::cell_of(Point2D p) const { return gridnav::cell_at(p, origin_, resolution_); }

std::unique_ptr<plan::GlobalPlanner> Navigator::planner_on(const Grid& grid) const {
  plan::PlannerOptions o = params_.planner_options;
  o.cost.costmap = costmap_.get();
  return plan::make_planner(params_.planner, grid, o);
}

bool Navigator::replan_from(Pose2D pose, const std::vector<Cell>& closed) {
  const Cell here = cell_of(xy(pose));
  const Cell goal = cell_of(goal_);
  if (!closed.empty()) {
    // A detour round the closed cells (a mover's lane), on a copy: nothing changes without one.
    Grid open = planning_;
    for (const Cell& c : closed) planning_.set_blocked(c.x, c.y, true);
    plan::PlanQuery query{free_cell_near(here), free_cell_near(goal), {}, {}};
    plan::PlanResult r = planner_on(planning_)->plan(query);
    planning_ = std::move(open);
    if (!r.ok()) return false;
    has_path_ = true;
    expanded_ = std::move(r.expanded_cells);
    adopt(r.waypoints, xy(pose));
    return true;
  }
  auto planner = planner_on(planning_);
  plan::PlanQuery query{free_cell_near(here), free_cell_near(goal), {}, {}};
  query.record_expanded = record_search_;
  plan::PlanResult r = planner->plan(query);
  if (!r.ok() && params_.tight_fallback && inflation_ > 0.0) {
    // A passage exactly as wide as the inflation allows: its cells lie at exactly the inflation
    // from the walls, so it is closed, though the robot fits through its middle (between cell
    // centres). Plan again with the inflation a hundredth of a cell smaller: that opens such
    // passages and nothing else. The tighter grid is kept until the known map changes; DWA
    // checks every rollout.
    planning_ = inflated(std::max(0.0, inflation_ - 0.01 * resolution_));
    planning_tight_ = true;
    spacetime_stale_ = true;
    planner = planner_on(planning_);
    r = planner->plan(query);
  }
  has_path_ = r.ok();
  expanded_ = std::move(r.expanded_cells);
  if (!r.ok()) return false;
  adopt(r.waypoints, xy(pose));
  return true;
}

void Navigator::adopt(const std::vector<Cell>& waypoints, Point2D from) {
  jump_points_ = waypoints;
  smooth::SmoothOptions o;
  o.sample_spacing = params_.sample_spacing;
  o.spline = params_.spline;
  o.radius = 0.0;  // the inflated grid already keeps the robot clear; DWA checks the rest
  // With a costmap the curve crosses no cost the planned path does not (up to the inflation).
  if (costmap_) o.keep_path_clearance = costmap_->params().inflation_radius;
  reference_ = smooth::smooth_path(waypoints, *clearance_, o).samples;
  // The reference starts at the cell centre; the last sample is the goal itself.
  reference_.back().pose.x = goal_.x;
  reference_.back().pose.y = goal_.y;
  progress_ = 0;
  // A robot standing off the free cells (in the inflation) starts farther from the path than
  // `deviation`: that much more is no deviation (else it plans again every cycle, in vain).
  deviation_allowance_ = dist(from, xy(reference_.front().pose));
}

double Navigator::remaining(Point2D p) const {
  // The path left to drive: to the reference sample reached, then along the reference. On a
  // detour the distance to the goal may grow while this shrinks.
  if (reference_.empty()) return dist(p, goal_);
  return dist(p, xy(reference_[progress_].pose)) + reference_.back().s - reference_[progress_].s;
}

bool Navigator::start(Pose2D pose, Point2D goal) {
  goal_ = goal;
  started_ = true;
  replans_ = 0;
  const bool ok = replan_from(pose);
  stall_best_ = remaining(xy(pose));
  stall_since_ = 0.0;
  recover_until_ = -1.0;
  return ok;
}

const char* to_string(ReplanReason r) {
  switch (r) {
    case ReplanReason::None:
      return "";
    case ReplanReason::Blocked:
      return "blocked";
    case ReplanReason::Deviation:
      return "deviation";
    case ReplanReason::NoAdmissible:
      return "no_admissible";
    case ReplanReason::Stall:
      return "stall";
    case ReplanReason::MoverLane:
      return "mover_lane";
  }
  return "";
}

ReplanReason Navigator::update_belief(const Observation& obs) {
  std::vector<Cell> added;
  for (const Cell& c : obs.revealed) {
    if (!belief_.in_bounds(c) || belief_.blocked(c)) continue;
    belief_.set_blocked(c.x, c.y, true);
    added.push_back(c);
  }
  if (added.empty()) return ReplanReason::None;
  rebuild_maps(&added);
  // Does a new cell block the path ahead (within the inflation of a remaining sample)?
  for (size_t i = progress_; i < reference_.size(); ++i) {
    const Cell c = cell_of(xy(reference_[i].pose));
    if (planning_.in_bounds(c) && planning_.blocked(c)) return ReplanReason::Blocked;
  }
  return ReplanReason::None;
}

ReplanReason Navigator::track_progress(Point2D p) {
  // The nearest reference sample a little ahead of the last one reached.
  if (reference_.empty()) return ReplanReason::None;
  size_t best = progress_;
  double best_d = 1e300;
  const size_t end =
      std::min(reference_.size(), progress_ + size_t(4.0 * params_.lookahead / params_.sample_spacing) + 8);
  for (size_t i = progress_; i < end; ++i) {
    const double d = dist(xy(reference_[i].pose), p);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  progress_ = best;
  off_path_ = best_d;
  deviation_allowance_ = std::min(deviation_allowance_, best_d);  // shrinks as it joins the path
  return best_d > params_.deviation + deviation_allowance_ ? ReplanReason::Deviation : ReplanReason::None;
}

ReplanReason Navigator::check_stall(Point2D p, double t) {
  // Stall: the path left has not shrunk by stall_progress for stall_time.
  const double left = remaining(p);
  if (left < stall_best_ - params_.stall_progress) {
    stall_best_ = left;
    stall_since_ = t;
    return ReplanReason::None;
  }
  return t - stall_since_ > params_.stall_time ? ReplanReason::Stall : ReplanReason::None;
}

void Navigator::replan(ReplanReason why, Pose2D pose, double t, NavigatorStep& out) {
  // Stalled: for a while aim at the path just ahead, not at the look-ahead point, which may lie
  // round a corner the robot faces (it then stands still, facing it, with every forward arc
  // blocked); turning onto the path's own direction gets it moving.
  if (why == ReplanReason::Stall) recover_until_ = t + params_.recovery_time;
  if (!params_.replan) return;
  ++replans_;
  out.replanned = true;
  out.replan_reason = why;
  if (why == ReplanReason::MoverLane) {
    // A detour round the lane, or the same path (and go on waiting).
    for (const Track& k : tracker_.tracks()) {
      if (k.id == hold_track_) replan_from(pose, lane_cells(k));
    }
  } else {
    out.no_path = !replan_from(pose);
  }
  stall_best_ = remaining(xy(pose));
  stall_since_ = t;
}

namespace {

// [s] to drive d metres from speed v0, accelerating at a up to v_max.
double travel_time(double d, double v0, double a, double v_max) {
  if (d <= 0.0) return 0.0;
  v0 = std::clamp(v0, 0.0, v_max);
  const double d_acc = (v_max * v_max - v0 * v0) / (2.0 * a);
  if (d <= d_acc) return (std::sqrt(v0 * v0 + 2.0 * a * d) - v0) / a;
  return (v_max - v0) / a + (d - d_acc) / v_max;
}

// Where a tracked mover may be, and from when [s]: its lane, and straight ahead (up to `look`
// metres). A place it is heading for it can reach in a straight line; one behind it only after
// turning, and it turns no sooner than the farthest place of its lane ahead of it (where it has
// been, so on its route).
std::vector<std::pair<Point2D, double>> mover_places(const control::MovingObstacle& o,
                                                     const std::vector<Point2D>& lane, double speed,
                                                     double look) {
  const double vx = o.velocity.x / speed, vy = o.velocity.y / speed;
  auto along = [&](Point2D q) { return (q.x - o.position.x) * vx + (q.y - o.position.y) * vy; };
  Point2D ahead = o.position;
  for (const Point2D& q : lane) {
    if (along(q) > along(ahead)) ahead = q;
  }
  std::vector<std::pair<Point2D, double>> places;
  for (const Point2D& q : lane) {
    const double d = along(q) >= 0.0 ? dist(q, o.position) : dist(o.position, ahead) + dist(ahead, q);
    places.emplace_back(q, d / speed);
  }
  const double ray = std::min(look, speed * kRayTime);
  for (double d = 0.0; d <= ray; d += 0.25) {
    const double tau = d / speed;
    places.emplace_back(Point2D{o.position.x + o.velocity.x * tau, o.position.y + o.velocity.y * tau}, tau);
  }
  return places;
}

}  // namespace

std::vector<Cell> Navigator::lane_cells(const Track& k) const {
  // The mover's outline inflated like the map. (Counting the gate's whole band, a detour in the
  // crossing-mover test ran into the lane's unseen part and collided: the seen lane is not all
  // of it, one reason the gate is off by default.)
  const double size = control::MovingObstacle::outline(k.radius, k.box, k.half_extent).reach();
  const double reach = size + inflation_;
  const auto r = int32_t(std::ceil(reach / resolution_));
  std::vector<Cell> out;
  for (const Point2D& q : k.lane) {
    const Cell c = cell_of(q);
    for (int32_t dy = -r; dy <= r; ++dy) {
      for (int32_t dx = -r; dx <= r; ++dx) {
        const Cell n{c.x + dx, c.y + dy};
        const Point2D centre{origin_.x + (n.x + 0.5) * resolution_, origin_.y + (n.y + 0.5) * resolution_};
        if (planning_.in_bounds(n) && dist(centre, q) <= reach) out.push_back(n);
      }
    }
  }
  return out;
}

ReplanReason Navigator::lane_gate(Point2D p, double t, double v) {
  // Where the path ahead first runs through a tracked mover's lane, can the robot be through
  // before the mover can be anywhere there (with lane_margin_time to spare)? If not, and it can
  // still stop before the lane, it waits there.
  hold_s_ = -1.0;
  if (!params_.lane_gate || reference_.empty()) return ReplanReason::None;
  const auto& robot = params_.dwa.robot;
  const double s_robot = arc_position(p);
  const double stop = v * v / (2.0 * robot.accel) + 0.05;
  const double v_cross = 0.9 * std::min(robot.v_max, speed_limit(p));
  const double look = 20.0;  // [m] of path ahead
  for (const Track& k : tracker_.tracks()) {
    const control::MovingObstacle o = k.at(t);
    const double speed = std::max(k.lane_speed, std::hypot(o.velocity.x, o.velocity.y));
    if (!(speed > 0.0)) continue;
    const std::vector<std::pair<Point2D, double>> places = mover_places(o, k.lane, speed, look);
    size_t first = 0, last = 0;
    double arrival = std::numeric_limits<double>::infinity();
    bool inside = false;
    for (size_t i = progress_; i < reference_.size() && reference_[i].s <= s_robot + look; ++i) {
      const Point2D x = xy(reference_[i].pose);
      bool hit = false;
      for (const auto& [q, when] : places) {
        if (control::shape_gap(o, q, x, robot_reach_) > params_.lane_clearance) continue;
        hit = true;
        arrival = std::min(arrival, when);
      }
      if (hit && !inside) first = i;
      if (hit) last = i;
      if (inside && !hit) break;  // the first stretch only
      inside = hit;
    }
    if (!std::isfinite(arrival)) continue;
    const double s_in = reference_[first].s, s_out = reference_[last].s;
    if (s_in - s_robot < stop) continue;  // in it, or too close to stop before it: go through
    const double clear = travel_time(s_out - s_robot + robot_reach_, v, robot.accel, v_cross);
    // The margin to start crossing; once started, enough to be through (no stop and go).
    const double margin = k.id == crossing_track_ ? 0.0 : params_.lane_margin_time;
    if (arrival >= clear + margin) {
      if (s_in - s_robot < 2.0) crossing_track_ = k.id;
      continue;
    }
    if (k.id == crossing_track_) crossing_track_ = -1;
    const double s_hold = std::max(0.0, s_in - params_.lane_hold_distance);  // hold_s_ < 0 means "none"
    if (hold_s_ < 0.0 || s_hold < hold_s_) {
      hold_s_ = s_hold;
      hold_track_ = k.id;
    }
  }
  if (hold_s_ < 0.0) {
    hold_since_ = -1.0;
    return ReplanReason::None;
  }
  if (hold_since_ < 0.0) hold_since_ = t;
  if (t - hold_since_ <= params_.lane_replan_time) return ReplanReason::None;
  hold_since_ = t;
  return ReplanReason::MoverLane;
}

Point2D Navigator::choose_subgoal(control::Twist2D velocity, double t) const {
  // lookahead metres along the reference from the robot's sample.
  if (reference_.empty()) return goal_;
  double ahead = params_.lookahead;
  if (t < recover_until_) ahead = std::min(ahead, std::max(2.0 * resolution_, robot_reach_));
  // Far enough that a rollout at the current speed does not pass it (past the sub-goal the
  // heading term turns round and holds the robot back).
  if (params_.adaptive_lookahead)
    ahead = std::max(ahead, std::abs(velocity.v) * params_.dwa.predict_time + 0.5);
  double s = reference_[progress_].s + ahead;
  // Waiting before a mover's lane: aim at the place to wait, not across the lane.
  if (hold_s_ >= 0.0) s = std::min(s, std::max(hold_s_, reference_[progress_].s));
  for (size_t i = progress_; i < reference_.size(); ++i) {
    if (reference_[i].s >= s) return xy(reference_[i].pose);
  }
  return goal_;
}

double Navigator::speed_limit(Point2D p) const {
  // Slow down to stop at the goal: v <= sqrt(2 a d) with d the distance left.
  const double accel = params_.dwa.robot.accel;
  double limit =
      std::max(0.05, std::sqrt(2.0 * accel * std::max(0.0, dist(p, goal_) - 0.5 * params_.goal_tolerance)));
  // Never faster than it can stop within what the sensor sees: an unknown cell's centre appears
  // at sensor_range at the nearest, its body up to sqrt(1/2) cell closer (a cell of margin).
  if (params_.sensing_speed_limit) {
    const double seen = params_.sensor_range - robot_reach_ - resolution_;
    limit = std::min(limit, std::max(0.05, std::sqrt(2.0 * accel * std::max(0.0, seen))));
  }
  return limit;
}

bool Navigator::spacetime_subgoal(Point2D p, double t, NavigatorStep& out) {
  if (!params_.spacetime || out.movers.empty()) {
    spacetime_at_ = -1e300;
    return false;
  }
  // Searched at most every spacetime_period; between, the last plan's point as far ahead.
  if (t - spacetime_at_ >= params_.spacetime_period - 1e-9) {
    spacetime_path_ = search_spacetime(p, out.movers);
    spacetime_at_ = t;
  }
  if (!spacetime_path_.ok) return false;
  if (params_.spacetime_keeps_path) deviation_allowance_ = std::max(deviation_allowance_, off_path_);
  out.subgoal = spacetime_path_.at(t - spacetime_at_ + params_.spacetime_lead);
  out.spacetime = true;
  return true;
}

SpaceTimePath Navigator::search_spacetime(Point2D p, const std::vector<control::MovingObstacle>& movers) {
  if (!spacetime_) spacetime_ = std::make_unique<SpaceTimePlanner>(origin_, resolution_);
  if (spacetime_stale_) {
    spacetime_->set_goal(planning_, goal_, params_.goal_tolerance);
    spacetime_stale_ = false;
  }
  SpaceTimePath path =
      spacetime_->plan(planning_, p, movers, params_.spacetime_search(resolution_, robot_reach_));
  if (!path.constrained) path.ok = false;  // no mover in the way: the reference's sub-goal
  return path;
}

double follow_speed_limit(Pose2D pose, const std::vector<control::MovingObstacle>& movers,
                          double robot_radius, double distance) {
  constexpr double kNear = 0.3, kSide = 0.2;  // [m]
  double limit = std::numeric_limits<double>::infinity();
  if (!(distance > kNear)) return limit;
  const double c = std::cos(pose.yaw), sn = std::sin(pose.yaw);
  for (const control::MovingObstacle& o : movers) {
    const double dx = o.position.x - pose.x, dy = o.position.y - pose.y;
    const double ahead = dx * c + dy * sn, side = std::abs(dy * c - dx * sn);
    const double size = o.reach();
    const double gap = ahead - size - robot_radius;
    if (ahead <= 0.0 || side > size + robot_radius + kSide || gap >= distance) continue;
    const double away = std::max(0.0, o.velocity.x * c + o.velocity.y * sn);
    limit = std::min(limit, away * std::clamp((gap - kNear) / (distance - kNear), 0.0, 1.0));
  }
  return limit;
}

double Navigator::arc_position(Point2D p) const {
  // The sample reached, plus how far the robot is past it along the path's direction there.
  const smooth::PathSample& r = reference_[progress_];
  return r.s +
         std::max(0.0, (p.x - r.pose.x) * std::cos(r.pose.yaw) + (p.y - r.pose.y) * std::sin(r.pose.yaw));
}

double Navigator::hold_limit(Point2D p) const {
  // Waiting before a mover's lane: stop at the hold point.
  if (hold_s_ < 0.0) return std::numeric_limits<double>::infinity();
  const double left = hold_s_ - arc_position(p);
  return std::sqrt(2.0 * params_.dwa.robot.accel * std::max(0.0, left));
}

double Navigator::path_clearance() const {
  // The least free distance the reference keeps within the rollouts' reach.
  if (reference_.empty()) return std::numeric_limits<double>::infinity();
  const double reach =
      reference_[progress_].s + params_.dwa.robot.v_max * params_.dwa.predict_time + params_.lookahead;
  // Between samples too (they are sample_spacing apart; a corner can lie between two).
  double least = std::numeric_limits<double>::infinity();
  for (size_t i = progress_; i < reference_.size() && reference_[i].s <= reach; ++i) {
    const Point2D a = xy(reference_[i].pose);
    least = std::min(least, dwa_->static_gap(a));
    if (i + 1 == reference_.size()) break;
    const Point2D b = xy(reference_[i + 1].pose);
    const int n = int(std::ceil(dist(a, b) / (0.5 * resolution_)));
    for (int k = 1; k < n; ++k) {
      const double f = double(k) / n;
      least = std::min(least, dwa_->static_gap(Point2D{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)}));
    }
  }
  // At least 5 cm: the reference runs through cell centres and may pass a corner closer than
  // the robot can; with a 1 cm floor the robot stood still in more MRPB cases (11 of 25
  // reached instead of 24).
  return std::max(0.05, least);
}

void Navigator::recover_by_turning(Pose2D pose, control::Twist2D velocity, Point2D subgoal,
                                   NavigatorStep& out) const {
  // Recovering and no forward arc is free: turn on the spot (always free of static obstacles
  // for a disc, checked for a polygon) towards the heading, within 0.8 rad, with the most room straight ahead
  // among those that still lead towards the sub-goal.
  const Point2D p = xy(pose);
  const Point2D to{subgoal.x - p.x, subgoal.y - p.y};
  const double len = std::max(1e-9, std::hypot(to.x, to.y));
  double best = 0.0, best_yaw = pose.yaw;
  for (int k = -8; k <= 8; ++k) {
    const double yaw = pose.yaw + 0.1 * k;
    const double cx = std::cos(yaw), cy = std::sin(yaw);
    if ((cx * to.x + cy * to.y) / len < 0.2) continue;
    double room = std::numeric_limits<double>::infinity();
    for (int i = 1; i <= 6; ++i) {
      const double s = 0.05 * i;
      room = std::min(room, dwa_->static_gap(Point2D{p.x + s * cx, p.y + s * cy}));
    }
    if (room > best + 1e-9) {
      best = room;
      best_yaw = yaw;
    }
  }
  if (best <= 0.0 || std::abs(best_yaw - pose.yaw) <= 1e-9) return;
  const auto& robot = params_.dwa.robot;
  const double dt = params_.dwa.dt;
  // Within the window: |omega| <= omega_max and omega changes by at most alpha dt.
  const double lo = std::max(-robot.omega_max, velocity.omega - robot.alpha * dt);
  const double hi = std::min(robot.omega_max, velocity.omega + robot.alpha * dt);
  if (lo > hi) return;
  const control::Twist2D turn{0.0, std::clamp((best_yaw - pose.yaw) / dt, lo, hi)};
  // A polygon sweeps its corners round as it turns: only a turn that keeps them free.
  for (int k = 1; k <= 8 && !params_.dwa.robot.footprint.empty(); ++k) {
    if (dwa_->static_gap(Pose2D{p.x, p.y, pose.yaw + turn.omega * dt * k / 8.0}) <= 0.0) return;
  }
  out.command = turn;
}

NavigatorStep Navigator::step(const Observation& obs, Pose2D pose, control::Twist2D velocity) {
  if (!started_) throw std::logic_error("Navigator::step before start(): there is no goal to steer to");
  NavigatorStep out;
  const double t = obs.t;
  const Point2D p = xy(pose);
  // 1. Belief and tracks: the static cells seen, the movers detected.
  out.revealed = obs.revealed;
  ReplanReason reason = update_belief(obs);
  tracker_.update(obs.movers, t);
  out.movers = tracker_.predicted(t);
  // 2. Progress along the reference, the deviation from it; 3. movers' lanes on the path ahead
  // (cross now, or wait before them); stalls (waiting before a lane is none).
  const ReplanReason deviation = track_progress(p);
  if (reason == ReplanReason::None) reason = deviation;
  const ReplanReason lane = lane_gate(p, t, std::abs(velocity.v));
  if (hold_s_ >= 0.0) {
    stall_best_ = remaining(p);
    stall_since_ = t;
  }
  const ReplanReason stall = check_stall(p, t);
  if (reason == ReplanReason::None) reason = stall;
  if (reason == ReplanReason::None) reason = lane;
  if (reason != ReplanReason::None) replan(reason, pose, t, out);
  out.holding = hold_s_ >= 0.0 && !out.replanned;
  // 4. The sub-goal, and 5. DWA towards it.
  out.subgoal = choose_subgoal(velocity, t);
  spacetime_subgoal(p, t, out);
  control::DwaInput input{pose, velocity, goal_, out.subgoal, out.movers};
  input.v_limit = speed_limit(p);
  if (out.holding) input.v_limit = std::min(input.v_limit, hold_limit(p));
  // The following distance stops the robot behind a mover that turns back and leaves the rest to
  // the evasion; without the evasion (the classic evaluation) it stands in the mover's way.
  if (params_.dwa.evasion) {
    input.v_limit =
        std::min(input.v_limit, follow_speed_limit(pose, out.movers, robot_reach_, params_.follow_distance));
  }
  input.path_clearance = path_clearance();
  input.require_motion = t < recover_until_;
  input.goal_tolerance = params_.goal_tolerance;
  control::DwaResult r = dwa_->plan(input);
  out.command = r.command;
  out.evasive = r.status == control::DwaResult::Status::Evasive;
  if (r.status == control::DwaResult::Status::NoAdmissible) {
    out.no_admissible = true;
    if (!out.replanned) replan(ReplanReason::NoAdmissible, pose, t, out);
  }
  // 6. Recovery.
  if (input.require_motion && r.status == control::DwaResult::Status::Ok &&
      std::abs(r.command.v) < 1e-3 * params_.dwa.v_res) {
    recover_by_turning(pose, velocity, out.subgoal, out);
  }
  out.dwa = std::move(r);
  return out;
}

}  // namespace gridnav::sim
