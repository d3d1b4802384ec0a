#include "gridnav/core/distance_field.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace gridnav {
namespace {

constexpr int64_t kFar = int64_t(1) << 60;

// One-dimensional squared distance transform of f (lower envelope of parabolas), written to d,
// with the index of the minimising parabola in arg. v and z are scratch buffers of size n, n + 1.
void edt_1d(const int64_t* f, int64_t* d, int32_t* arg, int32_t n, std::vector<int32_t>& v,
            std::vector<double>& z) {
  int32_t k = -1;
  for (int32_t q = 0; q < n; ++q) {
    if (f[q] >= kFar) continue;
    double s = 0.0;
    while (k >= 0) {
      const int32_t p = v[size_t(k)];
      s = (double(f[q] + int64_t(q) * q) - double(f[p] + int64_t(p) * p)) / (2.0 * (q - p));
      if (s > z[size_t(k)]) break;
      --k;
    }
    ++k;
    v[size_t(k)] = q;
    z[size_t(k)] = k == 0 ? -1e300 : s;
    z[size_t(k) + 1] = 1e300;
  }
  if (k < 0) {
    for (int32_t q = 0; q < n; ++q) {
      d[q] = kFar;
      arg[q] = -1;
    }
    return;
  }
  int32_t j = 0;
  for (int32_t q = 0; q < n; ++q) {
    while (z[size_t(j) + 1] < q) ++j;
    const int64_t p = v[size_t(j)];
    d[q] = (q - p) * (q - p) + f[p];
    arg[q] = int32_t(p);
  }
}

// [ours, after Meijster, Roerdink and Hesselink 2000] The exact squared distance transform in two
// separable phases of integers only, for inflate(), which needs no root and no nearest cell.
// Phase 1: each cell's distance [cells] to the nearest blocked cell of its column (with `border`,
// the rows just outside count), `none` where the column has none; two sweeps row by row.
std::vector<int32_t> column_distances(const Grid& grid, bool border, int32_t none) {
  const int32_t w = grid.width(), h = grid.height();
  const uint8_t* cells = grid.bytes();
  const int32_t edge = border ? 1 : none;  // the first or last row's distance without a blocked cell
  std::vector<int32_t> g(size_t(w) * size_t(h));
  for (int32_t y = 0; y < h; ++y) {
    int32_t* row = g.data() + size_t(y) * size_t(w);
    const uint8_t* blocked = cells + grid.index(0, y);
    for (int32_t x = 0; x < w; ++x) row[x] = blocked[x] ? 0 : y > 0 ? std::min(none, row[x - w] + 1) : edge;
  }
  for (int32_t y = h - 1; y >= 0; --y) {
    int32_t* row = g.data() + size_t(y) * size_t(w);
    for (int32_t x = 0; x < w; ++x) row[x] = std::min(row[x], y + 1 < h ? row[x + w] + 1 : edge);
  }
  return g;
}

// Phase 2 on one row: out[x] = min over i of (x - i)^2 + c[i]^2 for x in [0, n) (the lower
// envelope of the parabolas, scanned left to right and written right to left); s and t are
// scratch of n: the envelope's sites and the first x where each is the least.
void row_transform(const int32_t* c, int32_t n, int64_t* out, std::vector<int32_t>& s,
                   std::vector<int32_t>& t) {
  auto f = [c](int64_t x, int32_t i) { return (x - i) * (x - i) + int64_t(c[i]) * c[i]; };
  auto sep = [c](int64_t i, int64_t u) {  // floor((u^2 - i^2 + c_u^2 - c_i^2) / (2 (u - i)))
    const int64_t num = u * u - i * i + int64_t(c[u]) * c[u] - int64_t(c[i]) * c[i];
    const int64_t den = 2 * (u - i);
    return num >= 0 ? num / den : -((-num + den - 1) / den);
  };
  int32_t q = 0;
  s[0] = 0;
  t[0] = 0;
  for (int32_t u = 1; u < n; ++u) {
    while (q >= 0 && f(t[size_t(q)], s[size_t(q)]) > f(t[size_t(q)], u)) --q;
    if (q < 0) {
      q = 0;
      s[0] = u;
    } else if (const int64_t from = 1 + sep(s[size_t(q)], u); from < n) {
      ++q;
      s[size_t(q)] = u;
      t[size_t(q)] = int32_t(from);
    }
  }
  for (int32_t u = n - 1; u >= 0; --u) {
    out[u] = f(u, s[size_t(q)]);
    if (u == t[size_t(q)]) --q;
  }
}

}  // namespace

