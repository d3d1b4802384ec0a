#include "gridnav/core/clearance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gridnav {

ClearanceMap::ClearanceMap(const Grid& grid, double resolution, Point2D origin, bool border_is_obstacle)
    : grid_(grid),
      field_(grid, border_is_obstacle),
      resolution_(resolution),
      origin_(origin),
      border_(border_is_obstacle) {
  if (!std::isfinite(resolution) || resolution <= 0.0) {
    throw std::invalid_argument("ClearanceMap: resolution must be > 0 [m/cell], got " +
                                std::to_string(resolution));
  }
}

std::vector<Cell> ClearanceMap::add_obstacles(const std::vector<Cell>& added) {
  std::vector<Cell> inside;
  inside.reserve(added.size());
  for (const Cell& c : added) {
    if (!grid_.in_bounds(c)) continue;
    grid_.set_blocked(c, true);
    inside.push_back(c);
  }
  return field_.add_obstacles(grid_, inside);
}

Cell ClearanceMap::cell_at(Point2D p) const { return gridnav::cell_at(p, origin_, resolution_); }

void ClearanceMap::bounds(Point2D p, double& lower, double& upper) const {
  // Lattice coordinates: cell centres at integers.
  const double ux = (p.x - origin_.x) / resolution_ - 0.5;
  const double uy = (p.y - origin_.y) / resolution_ - 0.5;
  const double inside_x = (p.x - origin_.x) / resolution_, inside_y = (p.y - origin_.y) / resolution_;
  if (!(inside_x >= 0.0 && inside_y >= 0.0 && inside_x <= grid_.width() && inside_y <= grid_.height()) ||
      !field_.has_obstacle()) {
    lower = upper = field_.has_obstacle() ? 0.0 : kNoCap;
    return;
  }
  const auto x0 = int32_t(std::floor(ux)), y0 = int32_t(std::floor(uy));
  lower = 0.0;
  upper = kNoCap;
  for (int32_t dy = 0; dy <= 1; ++dy) {
    for (int32_t dx = 0; dx <= 1; ++dx) {
      const int32_t cx = std::clamp(x0 + dx, 0, grid_.width() - 1);
      const int32_t cy = std::clamp(y0 + dy, 0, grid_.height() - 1);
      const double to_centre = std::sqrt((ux - cx) * (ux - cx) + (uy - cy) * (uy - cy));
      lower = std::max(lower, std::sqrt(double(field_.squared(cx, cy))) - to_centre);  // Lipschitz
      const Cell s = field_.nearest(cx, cy);
      upper = std::min(upper, std::sqrt((ux - s.x) * (ux - s.x) + (uy - s.y) * (uy - s.y)));
    }
  }
  lower *= resolution_;
  upper *= resolution_;
}

double ClearanceMap::estimate(Point2D p) const {
  const double fx = (p.x - origin_.x) / resolution_, fy = (p.y - origin_.y) / resolution_;
  if (!(fx >= 0.0 && fy >= 0.0 && fx <= grid_.width() && fy <= grid_.height())) return 0.0;
  if (!field_.has_obstacle()) return kNoCap;
  const double ux = fx - 0.5, uy = fy - 0.5;
  const auto x0 = int32_t(std::floor(ux)), y0 = int32_t(std::floor(uy));
  // The 4 x 4 cells around p (the 2 x 2 surrounding centres and their neighbours).
  const int32_t xa = std::max(x0 - 1, 0), xb = std::min(x0 + 2, grid_.width() - 1);
  const int32_t ya = std::max(y0 - 1, 0), yb = std::min(y0 + 2, grid_.height() - 1);
  double best = 1e300;
  for (int32_t y = ya; y <= yb; ++y) {
    for (int32_t x = xa; x <= xb; ++x) {
      const Cell s = field_.nearest(x, y);
      const double dx = ux - s.x, dy = uy - s.y;
      best = std::min(best, dx * dx + dy * dy);
    }
  }
  return std::sqrt(best) * resolution_;
}

