#pragma once
// Working memory and helpers shared by the planners (internal header).
#include <chrono>
#include <cmath>
#include <cstdint>
#include <vector>

#include "gridnav/plan/planner.hpp"

namespace gridnav::plan::detail {

inline constexpr double kSqrt2 = 1.4142135623730951;
inline constexpr uint32_t kNoParent = UINT32_MAX;
/// Costs are sums of 1 and sqrt(2); equal-cost routes can differ in the last bits by the order
/// of additions. A route counts as cheaper only by more than this, far below the least real
/// difference |a + b sqrt 2| of paths on the largest grids (about 1e-5).
inline constexpr double kCostEpsilon = 1e-9;

/// Per-cell search records indexed by the grid's padded index. A search stamp makes clearing
/// O(1) between queries: a record whose stamp is not this search's is "never seen".
class NodeTable {
 public:
  struct Record {
    double g;
    uint32_t parent;
    uint32_t stamp;  // (search << 1) | closed
  };

  void resize(size_t n) {
    records_.assign(n, Record{0.0, kNoParent, 0});
    search_ = 0;
  }
  void new_search() {
    if (++search_ >= (UINT32_MAX >> 1)) {  // wrap: clear once every 2^31 searches
      for (auto& r : records_) r.stamp = 0;
      search_ = 1;
    }
  }
  bool seen(uint32_t n) const { return (records_[n].stamp >> 1) == search_; }
  bool closed(uint32_t n) const { return records_[n].stamp == ((search_ << 1) | 1u); }
  void open(uint32_t n, double g, uint32_t parent) {
    records_[n] = Record{g, parent, search_ << 1};
  }
  void close(uint32_t n) { records_[n].stamp = (search_ << 1) | 1u; }
  double g(uint32_t n) const { return records_[n].g; }
  uint32_t parent(uint32_t n) const { return records_[n].parent; }

 private:
  std::vector<Record> records_;
  uint32_t search_ = 0;
};

/// Binary min-heap on (f, -g, node) with decrease-key: equal f prefers the larger g, then the
/// smaller index, so every search is deterministic. A node is in the heap at most once, so a
/// search never pops stale duplicates (A* on game maps re-reaches half its nodes more cheaply).
class OpenList {
 public:
  struct Entry {
    double f;
    double g;
    uint32_t node;
  };
  /// `nodes`: the number of node indices (the grid's padded size).
  void resize(size_t nodes) { pos_.assign(nodes, 0); }
  void clear() { heap_.clear(); }
  bool empty() const { return heap_.empty(); }
  size_t size() const { return heap_.size(); }
  bool contains(uint32_t node) const {
    const uint32_t p = pos_[node];
    return p < heap_.size() && heap_[p].node == node;
  }
  /// Inserts the node, or lowers its key when it is already in the heap.
  void push(Entry e);
  Entry pop();

 private:
  static bool before(const Entry& a, const Entry& b) {
    if (a.f != b.f) return a.f < b.f;
    if (a.g != b.g) return a.g > b.g;
    return a.node < b.node;
  }
  void place(size_t i, const Entry& e) {
    heap_[i] = e;
    pos_[e.node] = uint32_t(i);
  }
  std::vector<Entry> heap_;
  std::vector<uint32_t> pos_;
};

inline double octile(int32_t dx, int32_t dy) {
  const int32_t ax = dx < 0 ? -dx : dx;
  const int32_t ay = dy < 0 ? -dy : dy;
  return ax > ay ? double(ax - ay) + kSqrt2 * ay : double(ay - ax) + kSqrt2 * ax;
}
inline double euclidean(int32_t dx, int32_t dy) {
  return std::sqrt(double(dx) * dx + double(dy) * dy);
}

/// Checks the query's endpoints; Ok means the search may run.
PlanStatus check_endpoints(const Grid& grid, const PlanQuery& query);

/// Time budget and cancel check, polled every kPollEvery expansions.
class Deadline {
 public:
  static constexpr int64_t kPollEvery = 128;
  explicit Deadline(const PlanQuery& query);
  /// Ok to go on, or Timeout / Cancelled.
  PlanStatus poll() const;

 private:
  const PlanQuery& query_;
  std::chrono::steady_clock::time_point end_;
  bool timed_;
};

/// Fills result.cells (every cell between consecutive waypoints), stats.length and stats.turns
/// from result.waypoints; waypoints must be joined by straight or 45-degree lines.
void complete_path(PlanResult& result);

/// Removes waypoints where the direction does not change (keeps start and goal).
std::vector<Cell> turning_points(const std::vector<Cell>& cells);

}  // namespace gridnav::plan::detail
