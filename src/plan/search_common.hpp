#pragma once
// Working memory and helpers shared by the planners (internal header).
#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "gridnav/plan/planner.hpp"

namespace gridnav::plan::detail {

inline constexpr double kSqrt2 = 1.4142135623730951;
/// -1, 0 or +1: the direction of one step towards v.
inline constexpr int sign(int v) { return (v > 0) - (v < 0); }
inline constexpr uint32_t kNoParent = UINT32_MAX;
/// Costs are sums of 1 and sqrt(2); equal-cost routes can differ in the last bits by the order
/// of additions. A route counts as cheaper only by more than this, far below the least real
/// difference |a + b sqrt 2| of paths on the largest grids (about 1e-5).
inline constexpr double kCostEpsilon = 1e-9;

/// Per-cell search records indexed by the grid's padded index (A*, Dijkstra). A search stamp makes clearing
/// O(1) between queries: a record whose stamp is not this search's is "never seen".
class NodeTable {
 public:
  struct Record {
    double g;
    uint32_t parent;
    uint32_t stamp;  // (search << 1) | closed
    uint32_t heap;   // position in the OpenList, when the node is in it (beside g: one cache line)
  };

  void resize(size_t n) {
    records_.assign(n, Record{0.0, kNoParent, 0, 0});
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
    Record& r = records_[n];  // keeps r.heap: the node may be in the open list
    r.g = g;
    r.parent = parent;
    r.stamp = search_ << 1;
  }
  void close(uint32_t n) { records_[n].stamp = (search_ << 1) | 1u; }
  double g(uint32_t n) const { return records_[n].g; }
  uint32_t parent(uint32_t n) const { return records_[n].parent; }
  uint32_t& heap_slot(uint32_t n) { return records_[n].heap; }
  uint32_t heap_slot(uint32_t n) const { return records_[n].heap; }

 private:
  std::vector<Record> records_;
  uint32_t search_ = 0;
};

/// Search records for the few nodes a jump point search touches (hundreds, of a million
/// cells), in an open-addressing hash table that stays in the fast caches where a per-cell array
/// would miss on every access. Records are addressed by a dense slot number.
class SparseNodeTable {
 public:
  static constexpr uint32_t kNone = UINT32_MAX;
  struct Record {
    double g;
    uint32_t node;
    uint32_t parent;  // the parent's node index, or kNoParent
    uint32_t heap;    // position in the OpenList, when the record is in it
    bool closed;
  };

  SparseNodeTable() { rehash(1024); }
  void new_search() {
    records_.clear();
    if (++search_ == 0) {  // wrap: clear once every 2^32 searches
      for (auto& b : buckets_) b.stamp = 0;
      search_ = 1;
    }
  }
  /// The slot of `node`, or kNone.
  uint32_t find(uint32_t node) const {
    for (uint32_t h = hash(node);; h = (h + 1) & mask_) {
      const Bucket& b = buckets_[h];
      if (b.stamp != search_) return kNone;
      if (b.node == node) return b.slot;
    }
  }
  /// The slot of `node`, made (g = +inf, open, no parent) when new; `made` tells which.
  uint32_t find_or_make(uint32_t node, bool& made) {
    if (2 * (records_.size() + 1) > buckets_.size()) rehash(2 * buckets_.size());
    for (uint32_t h = hash(node);; h = (h + 1) & mask_) {
      Bucket& b = buckets_[h];
      if (b.stamp != search_) {
        b = Bucket{search_, node, uint32_t(records_.size())};
        records_.push_back(Record{INFINITY, node, kNoParent, 0, false});
        made = true;
        return b.slot;
      }
      if (b.node == node) {
        made = false;
        return b.slot;
      }
    }
  }
  Record& at(uint32_t slot) { return records_[slot]; }
  const Record& at(uint32_t slot) const { return records_[slot]; }
  uint32_t& heap_slot(uint32_t slot) { return records_[slot].heap; }
  uint32_t heap_slot(uint32_t slot) const { return records_[slot].heap; }