double ClearanceMap::clearance(Point2D p, double cap) const {
  double lower = 0.0, upper = 0.0;
  bounds(p, lower, upper);
  if (lower >= cap) return lower;
  if (upper - lower <= 1e-12) return upper;
  // The nearest obstacle lies within `upper` of p: look at every cell that close.
  const double ux = (p.x - origin_.x) / resolution_ - 0.5;
  const double uy = (p.y - origin_.y) / resolution_ - 0.5;
  const double r = upper / resolution_;
  double best2 = r * r;
  const int32_t lo = border_ ? -1 : 0;
  const int32_t xa = std::max(lo, int32_t(std::floor(ux - r)));
  const int32_t xb = std::min(grid_.width() - 1 - lo, int32_t(std::ceil(ux + r)));
  const int32_t ya = std::max(lo, int32_t(std::floor(uy - r)));
  const int32_t yb = std::min(grid_.height() - 1 - lo, int32_t(std::ceil(uy + r)));
  for (int32_t y = ya; y <= yb; ++y) {
    const double ddy = (uy - y) * (uy - y);
    if (ddy >= best2) continue;
    for (int32_t x = xa; x <= xb; ++x) {
      if (!grid_.blocked(x, y)) continue;
      best2 = std::min(best2, (ux - x) * (ux - x) + ddy);
    }
  }
  return std::sqrt(best2) * resolution_;
}

double ClearanceMap::segment_clearance(Point2D a, Point2D b, double cap) const {
  if (!field_.has_obstacle()) return cap;
  const double w = grid_.width() * resolution_, h = grid_.height() * resolution_;
  auto outside = [&](Point2D p) {
    return !(p.x - origin_.x >= 0.0 && p.y - origin_.y >= 0.0 && p.x - origin_.x <= w &&
             p.y - origin_.y <= h);
  };
  if (outside(a) || outside(b)) return 0.0;
  // Lattice coordinates (cell centres at integers).
  const double ax = (a.x - origin_.x) / resolution_ - 0.5, ay = (a.y - origin_.y) / resolution_ - 0.5;
  const double bx = (b.x - origin_.x) / resolution_ - 0.5, by = (b.y - origin_.y) / resolution_ - 0.5;
  const double r = cap / resolution_;
  const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
  const int32_t lo = border_ ? -1 : 0;
  const int32_t xa = std::max(lo, int32_t(std::floor(std::min(ax, bx) - r)));
  const int32_t xb = std::min(grid_.width() - 1 - lo, int32_t(std::ceil(std::max(ax, bx) + r)));
  const int32_t ya = std::max(lo, int32_t(std::floor(std::min(ay, by) - r)));
  const int32_t yb = std::min(grid_.height() - 1 - lo, int32_t(std::ceil(std::max(ay, by) + r)));
  double best2 = r * r;
  for (int32_t y = ya; y <= yb; ++y) {
    for (int32_t x = xa; x <= xb; ++x) {
      if (!grid_.blocked(x, y)) continue;
      double t = len2 > 0.0 ? ((x - ax) * dx + (y - ay) * dy) / len2 : 0.0;
      t = std::clamp(t, 0.0, 1.0);
      const double ex = ax + t * dx - x, ey = ay + t * dy - y;
      best2 = std::min(best2, ex * ex + ey * ey);
    }
  }
  return std::min(cap, std::sqrt(best2) * resolution_);
}

ClearanceEstimator::ClearanceEstimator(const ClearanceMap& map)
    : ox_(map.origin_.x),
      oy_(map.origin_.y),
      res_(map.resolution_),
      inv_res_(1.0 / map.resolution_),
      w_(map.grid_.width()),
      h_(map.grid_.height()),
      empty_(!map.field_.has_obstacle()) {
  const size_t rows = size_t(h_) + 1;
  offset_.assign(rows * stride(), 0);
  capacity_.assign(rows, 0);
  if (empty_) return;
  for (int32_t y0 = -1; y0 < h_; ++y0) {
    build_row(map, y0, false);
    place_row(y0, true);
  }
  // Room for the rows that outgrow their regions: fresh memory is dear (a page fault a page), so
  // it is taken once here, not when a reveal has to move a row.
  sites_.reserve(sites_.size() + sites_.size() / 2 + 16);
}

