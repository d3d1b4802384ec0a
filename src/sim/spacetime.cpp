#include "gridnav/sim/spacetime.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <queue>
#include <stdexcept>
#include <string>

#include "gridnav/core/param_table.hpp"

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
        number_text(horizon * speed / spacing));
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

SpaceTimePlanner::SpaceTimePlanner(Point2D origin, double resolution)
    : origin_(origin), resolution_(resolution) {}

Cell SpaceTimePlanner::cell_of(Point2D q) const { return cell_at(q, origin_, resolution_); }

Point2D SpaceTimePlanner::centre(Cell c) const { return cell_centre(c, origin_, resolution_); }

double SpaceTimePlanner::cost_to_go(Cell c) const {
  if (c.x < 0 || c.y < 0 || c.x >= width_ || c.y >= height_) return std::numeric_limits<double>::infinity();
  return to_go_[size_t(c.y) * size_t(width_) + size_t(c.x)];
}

void SpaceTimePlanner::set_goal(const Grid& grid, Point2D goal, double tolerance) {
  // Octile Dijkstra from every passable cell within the tolerance of the goal (the goal's own
  // cell always: it may sit in the inflation).
  const int32_t w = grid.width(), h = grid.height();
  width_ = w;
  height_ = h;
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
      if (!grid.in_bounds(c) ||
          (!own && (grid.blocked(c) || std::hypot(q.x - goal.x, q.y - goal.y) > tolerance)))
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
        if ((dx == 0 && dy == 0) || !grid.passable(n)) continue;
        // No corner cutting: a diagonal step needs both of its side cells free.
        if (dx != 0 && dy != 0 && (!grid.passable({c.x + dx, c.y}) || !grid.passable({c.x, c.y + dy})))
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

// One search's lattice: its geometry, each node's cell, centre and heuristic, and the movers near
// it tabulated at every time unit.
struct SpaceTimePlanner::Lattice {
  int32_t stride = 1, steps = 0, reach = 0, side = 0;
  size_t layers = 0;
  double tau = 0.0;  // [s] a straight move takes 2 units, a diagonal 3, a wait 1
  Cell origin;
  std::vector<Point2D> centres;  // per node
  std::vector<double> h;         // per node: the cost to go [s] at the planning speed (+inf: closed)
  std::vector<const control::MovingObstacle*> near;
  std::vector<Point2D> mover_at;  // layer * near.size() + j: mover j's centre at that time

  size_t state(int32_t node, int32_t k) const { return size_t(node) * layers + size_t(std::min(k, steps)); }
  int32_t node_of(size_t s) const { return int32_t(s / layers); }
  int32_t layer_of(size_t s) const { return int32_t(s % layers); }
  Cell cell(int32_t node) const {
    return {origin.x + (node % side - reach) * stride, origin.y + (node / side - reach) * stride};
  }
};

SpaceTimePlanner::Lattice SpaceTimePlanner::lattice(Point2D start,
                                                    const std::vector<control::MovingObstacle>& movers,
                                                    const SpaceTimeParams& p) const {
  Lattice L;
  L.stride = std::max(1, int32_t(std::lround(p.spacing / resolution_)));
  const double h = L.stride * resolution_;
  L.tau = h / (2.0 * p.speed);
  L.steps = int32_t(std::ceil(p.horizon / L.tau));
  L.reach = L.steps / 2 + 1;  // nodes from the start in each direction
  L.side = 2 * L.reach + 1;
  L.layers = size_t(L.steps) + 1;
  L.origin = cell_of(start);
  const auto nodes = size_t(L.side) * size_t(L.side);
  L.centres.resize(nodes);
  L.h.resize(nodes);
  for (size_t n = 0; n < nodes; ++n) {
    const Cell c = L.cell(int32_t(n));
    L.centres[n] = centre(c);
    L.h[n] = cost_to_go(c) / p.speed;
  }
  // The movers that can come near the lattice within the horizon, where they are predicted.
  const double extent = L.reach * h * std::sqrt(2.0) + p.robot_radius + p.margin + p.growth * p.horizon;
  for (const auto& o : movers) {
    const double speed = std::hypot(o.velocity.x, o.velocity.y);
    if (std::hypot(o.position.x - start.x, o.position.y - start.y) - o.reach() - 2.0 * speed * p.horizon <=
        extent)
      L.near.push_back(&o);
  }
  L.mover_at.resize(L.layers * L.near.size());
  for (size_t k = 0; k < L.layers; ++k) {
    for (size_t j = 0; j < L.near.size(); ++j)
      L.mover_at[k * L.near.size() + j] = L.near[j]->centre_at(double(k) * L.tau);
  }
  return L;
}

bool SpaceTimePlanner::free_at(const Lattice& L, size_t s, const SpaceTimeParams& p, SpaceTimePath& out) {
  // Cached per state: no mover (where predicted then) within the margin of the node's centre.
  if (verdict_stamp_[s] != generation_) {
    const auto k = size_t(L.layer_of(s));
    const Point2D x = L.centres[size_t(L.node_of(s))];
    const double keep = p.margin + p.growth * double(k) * L.tau;
    bool ok = true;
    for (size_t j = 0; j < L.near.size() && ok; ++j) {
      const control::MovingObstacle& o = *L.near[j];
      const Point2D c = L.mover_at[k * L.near.size() + j];
      if (!o.box) {  // a disc well clear of or well within the margin: no square root
        const double dx = x.x - c.x, dy = x.y - c.y, d2 = dx * dx + dy * dy;
        const double within = keep + o.radius + p.robot_radius, w2 = within * within;
        if (d2 > w2 * (1.0 + 1e-12)) continue;
        if (d2 < w2 * (1.0 - 1e-12)) {
          ok = false;
          continue;
        }
      }
      ok = control::shape_gap(o, c, x, p.robot_radius) >= keep;
    }
    verdict_stamp_[s] = generation_;
    verdict_[s] = ok;
    if (!ok) out.constrained = true;
  }
  return verdict_[s] != 0;
}

bool SpaceTimePlanner::passable_move(const Lattice& L, Cell c, int32_t dx, int32_t dy) const {
  // The cells it passes (a lattice wider than a cell) and the node, free of the walls; no
  // corner cut.
  for (int32_t j = 1; j <= L.stride; ++j) {
    if (!grid_->passable({c.x + dx * j, c.y + dy * j})) return false;
  }
  return dx == 0 || dy == 0 || (grid_->passable({c.x + dx, c.y}) && grid_->passable({c.x, c.y + dy}));
}

void SpaceTimePlanner::expand(const Lattice& L, size_t s, const SpaceTimeParams& p, SpaceTimePath& out) {
  const int32_t node = L.node_of(s), k = L.layer_of(s);
  const Cell c = L.cell(node);
  const int32_t nx = node % L.side, ny = node / L.side;
  for (int32_t dy = -1; dy <= 1; ++dy) {
    for (int32_t dx = -1; dx <= 1; ++dx) {
      const bool wait = dx == 0 && dy == 0;
      const int32_t dk = wait ? 1 : (dx != 0 && dy != 0) ? 3 : 2;
      if (nx + dx < 0 || ny + dy < 0 || nx + dx >= L.side || ny + dy >= L.side) continue;
      const int32_t next = node + dy * L.side + dx;
      if (!wait && (!std::isfinite(L.h[size_t(next)]) || !passable_move(L, c, dx, dy))) continue;
      // Free of the movers: the node left until half-way, the node reached from half-way on.
      const size_t sn = L.state(next, k + dk);
      if (!free_at(L, sn, p, out)) continue;
      if (!wait && !free_at(L, L.state(node, k + (dk + 1) / 2), p, out)) continue;
      if (dk == 3 && !free_at(L, L.state(next, k + 2), p, out)) continue;
      const double gn = g_[s] + double(std::min(L.steps, k + dk) - k) * L.tau;
      if (stamp_[sn] == generation_ && g_[sn] <= gn) continue;
      stamp_[sn] = generation_;
      g_[sn] = gn;
      parent_[sn] = int64_t(s);
      open_.emplace_back(gn + L.h[size_t(next)], sn);
      std::push_heap(open_.begin(), open_.end(), std::greater<>());
    }
  }
}

namespace {
template <class T>
T* allocate(size_t n, bool zeroed) {
  void* q = zeroed ? std::calloc(n, sizeof(T)) : std::malloc(n * sizeof(T));
  if (!q) throw std::bad_alloc();
  return static_cast<T*>(q);
}
}  // namespace

void SpaceTimePlanner::prepare(size_t states) {
  if (capacity_ < states) {
    g_.reset(allocate<double>(states, false));
    parent_.reset(allocate<int64_t>(states, false));
    verdict_.reset(allocate<uint8_t>(states, false));
    stamp_.reset(allocate<uint32_t>(states, true));
    verdict_stamp_.reset(allocate<uint32_t>(states, true));
    capacity_ = states;
  }
  if (++generation_ == 0) {  // wrapped
    std::fill(stamp_.get(), stamp_.get() + capacity_, 0u);
    std::fill(verdict_stamp_.get(), verdict_stamp_.get() + capacity_, 0u);
    generation_ = 1;
  }
  open_.clear();
}

SpaceTimePath SpaceTimePlanner::plan(const Grid& planning, Point2D start,
                                     const std::vector<control::MovingObstacle>& movers,
                                     const SpaceTimeParams& p) {
  p.validate();
  if (planning.width() != width_ || planning.height() != height_)
    throw std::invalid_argument("space-time search: the grid is not the size set_goal was given");
  grid_ = &planning;
  SpaceTimePath out;
  if (!grid_->in_bounds(cell_of(start))) return out;
  const Lattice L = lattice(start, movers, p);
  out.step = L.tau;
  prepare(L.layers * L.centres.size());
  const int32_t start_node = L.reach * L.side + L.reach;
  const size_t s0 = L.state(start_node, 0);
  g_[s0] = 0.0;
  stamp_[s0] = generation_;
  parent_[s0] = -1;
  open_.emplace_back(L.h[size_t(start_node)], s0);
  int64_t end = -1;
  while (!open_.empty()) {
    std::pop_heap(open_.begin(), open_.end(), std::greater<>());
    const auto [f, s] = open_.back();
    open_.pop_back();
    const int32_t node = L.node_of(s);
    if (f > g_[s] + L.h[size_t(node)] + 1e-9) continue;  // stale
    if (++out.expanded > p.max_expanded) break;          // given up: !ok
    // The horizon, or the goal: done (the first such state taken is the best, h being exact there).
    if (L.layer_of(s) == L.steps || cost_to_go(L.cell(node)) <= 0.0) {
      if (std::isfinite(f)) end = int64_t(s);  // else walled in: only waiting was left
      out.cost = f;
      break;
    }
    expand(L, s, p, out);
  }
  if (end >= 0) trace_back(L, size_t(end), start, out);
  return out;
}

void SpaceTimePlanner::trace_back(const Lattice& L, size_t end, Point2D start, SpaceTimePath& out) const {
  // One point per time unit, a move's points interpolated; the first is the start itself.
  std::vector<std::pair<int32_t, Point2D>> chain;  // (k, where)
  for (int64_t s = int64_t(end); s >= 0; s = parent_[size_t(s)]) {
    const bool first = parent_[size_t(s)] < 0;
    chain.emplace_back(L.layer_of(size_t(s)), first ? start : L.centres[size_t(L.node_of(size_t(s)))]);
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
}

}  // namespace gridnav::sim