DistanceField::DistanceField(const Grid& grid, bool border_is_obstacle, bool nearest)
    : width_(grid.width()), height_(grid.height()), pad_(border_is_obstacle ? 1 : 0), with_nearest_(nearest) {
  // With a border obstacle the transform runs on a grid one cell larger on each side.
  const int32_t w = width_ + 2 * pad_, h = height_ + 2 * pad_;
  columns_.resize(size_t(w) * size_t(h));
  if (nearest) site_y_.resize(columns_.size());
  sq_.resize(size_t(width_) * size_t(height_));
  dist_.resize(sq_.size());
  if (nearest) nearest_.resize(sq_.size());
  Scratch scratch(std::max(w, h));
  for (int32_t x = 0; x < w; ++x) column_pass(grid, x, scratch, nullptr);
  for (int32_t y = 0; y < h; ++y) row_pass(y, scratch, nullptr);
}

DistanceField::Scratch::Scratch(int32_t n)
    : line(size_t(n)), out(size_t(n)), arg(size_t(n)), v(size_t(n)), z(size_t(n) + 1) {}

void DistanceField::column_pass(const Grid& grid, int32_t x, Scratch& s, std::vector<uint8_t>* moved) {
  // Each cell's squared distance to the nearest obstacle of its column, and that obstacle's row
  // (outside the map reads blocked).
  const int32_t w = width_ + 2 * pad_, h = height_ + 2 * pad_;
  for (int32_t y = 0; y < h; ++y) s.line[size_t(y)] = grid.blocked(x - pad_, y - pad_) ? 0 : kFar;
  edt_1d(s.line.data(), s.out.data(), s.arg.data(), h, s.v, s.z);
  for (int32_t y = 0; y < h; ++y) {
    const size_t i = size_t(y) * size_t(w) + size_t(x);
    if (moved != nullptr &&
        (columns_[i] != s.out[size_t(y)] || (with_nearest_ && site_y_[i] != s.arg[size_t(y)])))
      (*moved)[size_t(y)] = 1;
    columns_[i] = s.out[size_t(y)];
    if (with_nearest_) site_y_[i] = s.arg[size_t(y)];
  }
}

void DistanceField::row_pass(int32_t y, Scratch& s, std::vector<Cell>* changed) {
  // Phase 2 on padded row y over the column pass: the distances, roots and nearest cells of the
  // map's cells of that row; `changed` collects the cells whose distance or nearest cell moved.
  const int32_t w = width_ + 2 * pad_, cy = y - pad_;
  if (cy < 0 || cy >= height_) return;
  const int64_t* row = columns_.data() + size_t(y) * size_t(w);
  edt_1d(row, s.out.data(), s.arg.data(), w, s.v, s.z);
  for (int32_t x = pad_; x < width_ + pad_; ++x) {
    const int64_t q = s.out[size_t(x)];
    const size_t i = size_t(cy) * size_t(width_) + size_t(x - pad_);
    Cell near{-1, -1};
    if (with_nearest_ && q < kFar) {
      const int32_t sx = s.arg[size_t(x)];
      near = Cell{sx - pad_, site_y_[size_t(y) * size_t(w) + size_t(sx)] - pad_};
    }
    if (changed != nullptr && (sq_[i] != q || (with_nearest_ && nearest_[i] != near)))
      changed->push_back({x - pad_, cy});
    sq_[i] = q;
    dist_[i] = q >= kFar ? kInfinity : float(std::sqrt(double(q)));
    if (with_nearest_) nearest_[i] = near;
  }
}

std::vector<Cell> DistanceField::add_obstacles(const Grid& grid, const std::vector<Cell>& added) {
  if (grid.width() != width_ || grid.height() != height_)
    throw std::invalid_argument("DistanceField::add_obstacles: the grid is not the field's size");
  const int32_t w = width_ + 2 * pad_, h = height_ + 2 * pad_;
  Scratch scratch(std::max(w, h));
  // The columns of the new obstacles again; then each row whose column distances moved.
  std::vector<uint8_t> column_done(size_t(w), 0), row_dirty(size_t(h), 0);
  for (const Cell& c : added) {
    const int32_t x = c.x + pad_;
    if (!grid.in_bounds(c) || column_done[size_t(x)]) continue;
    column_done[size_t(x)] = 1;
    column_pass(grid, x, scratch, &row_dirty);
  }
  std::vector<Cell> changed;
  for (int32_t y = 0; y < h; ++y) {
    if (row_dirty[size_t(y)]) row_pass(y, scratch, &changed);
  }
  return changed;
}

