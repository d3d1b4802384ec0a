#include "jps_search.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace gridnav::plan::detail {
namespace {

// The eight directions in a fixed order (E, NE, N, NW, W, SW, S, SE): the start's successors.
constexpr int kAll[8][2] = {{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}};

// The index of direction (dx, dy) in kAll.
int direction_bit(int dx, int dy) {
  for (int i = 0; i < 8; ++i) {
    if (kAll[i][0] == dx && kAll[i][1] == dy) return i;
  }
  return 0;
}

// The direction of the last leg from p to n: straight, diagonal, or (an elided diagonal's edge,
// a diagonal leg then a straight one) the straight along the longer axis.
void arrival(Cell p, Cell n, int& dx, int& dy) {
  const int ax = std::abs(n.x - p.x), ay = std::abs(n.y - p.y);
  dx = ax >= ay ? sign(n.x - p.x) : 0;
  dy = ay >= ax ? sign(n.y - p.y) : 0;
}

}  // namespace

JpsSearch::JpsSearch(const Grid& grid) : grid_(grid), scanner_(grid), open_(table_) {}

void JpsSearch::begin(Cell source, Cell target, const JpsConfig& config, std::vector<Cell>* record) {
  config_ = config;
  record_ = record;
  source_ = source;
  target_ = target;
  aim_ = target;
  last_ = source;
  beta_ = euclidean(target.x - source.x, target.y - source.y);
  expanded = generated = scanned = deferred_expanded = 0;
  deferred_.clear();
  table_.new_search();
  open_.clear();
  relax(kNoParent, source, 0.0);
}

double JpsSearch::key(Cell c, double g) const {
  const int32_t dx = aim_.x - c.x, dy = aim_.y - c.y;
  const double h = config_.heuristic == BaseHeuristic::Octile ? octile(dx, dy) : euclidean(dx, dy);
  if (config_.weight == WeightForm::None || beta_ == 0.0) return g + h;
  // alpha: Euclidean distance to the goal, beta: from the start to the goal (SPEC 2.2).
  const double ratio = euclidean(target_.x - c.x, target_.y - c.y) / beta_;
  double w = 1.0;
  switch (config_.weight) {
    case WeightForm::OnePlusSine:
      w = 1.0 + config_.weight_scale * std::sin(std::min(ratio, std::numbers::pi / 2));
      break;
    case WeightForm::Sine:
      w = config_.weight_scale * std::sin(std::min(ratio, std::numbers::pi / 2));
      break;
    case WeightForm::Linear:
      w = 1.0 + config_.weight_scale * ratio;
      break;
    case WeightForm::None:
      break;
  }
  return g + w * h;
}

int JpsSearch::successor_directions(Cell n, uint32_t parent, int (&dirs)[8][2], uint8_t& pruned) const {
  int count = 0;
  pruned = 0;
  // Quadrant filter (SPEC 2.3): keep d when d . s >= 0, s the sign vector towards the target.
  const int sx = sign(target_.x - n.x), sy = sign(target_.y - n.y);
  const bool prune = config_.quadrant_pruning;
  auto add = [&](int dx, int dy, bool natural) {
    if (prune && !natural && dx * sx + dy * sy < 0) {
      pruned = uint8_t(pruned | (1u << direction_bit(dx, dy)));
      return;
    }
    dirs[count][0] = dx;
    dirs[count][1] = dy;
    ++count;
  };
  if (parent == kNoParent) {
    for (const auto& d : kAll) add(d[0], d[1], false);
    return count;
  }
  int dx = 0, dy = 0;
  arrival(grid_.cell_of(parent), n, dx, dy);
  if (dx != 0 && dy != 0) {  // diagonal: natural successors only
    add(dx, 0, true);
    add(0, dy, true);
    add(dx, dy, true);
    return count;
  }
  add(dx, dy, true);
  // Straight: a side cell that is free while the side cell one step back is blocked is forced,
  // and so is the diagonal beyond it.
  const int ox = dy, oy = dx;  // one side is (ox, oy), the other (-ox, -oy)
  for (int side = 1; side >= -1; side -= 2) {
    const int sx2 = side * ox, sy2 = side * oy;
    if (forced_side(grid_, n, dx, dy, sx2, sy2)) {
      add(sx2, sy2, false);
      add(sx2 + dx, sy2 + dy, false);
    }
  }
  return count;
}

void JpsSearch::relax(uint32_t from_node, Cell to, double g_new) {
  const auto node = uint32_t(grid_.index(to.x, to.y));
  bool made = false;
  const uint32_t slot = table_.find_or_make(node, made);
  SparseNodeTable::Record& r = table_.at(slot);
  if (!made) {
    if (g_new >= r.g - kCostEpsilon) return;
    if (r.closed && !config_.reopen) return;
  }
  r.g = g_new;
  r.parent = from_node;
  r.closed = false;
  open_.push({key(to, g_new), g_new, node, slot});
  ++generated;
}