bool ClearanceEstimator::operator==(const ClearanceEstimator& o) const {
  if (ox_ != o.ox_ || oy_ != o.oy_ || res_ != o.res_ || w_ != o.w_ || h_ != o.h_ || empty_ != o.empty_)
    return false;
  if (offset_.empty() || o.offset_.empty()) return offset_.empty() == o.offset_.empty();
  for (size_t r = 0; r < size_t(h_) + 1; ++r) {
    for (size_t k = 0; k + 1 < stride(); ++k) {
      const size_t b = r * stride() + k;
      const uint32_t n = offset_[b + 1] - offset_[b];
      if (n != o.offset_[b + 1] - o.offset_[b] ||
          !std::equal(sites_.begin() + offset_[b], sites_.begin() + offset_[b] + n,
                      o.sites_.begin() + o.offset_[b]))
        return false;
    }
  }
  return true;
}

void ClearanceEstimator::mark_redo(Cell c, std::vector<int32_t>& rows) {
  // The bases (x0, y0) whose 4 x 4 cells (x0 - 1 .. x0 + 2) hold c.
  const size_t bw = size_t(w_) + 1;
  for (int32_t y0 = std::max(c.y - 2, -1); y0 <= std::min(c.y + 1, h_ - 1); ++y0) {
    if (!row_marked_[size_t(y0 + 1)]) {
      row_marked_[size_t(y0 + 1)] = 1;
      rows.push_back(y0);
    }
    for (int32_t x0 = std::max(c.x - 2, -1); x0 <= std::min(c.x + 1, w_ - 1); ++x0) {
      redo_[size_t(y0 + 1) * bw + size_t(x0 + 1)] = 1;
    }
  }
}

void ClearanceEstimator::update(const ClearanceMap& map, const std::vector<Cell>& changed) {
  const bool same = !empty_ && map.field_.has_obstacle() && w_ == map.grid_.width() &&
                    h_ == map.grid_.height() && ox_ == map.origin_.x && oy_ == map.origin_.y &&
                    res_ == map.resolution_;
  if (!same) {
    *this = ClearanceEstimator(map);
    return;
  }
  if (changed.empty()) return;
  redo_.resize((size_t(w_) + 1) * (size_t(h_) + 1), 0);
  row_marked_.resize(size_t(h_) + 1, 0);
  std::vector<int32_t> rows;
  for (const Cell& c : changed) {
    if (c.x >= 0 && c.y >= 0 && c.x < w_ && c.y < h_) mark_redo(c, rows);
  }
  for (const int32_t y0 : rows) {
    build_row(map, y0, true);
    place_row(y0, false);
    row_marked_[size_t(y0 + 1)] = 0;
  }
}