namespace {

// The inflation's rule, once: a cell whose squared distance (exact, in cells^2) to an obstacle
// cell is d is blocked when d <= r^2.
bool within_inflation(int64_t d, double r2) { return double(d) <= r2 + 1e-9; }

void check_radius(double radius_cells) {
  if (!std::isfinite(radius_cells) || radius_cells < 0.0) {
    throw std::invalid_argument("inflation radius must be a finite number >= 0 cells, got " +
                                std::to_string(radius_cells));
  }
}

}  // namespace

void inflate_add(Grid& inflated, Cell c, double radius_cells) {
  check_radius(radius_cells);
  const double r2 = radius_cells * radius_cells;
  const auto k = int32_t(std::floor(radius_cells)) + 1;  // a ring more: the rule decides
  for (int32_t dy = -k; dy <= k; ++dy) {
    for (int32_t dx = -k; dx <= k; ++dx) {
      if (inflated.in_bounds(c.x + dx, c.y + dy) && within_inflation(int64_t(dx) * dx + int64_t(dy) * dy, r2))
        inflated.set_blocked(c.x + dx, c.y + dy, true);
    }
  }
}

void inflate_square_add(Grid& inflated, Cell c, int32_t k) {
  if (k < 0) throw std::invalid_argument("inflate_square: k must be >= 0");
  for (int32_t y = std::max(0, c.y - k); y <= std::min(inflated.height() - 1, c.y + k); ++y) {
    for (int32_t x = std::max(0, c.x - k); x <= std::min(inflated.width() - 1, c.x + k); ++x)
      inflated.set_blocked(x, y, true);
  }
}

Grid inflate(const Grid& grid, double radius_cells, bool border_is_obstacle) {
  check_radius(radius_cells);
  if (radius_cells == 0.0 && !border_is_obstacle) return grid;
  const int32_t w = grid.width(), h = grid.height();
  const int32_t none = w + h + 2;  // farther than any cell of the map from any other
  const std::vector<int32_t> columns = column_distances(grid, border_is_obstacle, none);
  // With the border an obstacle, each row runs between two blocked cells just outside it.
  const int32_t pad = border_is_obstacle ? 1 : 0, n = w + 2 * pad;
  std::vector<int32_t> line(static_cast<size_t>(n), 0), s(static_cast<size_t>(n)), t(static_cast<size_t>(n));
  std::vector<int64_t> squared(static_cast<size_t>(n));
  const double r2 = radius_cells * radius_cells;
  const int64_t far = int64_t(none) * none;  // at or beyond it: no blocked cell anywhere
  Grid out(w, h);
  for (int32_t y = 0; y < h; ++y) {
    std::copy_n(columns.begin() + ptrdiff_t(size_t(y) * size_t(w)), w, line.begin() + pad);
    row_transform(line.data(), n, squared.data(), s, t);
    for (int32_t x = 0; x < w; ++x) {
      const int64_t d = squared[size_t(x + pad)];
      if (d < far && within_inflation(d, r2)) out.set_blocked(x, y, true);
    }
  }
  return out;
}

Grid inflate_square(const Grid& grid, int32_t k, bool border_is_obstacle) {
  if (k < 0) throw std::invalid_argument("inflate_square: k must be >= 0");
  // Separable: dilate rows, then columns (running counts of blocked cells in the window).
  const int32_t w = grid.width(), h = grid.height();
  std::vector<uint8_t> rows(size_t(w) * size_t(h), 0);
  for (int32_t y = 0; y < h; ++y) {
    for (int32_t x = 0; x < w; ++x) {
      bool any = false;
      for (int32_t d = -k; d <= k && !any; ++d) any = grid.in_bounds(x + d, y) && grid.blocked(x + d, y);
      rows[size_t(y) * size_t(w) + size_t(x)] = any;
    }
  }
  Grid out(w, h);
  for (int32_t y = 0; y < h; ++y) {
    for (int32_t x = 0; x < w; ++x) {
      bool any = false;
      for (int32_t d = -k; d <= k && !any; ++d) {
        any = y + d >= 0 && y + d < h && rows[size_t(y + d) * size_t(w) + size_t(x)];
      }
      const bool edge = border_is_obstacle && (x < k || y < k || x >= w - k || y >= h - k);
      if (any || edge) out.set_blocked(x, y, true);
    }
  }
  return out;
}

}  // namespace gridnav