void JpsSearch::jump_from(Cell n, uint32_t node, uint32_t parent, double g0, const int (&dirs)[8][2],
                          int count) {
  // Turn penalty: a successor whose direction differs from the one n was reached by.
  int in_dx = 0, in_dy = 0;
  if (parent != kNoParent && config_.turn_penalty > 0.0) arrival(grid_.cell_of(parent), n, in_dx, in_dy);
  for (int i = 0; i < count; ++i) {
    const int dx = dirs[i][0], dy = dirs[i][1];
    if (config_.elide_diagonal && dx != 0 && dy != 0) {
      jump_diagonal_elided(n, node, g0, dx, dy);
      continue;
    }
    Cell j;
    if (!jump(n, dx, dy, j)) continue;
    const int32_t steps = std::max(std::abs(j.x - n.x), std::abs(j.y - n.y));
    double g = g0 + (dx != 0 && dy != 0 ? kSqrt2 * steps : double(steps));
    if ((in_dx != 0 || in_dy != 0) && (dx != in_dx || dy != in_dy)) g += config_.turn_penalty;
    relax(node, j, g);
  }
}

void JpsSearch::jump_diagonal_elided(Cell n, uint32_t node, double g0, int dx, int dy) {
  Cell c = n, d;
  while (jump(c, dx, dy, d)) {  // d: the next diagonal cell whose straight jumps find a jump point
    const double g = g0 + kSqrt2 * std::abs(d.x - n.x);
    if (d == target_) {
      relax(node, d, g);
      return;
    }
    for (const auto& [sx, sy] : {std::pair{dx, 0}, std::pair{0, dy}}) {
      Cell j;
      if (jump(d, sx, sy, j)) relax(node, j, g + std::max(std::abs(j.x - d.x), std::abs(j.y - d.y)));
    }
    c = d;
  }
}

bool JpsSearch::resume_deferred() {
  // The goal-ward search ran dry: from here on nothing is pruned, and every direction pruned so
  // far is jumped now, each from its node at its cost now (it may have been reopened).
  config_.quadrant_pruning = false;
  for (const Deferred& d : deferred_) {
    const SparseNodeTable::Record& r = table_.at(table_.find(d.node));
    int dirs[8][2];
    int count = 0;
    for (int i = 0; i < 8; ++i) {
      if (!(d.directions & (1u << i))) continue;
      dirs[count][0] = kAll[i][0];
      dirs[count][1] = kAll[i][1];
      ++count;
    }
    ++deferred_expanded;
    jump_from(grid_.cell_of(d.node), d.node, r.parent, r.g, dirs, count);
  }
  deferred_.clear();
  return !open_.empty();
}

JpsSearch::Step JpsSearch::step() {
  while (!open_.empty() || (config_.defer_pruned && !deferred_.empty() && resume_deferred())) {
    const auto e = open_.pop();
    SparseNodeTable::Record& r = table_.at(e.slot);
    if (r.closed || e.g > r.g) continue;  // cannot happen with decrease-key; kept as a guard
    r.closed = true;
    ++expanded;
    const Cell n = grid_.cell_of(e.node);
    last_ = n;
    if (record_ != nullptr) record_->push_back(n);
    if (n == target_) return Step::ReachedTarget;

    const uint32_t parent = r.parent;  // r may move when relax() grows the table
    int dirs[8][2];
    uint8_t pruned = 0;
    const int count = successor_directions(n, parent, dirs, pruned);
    if (pruned != 0 && config_.defer_pruned) deferred_.push_back({e.node, pruned});
    jump_from(n, e.node, parent, e.g, dirs, count);
    return Step::Expanded;
  }
  return Step::Exhausted;
}

std::vector<Cell> JpsSearch::chain(Cell c) const {
  std::vector<Cell> out;
  for (auto node = uint32_t(grid_.index(c.x, c.y)); node != kNoParent;
       node = table_.at(table_.find(node)).parent) {
    out.push_back(grid_.cell_of(node));
  }
  std::reverse(out.begin(), out.end());
  // An elided diagonal's edge turns where its diagonal leg ends: the corner goes in between.
  std::vector<Cell> with_corners;
  for (size_t i = 0; i < out.size(); ++i) {
    if (i > 0) {
      const Cell a = out[i - 1], b = out[i];
      const int ax = std::abs(b.x - a.x), ay = std::abs(b.y - a.y), k = std::min(ax, ay);
      if (k > 0 && ax != ay) with_corners.push_back({a.x + k * sign(b.x - a.x), a.y + k * sign(b.y - a.y)});
    }
    with_corners.push_back(out[i]);
  }
  return with_corners;
}

/// Runs one search to its end and, on success, fills the path. Statistics add up over calls.
PlanStatus run_search(JpsSearch& search, const PlanQuery& query, const JpsConfig& config,
                      const Deadline& deadline, PlanResult& result) {
  search.begin(query.start, query.goal, config, query.record_expanded ? &result.expanded_cells : nullptr);
  PlanStatus status = PlanStatus::NoPath;
  for (int64_t steps = 1;; ++steps) {
    const JpsSearch::Step s = search.step();
    if (s == JpsSearch::Step::ReachedTarget) {
      result.waypoints = search.chain(query.goal);
      complete_path(result);
      status = PlanStatus::Ok;
      break;
    }
    if (s == JpsSearch::Step::Exhausted) break;
    if (steps % Deadline::kPollEvery == 0) {
      status = deadline.poll();
      if (status != PlanStatus::Ok) break;
      status = PlanStatus::NoPath;
    }
  }
  result.stats.expanded += search.expanded + search.deferred_expanded;
  result.stats.generated += search.generated;
  result.stats.scanned += search.scanned;
  return status;
}

}  // namespace gridnav::plan::detail
