#include "gridnav/sim/spacetime.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>

namespace gridnav::sim {
namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();

}  // namespace

void SpaceTimeParams::validate() const {
  // The navigator's table gives its keys' ranges (spacetime_*); these bound the lattice whoever
  // calls: its states are (horizon x speed / spacing)^2 x horizon / time unit.
  const bool ok = std::isfinite(horizon) && horizon > 0.0 && std::isfinite(speed) && speed > 0.0 &&
                  std::isfinite(margin) && margin >= 0.0 && std::isfinite(growth) && growth >= 0.0 &&
                  std::isfinite(spacing) && spacing > 0.0 && std::isfinite(robot_radius) &&
                  robot_radius >= 0.0;
  if (!ok)
    throw std::invalid_argument(
        "space-time search: horizon, speed and spacing must be > 0, margin, "
        "growth and the robot's radius >= 0, all finite");
  if (horizon * speed / spacing > 100.0)
    throw std::invalid_argument(
        "space-time search: horizon x speed / spacing must be <= 100 (the lattice's "
        "size), got " +
        std::to_string(horizon * speed / spacing));
}

Point2D SpaceTimePath::at(double t) const {
  if (points.empty()) return {};
  if (!(t > 0.0) || step <= 0.0) return points.front();
  const double k = t / step;
  if (k >= double(points.size() - 1)) return points.back();
  const auto i = size_t(k);
  const double f = k - double(i);
  return {points[i].x + f * (points[i + 1].x - points[i].x),
          points[i].y + f * (points[i + 1].y - points[i].y)};
}

SpaceTimePlanner::SpaceTimePlanner(const Grid& planning, Point2D origin, double resolution)
    : grid_(planning), origin_(origin), resolution_(resolution) {}

Cell SpaceTimePlanner::cell_of(Point2D q) const { return cell_at(q, origin_, resolution_); }

Point2D SpaceTimePlanner::centre(Cell c) const { return cell_centre(c, origin_, resolution_); }

double SpaceTimePlanner::cost_to_go(Cell c) const {
  if (!grid_.in_bounds(c) || to_go_.empty()) return std::numeric_limits<double>::infinity();
  return to_go_[size_t(c.y) * size_t(grid_.width()) + size_t(c.x)];
}

void SpaceTimePlanner::set_goal(Point2D goal, double tolerance) {
  // Octile Dijkstra from every passable cell within the tolerance of the goal (the goal's own
  // cell always: it may sit in the inflation).
  goal_ = goal;
  tolerance_ = tolerance;
  const int32_t w = grid_.width(), h = grid_.height();
  to_go_.assign(size_t(w) * size_t(h), kInf);
  using Item = std::pair<float, int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const Cell g = cell_of(goal);
  const auto r = int32_t(std::ceil(tolerance / resolution_));
  for (int32_t dy = -r; dy <= r; ++dy) {
    for (int32_t dx = -r; dx <= r; ++dx) {
      const Cell c{g.x + dx, g.y + dy};
      const Point2D q = centre(c);
      const bool own = dx == 0 && dy == 0;
      if (!grid_.in_bounds(c) ||
          (!own && (grid_.blocked(c) || std::hypot(q.x - goal.x, q.y - goal.y) > tolerance)))
        continue;
      const auto i = c.y * w + c.x;
      to_go_[size_t(i)] = 0.0f;
      open.emplace(0.0f, i);
    }
  }
  const float diag = float(std::sqrt(2.0) * resolution_), straight = float(resolution_);
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > to_go_[size_t(i)]) continue;
    const Cell c{i % w, i / w};
    for (int32_t dy = -1; dy <= 1; ++dy) {
      for (int32_t dx = -1; dx <= 1; ++dx) {
        const Cell n{c.x + dx, c.y + dy};
        if ((dx == 0 && dy == 0) || !grid_.passable(n)) continue;
        // No corner cutting: a diagonal step needs both of its side cells free.
        if (dx != 0 && dy != 0 && (!grid_.passable({c.x + dx, c.y}) || !grid_.passable({c.x, c.y + dy})))
          continue;
        const float nd = d + (dx != 0 && dy != 0 ? diag : straight);
        const auto j = n.y * w + n.x;
        if (nd < to_go_[size_t(j)]) {
          to_go_[size_t(j)] = nd;
          open.emplace(nd, j);
        }
      }
    }
  }
}