void ClearanceEstimator::build_row(const ClearanceMap& map, int32_t y0, bool redo) {
  // As ClearanceMap::estimate: the 4 x 4 cells around base (x0, y0), clamped to the map. First
  // each column's distinct nearest obstacles over the row's 4 cell rows (read once, not once for
  // each of the 4 bases that see them; with `redo` only the columns the marked bases see), then
  // each base's union of its 4 columns' (the same set as over its 16 cells; the order does not
  // change the minimum).
  const size_t bw = size_t(w_) + 1, row = size_t(y0 + 1) * bw, first = size_t(y0 + 1) * stride();
  int32_t lo = 0, hi = w_ - 1;  // the columns to read
  if (redo) {                   // base k = x0 + 1 sees the columns k - 2 .. k + 1
    size_t first_mark = 0, past_mark = bw;
    while (first_mark < bw && redo_[row + first_mark] == 0) ++first_mark;
    while (past_mark > first_mark && redo_[row + past_mark - 1] == 0) --past_mark;
    lo = std::max(0, int32_t(first_mark) - 2);
    hi = std::min(w_ - 1, int32_t(past_mark));
  }
  const int32_t ya = std::max(y0 - 1, 0), yb = std::min(y0 + 2, h_ - 1);
  column_.resize(size_t(w_));
  count_.resize(size_t(w_));
  for (int32_t x = lo; x <= hi; ++x) {
    std::array<Cell, 4>& c = column_[size_t(x)];
    uint8_t n = 0;
    for (int32_t y = ya; y <= yb; ++y) {
      const Cell s = map.field_.nearest(x, y);
      if (std::find(c.begin(), c.begin() + n, s) == c.begin() + n) c[n++] = s;
    }
    count_[size_t(x)] = n;
  }
  row_sites_.clear();
  row_offset_.assign(1, 0);
  for (int32_t x0 = -1; x0 < w_; ++x0) {
    const size_t k = size_t(x0 + 1);
    if (redo && redo_[row + k] == 0) {  // as it was
      row_sites_.insert(row_sites_.end(), sites_.begin() + offset_[first + k],
                        sites_.begin() + offset_[first + k + 1]);
    } else {
      local_.clear();
      for (int32_t x = std::max(x0 - 1, 0); x <= std::min(x0 + 2, w_ - 1); ++x) {
        for (uint8_t j = 0; j < count_[size_t(x)]; ++j) {
          const Cell s = column_[size_t(x)][j];
          if (std::find(local_.begin(), local_.end(), s) == local_.end()) local_.push_back(s);
        }
      }
      row_sites_.insert(row_sites_.end(), local_.begin(), local_.end());
      if (redo) redo_[row + k] = 0;
    }
    row_offset_.push_back(uint32_t(row_sites_.size()));
  }
}

void ClearanceEstimator::place_row(int32_t y0, bool fresh) {
  const size_t r = size_t(y0 + 1), first = r * stride(), n = row_sites_.size();
  uint32_t begin = offset_[first];
  if (fresh || n > capacity_[r] - begin) {  // a new region at the end, with room to grow
    const size_t room = fresh ? n : n + n / 8 + 4;
    if (!fresh && sites_.size() + room > sites_.capacity() && held_ + room <= sites_.capacity()) {
      compact();  // the regions left behind give the room, in place
    }
    if (!fresh) held_ -= capacity_[r] - offset_[first];
    begin = uint32_t(sites_.size());
    sites_.resize(sites_.size() + room);
    capacity_[r] = uint32_t(sites_.size());
    held_ += room;
  }
  std::copy(row_sites_.begin(), row_sites_.end(), sites_.begin() + begin);
  for (size_t k = 0; k < row_offset_.size(); ++k) offset_[first + k] = begin + row_offset_[k];
}

void ClearanceEstimator::compact() {
  // The rows' regions in the order they lie in, each moved down to the end of the one before
  // (never up, so a region can be moved over its own old place); the room a region has is kept.
  const size_t rows = size_t(h_) + 1;
  std::vector<uint32_t> order(rows);
  for (size_t r = 0; r < rows; ++r) order[r] = uint32_t(r);
  std::sort(order.begin(), order.end(),
            [&](uint32_t a, uint32_t b) { return offset_[a * stride()] < offset_[b * stride()]; });
  uint32_t end = 0;
  for (const uint32_t r : order) {
    const size_t first = r * stride();
    const uint32_t begin = offset_[first], room = capacity_[r] - begin;
    const uint32_t used = offset_[first + stride() - 1] - begin;
    std::copy(sites_.begin() + begin, sites_.begin() + begin + used, sites_.begin() + end);
    for (size_t k = 0; k < stride(); ++k) offset_[first + k] = offset_[first + k] - begin + end;
    capacity_[r] = end + room;
    end += room;
  }
  sites_.resize(end);
  held_ = end;
}

}  // namespace gridnav
