#include "gridnav/core/distance_field.hpp"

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

}  // namespace

DistanceField::DistanceField(const Grid& grid, bool border_is_obstacle)
    : width_(grid.width()), height_(grid.height()) {
  // With a border obstacle the transform runs on a grid one cell larger on each side.
  const int32_t pad = border_is_obstacle ? 1 : 0;
  const int32_t w = width_ + 2 * pad;
  const int32_t h = height_ + 2 * pad;
  std::vector<int64_t> f(size_t(w) * size_t(h));
  for (int32_t y = 0; y < h; ++y) {
    for (int32_t x = 0; x < w; ++x) {
      const bool obstacle = grid.blocked(x - pad, y - pad);  // outside reads blocked
      f[size_t(y) * size_t(w) + size_t(x)] = obstacle ? 0 : kFar;
    }
  }
  const int32_t n = std::max(w, h);
  std::vector<int64_t> line(static_cast<size_t>(n)), out(static_cast<size_t>(n));
  std::vector<int32_t> arg(static_cast<size_t>(n));
  std::vector<int32_t> site_y(f.size());  // after the column pass: the nearest obstacle's row
  std::vector<int32_t> v(static_cast<size_t>(n));
  std::vector<double> z(size_t(n) + 1);
  for (int32_t x = 0; x < w; ++x) {  // columns
    for (int32_t y = 0; y < h; ++y) line[size_t(y)] = f[size_t(y) * size_t(w) + size_t(x)];
    edt_1d(line.data(), out.data(), arg.data(), h, v, z);
    for (int32_t y = 0; y < h; ++y) {
      f[size_t(y) * size_t(w) + size_t(x)] = out[size_t(y)];
      site_y[size_t(y) * size_t(w) + size_t(x)] = arg[size_t(y)];
    }
  }
  sq_.resize(size_t(width_) * size_t(height_));
  dist_.resize(sq_.size());
  nearest_.resize(sq_.size());
  for (int32_t y = 0; y < h; ++y) {  // rows
    int64_t* row = f.data() + size_t(y) * size_t(w);
    for (int32_t x = 0; x < w; ++x) line[size_t(x)] = row[x];
    edt_1d(line.data(), row, arg.data(), w, v, z);
    const int32_t cy = y - pad;
    if (cy < 0 || cy >= height_) continue;
    for (int32_t x = pad; x < width_ + pad; ++x) {
      const int64_t s = row[x];
      const size_t i = size_t(cy) * size_t(width_) + size_t(x - pad);
      sq_[i] = s;
      dist_[i] = s >= kFar ? kInfinity : float(std::sqrt(double(s)));
      const int32_t sx = arg[size_t(x)];
      nearest_[i] =
          s >= kFar ? Cell{-1, -1} : Cell{sx - pad, site_y[size_t(y) * size_t(w) + size_t(sx)] - pad};
    }
  }
}

Grid inflate(const Grid& grid, double radius_cells, bool border_is_obstacle) {
  if (!std::isfinite(radius_cells) || radius_cells < 0.0) {
    throw std::invalid_argument("inflation radius must be a finite number >= 0 cells, got " +
                                std::to_string(radius_cells));
  }
  if (radius_cells == 0.0 && !border_is_obstacle) return grid;
  const DistanceField field(grid, border_is_obstacle);
  // Compare exact integers: blocked when dx^2 + dy^2 <= r^2.
  const double r2 = radius_cells * radius_cells;
  Grid out(grid.width(), grid.height());
  for (int32_t y = 0; y < grid.height(); ++y) {
    for (int32_t x = 0; x < grid.width(); ++x) {
      if (double(field.squared(x, y)) <= r2 + 1e-9) out.set_blocked(x, y, true);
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