SpaceTimePath SpaceTimePlanner::plan(Point2D start, const std::vector<control::MovingObstacle>& movers,
                                     const SpaceTimeParams& p) {
  p.validate();
  SpaceTimePath out;
  const int32_t stride = std::max(1, int32_t(std::lround(p.spacing / resolution_)));
  const double h = stride * resolution_;
  const double tau = h / (2.0 * p.speed);  // a straight move takes 2 units, a diagonal 3, a wait 1
  const auto steps = int32_t(std::ceil(p.horizon / tau));
  const int32_t reach = steps / 2 + 1;  // nodes from the start in each direction
  const int32_t side = 2 * reach + 1;
  const size_t layers = size_t(steps) + 1;
  const size_t states = size_t(side) * size_t(side) * layers;
  out.step = tau;
  const Cell origin = cell_of(start);
  if (!grid_.in_bounds(origin)) return out;
  // The movers that can come near the lattice within the horizon.
  std::vector<const control::MovingObstacle*> near;
  const double extent = reach * h * std::sqrt(2.0) + p.robot_radius + p.margin + p.growth * p.horizon;
  for (const auto& o : movers) {
    const double speed = std::hypot(o.velocity.x, o.velocity.y);
    if (std::hypot(o.position.x - start.x, o.position.y - start.y) - o.reach() - 2.0 * speed * p.horizon <=
        extent)
      near.push_back(&o);
  }
  if (g_.size() < states) {
    g_.assign(states, std::numeric_limits<double>::infinity());
    parent_.assign(states, -1);
    stamp_.assign(states, 0);
  }
  // g_ and parent_ hold for a state whose stamp is this call's generation.
  if (++generation_ == 0) {  // wrapped
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    generation_ = 1;
  }
  const uint32_t gen = generation_;
  verdict_.assign(states, 0);  // 0 unknown, 1 free, 2 blocked (by a mover)
  auto& verdict = verdict_;
  auto node_cell = [&](int32_t node) {
    return Cell{origin.x + (node % side - reach) * stride, origin.y + (node / side - reach) * stride};
  };
  auto free_at = [&](size_t s) {
    if (verdict[s] == 0) {
      const int32_t node = int32_t(s / layers);
      const double t = double(s % layers) * tau;
      const Point2D x = centre(node_cell(node));
      bool ok = true;
      for (const auto* o : near) {
        if (control::gap(*o, x, t, p.robot_radius) < p.margin + p.growth * t) {
          ok = false;
          break;
        }
      }
      verdict[s] = ok ? 1 : 2;
      if (!ok) out.constrained = true;
    }
    return verdict[s] == 1;
  };
  auto heuristic = [&](int32_t node) { return cost_to_go(node_cell(node)) / p.speed; };
  using Item = std::pair<double, int64_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const int32_t start_node = reach * side + reach;
  const auto s0 = size_t(start_node) * layers;
  g_[s0] = 0.0;
  stamp_[s0] = gen;
  parent_[s0] = -1;
  open.emplace(heuristic(start_node), int64_t(s0));
  int64_t end = -1;
  while (!open.empty()) {
    const auto [f, s] = open.top();
    open.pop();
    const auto su = size_t(s);
    const int32_t node = int32_t(su / layers);
    const auto k = int32_t(su % layers);
    const double g = g_[su];
    if (f > g + heuristic(node) + 1e-9) continue;  // stale
    ++out.expanded;
    const Cell c = node_cell(node);
    if (k == steps || cost_to_go(c) <= 0.0) {
      if (std::isfinite(f)) end = s;  // else walled in: only waiting was left
      out.cost = f;
      break;
    }
    const int32_t nx = node % side, ny = node / side;
    for (int32_t dy = -1; dy <= 1; ++dy) {
      for (int32_t dx = -1; dx <= 1; ++dx) {
        const bool wait = dx == 0 && dy == 0, diagonal = dx != 0 && dy != 0;
        const int32_t dk = wait ? 1 : diagonal ? 3 : 2;
        const int32_t kn = std::min(steps, k + dk);
        if (nx + dx < 0 || ny + dy < 0 || nx + dx >= side || ny + dy >= side) continue;
        const int32_t next = node + dy * side + dx;
        const Cell nc = node_cell(next);
        if (!wait) {
          // The cells it passes (a lattice wider than a cell) and the node, free of the walls;
          // no corner cut.
          bool clear = std::isfinite(cost_to_go(nc));
          for (int32_t j = 1; j <= stride && clear; ++j) clear = grid_.passable({c.x + dx * j, c.y + dy * j});
          if (diagonal && clear) clear = grid_.passable({c.x + dx, c.y}) && grid_.passable({c.x, c.y + dy});
          if (!clear) continue;
        }
        // Free of the movers: the node left until half-way, the node reached from half-way on.
        const auto sn = size_t(next) * layers + size_t(kn);
        const auto half = size_t(std::min(steps, k + (dk + 1) / 2));
        if (!free_at(sn)) continue;
        if (!wait && !free_at(size_t(node) * layers + half)) continue;
        if (!wait && dk == 3 && !free_at(size_t(next) * layers + size_t(std::min(steps, k + 2)))) continue;
        const double gn = g + (kn - k) * tau;
        if (stamp_[sn] == gen && g_[sn] <= gn) continue;
        stamp_[sn] = gen;
        g_[sn] = gn;
        parent_[sn] = int32_t(s);
        open.emplace(gn + heuristic(next), int64_t(sn));
      }
    }
  }
  if (end < 0) return out;
  // Back from the end: one point per time unit (a move's points interpolated).
  std::vector<std::pair<int32_t, Point2D>> chain;  // (k, where)
  for (int64_t s = end; s >= 0; s = parent_[size_t(s)]) {
    const auto su = size_t(s);
    chain.emplace_back(int32_t(su % layers),
                       s == int64_t(s0) ? start : centre(node_cell(int32_t(su / layers))));
    if (s == int64_t(s0)) break;
  }
  std::reverse(chain.begin(), chain.end());
  out.points.push_back(chain.front().second);
  for (size_t i = 1; i < chain.size(); ++i) {
    const auto [k0, a] = chain[i - 1];
    const auto [k1, b] = chain[i];
    for (int32_t k = k0 + 1; k <= k1; ++k) {
      const double f = double(k - k0) / double(k1 - k0);
      out.points.push_back({a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)});
    }
  }
  out.ok = true;
  return out;
}

}  // namespace gridnav::sim