 private:
  struct Bucket {
    uint32_t stamp;
    uint32_t node;
    uint32_t slot;
  };
  uint32_t hash(uint32_t node) const { return (node * 0x9E3779B1u) >> shift_ & mask_; }
  void rehash(size_t size) {
    buckets_.assign(size, Bucket{0, 0, 0});
    mask_ = uint32_t(size - 1);
    shift_ = 0;
    while ((size_t(1) << (32 - shift_)) > size) ++shift_;  // use the top bits of the product
    if (search_ == 0) search_ = 1;
    for (uint32_t slot = 0; slot < records_.size(); ++slot) {
      uint32_t h = hash(records_[slot].node);
      while (buckets_[h].stamp == search_) h = (h + 1) & mask_;
      buckets_[h] = Bucket{search_, records_[slot].node, slot};
    }
  }
  std::vector<Bucket> buckets_;
  std::vector<Record> records_;
  uint32_t mask_ = 0;
  uint32_t shift_ = 0;
  uint32_t search_ = 1;
};

/// Binary min-heap on (f, -g, node) with decrease-key: equal f prefers the larger g, then the
/// smaller cell index, so every search is deterministic. An entry names its record by `slot`
/// (for the dense NodeTable, the node itself), where the table keeps its heap position; a
/// record is in the heap at most once, so a search never pops stale duplicates (A* on game maps
/// re-reaches half its nodes more cheaply).
template <class Table>
class OpenList {
 public:
  struct Entry {
    double f;
    double g;
    uint32_t node;
    uint32_t slot;
  };
  explicit OpenList(Table& table) : table_(table) {}
  void clear() { heap_.clear(); }
  bool empty() const { return heap_.empty(); }
  size_t size() const { return heap_.size(); }
  bool contains(uint32_t slot) const {
    const uint32_t p = table_.heap_slot(slot);
    return p < heap_.size() && heap_[p].slot == slot;
  }
  /// Inserts the entry, or lowers its key when its slot is already in the heap.
  void push(const Entry& e) {
    size_t i = 0;
    if (contains(e.slot)) {
      i = table_.heap_slot(e.slot);  // decrease-key: the new key is never worse, so sift up
    } else {
      i = heap_.size();
      heap_.push_back(e);
    }
    while (i > 0) {
      const size_t parent = (i - 1) / 2;
      if (!before(e, heap_[parent])) break;
      place(i, heap_[parent]);
      i = parent;
    }
    place(i, e);
  }
  Entry pop() {
    const Entry top = heap_.front();
    const Entry last = heap_.back();
    heap_.pop_back();
    const size_t n = heap_.size();
    if (n == 0) return top;
    size_t i = 0;
    for (;;) {
      size_t child = 2 * i + 1;
      if (child >= n) break;
      if (child + 1 < n && before(heap_[child + 1], heap_[child])) ++child;
      if (!before(heap_[child], last)) break;
      place(i, heap_[child]);
      i = child;
    }
    place(i, last);
    return top;
  }

 private:
  static bool before(const Entry& a, const Entry& b) {
    if (a.f != b.f) return a.f < b.f;
    if (a.g != b.g) return a.g > b.g;
    return a.node < b.node;
  }
  void place(size_t i, const Entry& e) {
    heap_[i] = e;
    table_.heap_slot(e.slot) = uint32_t(i);
  }
  Table& table_;
  std::vector<Entry> heap_;
};

inline double octile(int32_t dx, int32_t dy) {
  const int32_t ax = dx < 0 ? -dx : dx;
  const int32_t ay = dy < 0 ? -dy : dy;
  return ax > ay ? double(ax - ay) + kSqrt2 * ay : double(ay - ax) + kSqrt2 * ax;
}
inline double euclidean(int32_t dx, int32_t dy) { return std::sqrt(double(dx) * dx + double(dy) * dy); }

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

/// What every planner's plan() does around its search: check the endpoints, run
/// `search(result) -> PlanStatus` when they pass, and time the whole.
template <class Search>
PlanResult timed_plan(const Grid& grid, const PlanQuery& query, Search&& search) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult result;
  result.status = check_endpoints(grid, query);
  if (result.status == PlanStatus::Ok) result.status = search(result);
  result.stats.search_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

/// What a preprocessed planner (jps-plus, jps2-plus, subgoal) built for its grid: a `Built` made
/// from the grid (with revision() and bytes()), made on the first query that asks for it and
/// again on the first after the grid changed (Grid::revision()), the old one freed first.
template <class Built>
class Preprocessed {
 public:
  explicit Preprocessed(const Grid& grid) : grid_(grid) {}
  bool current() const { return built_ && built_->revision() == grid_.revision(); }
  const Built* get() const { return built_ ? &*built_ : nullptr; }
  Preprocessing info() const {
    Preprocessing p = info_;
    p.bytes = built_ ? built_->bytes() : 0;
    p.current = current();
    return p;
  }
  /// timed_plan with the build (when `build` and out of date) before `search(result)`: its time
  /// goes to stats.preprocess_us, not search_us, and its memory to preprocess_bytes.
  template <class Search>
  PlanResult plan(const PlanQuery& query, bool build, Search&& search) {
    double built_us = 0.0;
    PlanResult r = timed_plan(grid_, query, [&](PlanResult& result) {
      if (build) built_us = refresh();
      return search(result);
    });
    r.stats.preprocess_us = built_us;
    r.stats.preprocess_bytes = built_ ? built_->bytes() : 0;
    r.stats.search_us -= built_us;
    return r;
  }

 private:
  // [us] the build's time when it was out of date, 0 when it was current.
  double refresh() {
    if (current()) return 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    built_.reset();
    built_.emplace(grid_);
    info_.last_us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    ++info_.builds;
    return info_.last_us;
  }

  const Grid& grid_;
  std::optional<Built> built_;
  Preprocessing info_;
};

/// Fills result.cells (every cell between consecutive waypoints), stats.length and stats.turns
/// from result.waypoints; waypoints must be joined by straight or 45-degree lines.
void complete_path(PlanResult& result);

/// Removes waypoints where the direction does not change (keeps start and goal).
std::vector<Cell> turning_points(const std::vector<Cell>& cells);

}  // namespace gridnav::plan::detail
