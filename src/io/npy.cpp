#include "gridnav/io/npy.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>

#include "gridnav/io/error.hpp"
#include "text.hpp"

namespace gridnav::io {
namespace {

struct Header {
  char kind = 0;  // 'b', 'u', 'i' or 'f'
  char order = '<';
  int item = 0;  // bytes per item
  bool fortran = false;
  std::vector<int64_t> shape;
};

// The value text of key `key` in the header dict ("{'descr': '<u1', ...}").
std::string_view dict_value(std::string_view dict, std::string_view key, const std::string& name) {
  const std::string quoted = "'" + std::string(key) + "'";
  const size_t k = dict.find(quoted);
  if (k == std::string_view::npos) {
    throw ParseError(name, 0, "npy header has no " + quoted + " key: " + detail::quote(dict, 120));
  }
  size_t p = dict.find(':', k + quoted.size());
  if (p == std::string_view::npos) throw ParseError(name, 0, "npy header: no ':' after " + quoted);
  ++p;
  while (p < dict.size() && dict[p] == ' ') ++p;
  size_t end = p;
  if (p < dict.size() && dict[p] == '(') {
    end = dict.find(')', p);
    if (end == std::string_view::npos) throw ParseError(name, 0, "npy header: unclosed shape");
    ++end;
  } else if (p < dict.size() && dict[p] == '\'') {
    end = dict.find('\'', p + 1);
    if (end == std::string_view::npos) throw ParseError(name, 0, "npy header: unclosed string");
    ++end;
  } else {
    while (end < dict.size() && dict[end] != ',' && dict[end] != '}') ++end;
  }
  return detail::trim(dict.substr(p, end - p));
}

Header parse_header(std::string_view dict, const std::string& name) {
  Header h;
  const std::string_view descr = dict_value(dict, "descr", name);
  // '<u1', '|b1', '>i4', ...
  if (descr.size() < 5 || descr.front() != '\'' || descr.back() != '\'') {
    throw ParseError(name, 0, "npy descr " + detail::quote(descr) + " is not a simple dtype");
  }
  h.order = descr[1];
  h.kind = descr[2];
  int64_t item = 0;
  if ((h.order != '<' && h.order != '>' && h.order != '|' && h.order != '=') ||
      (h.kind != 'b' && h.kind != 'u' && h.kind != 'i' && h.kind != 'f') ||
      !detail::parse_int(descr.substr(3, descr.size() - 4), item) ||
      (item != 1 && item != 2 && item != 4 && item != 8) || (h.kind == 'b' && item != 1) ||
      (h.kind == 'f' && item != 4 && item != 8)) {
    throw ParseError(name, 0,
                     "npy dtype " + std::string(descr) +
                         " is not supported (expected bool, a signed or unsigned "
                         "integer of 1, 2, 4 or 8 bytes, or a float of 4 or 8)");
  }
  h.item = int(item);
  const std::string_view fortran = dict_value(dict, "fortran_order", name);
  if (fortran == "True") {
    h.fortran = true;
  } else if (fortran != "False") {
    throw ParseError(name, 0, "npy fortran_order must be True or False, got " + detail::quote(fortran));
  }
  std::string_view shape = dict_value(dict, "shape", name);
  if (shape.size() < 2 || shape.front() != '(' || shape.back() != ')') {
    throw ParseError(name, 0, "npy shape " + detail::quote(shape) + " is not a tuple");
  }
  shape = shape.substr(1, shape.size() - 2);
  while (!shape.empty()) {
    const size_t comma = shape.find(',');
    const std::string_view part = detail::trim(shape.substr(0, comma));
    shape = comma == std::string_view::npos ? std::string_view() : shape.substr(comma + 1);
    if (part.empty() && shape.empty()) break;  // "(30, 30,)"
    int64_t v = 0;
    if (!detail::parse_int(part, v) || v < 0) {
      throw ParseError(name, 0, "npy shape has a bad dimension " + detail::quote(part));
    }
    h.shape.push_back(v);
  }
  if (h.shape.size() != 2 && h.shape.size() != 3) {
    throw ParseError(
        name, 0,
        "npy array has " + std::to_string(h.shape.size()) + " dimensions, expected 2 (H, W) or 3 (N, H, W)");
  }
  return h;
}

// Index of element (k, r, c) of a (count, rows, cols) array; a 2-D array has count 1.
uint64_t element(const Header& h, int64_t count, int64_t k, int64_t r, int64_t c) {
  const auto n = uint64_t(count), rows = uint64_t(h.shape[h.shape.size() - 2]),
             cols = uint64_t(h.shape.back());
  if (h.fortran) return uint64_t(k) + n * (uint64_t(r) + rows * uint64_t(c));
  return (uint64_t(k) * rows + uint64_t(r)) * cols + uint64_t(c);
}

// The value of one item: its bytes in the file's order ('>' big-endian, else the little-endian
// machines numpy writes on), as the dtype says.
double item_value(const unsigned char* item, const Header& h) {
  unsigned char b[8] = {};
  for (int i = 0; i < h.item; ++i) b[i] = h.order == '>' ? item[h.item - 1 - i] : item[i];
  uint64_t u = 0;
  for (int i = h.item - 1; i >= 0; --i) u = u << 8 | b[i];
  if (h.kind == 'f') {
    if (h.item == 4) {
      float f;
      const auto u32 = uint32_t(u);
      std::memcpy(&f, &u32, 4);
      return f;
    }
    double d;
    std::memcpy(&d, &u, 8);
    return d;
  }
  if (h.kind == 'i' && h.item < 8 && (u >> (8 * h.item - 1)) != 0) u |= ~uint64_t(0) << (8 * h.item);
  return h.kind == 'i' ? double(int64_t(u)) : double(u);
}

// Whether item (k, r, c) is blocked: nonzero, or with a threshold at least it; a float array needs
// one, and no NaN.
bool item_blocked(const unsigned char* item, const Header& h, std::optional<double> threshold, int64_t r,
                  int64_t c, const std::string& name) {
  if (h.kind == 'b' && item[0] > 1) {
    throw ParseError(name, 0, "npy bool value " + std::to_string(item[0]) + " is not 0 or 1");
  }
  if (!threshold) {
    bool nonzero = false;
    for (int b = 0; b < h.item; ++b) nonzero |= item[b] != 0;  // byte order does not matter
    return nonzero;
  }
  const double v = item_value(item, h);
  if (std::isnan(v)) {
    throw ParseError(name, 0,
                     "npy value at row " + std::to_string(r) + ", column " + std::to_string(c) + " is NaN");
  }
  return v >= *threshold;
}

}  // namespace

std::vector<Grid> parse_npy_grids(std::string_view bytes, const std::string& name,
                                  std::optional<double> threshold) {
  if (bytes.size() < 10 || std::memcmp(bytes.data(), "\x93NUMPY", 6) != 0) {
    throw ParseError(name, 0, "not a .npy file (expected the \\x93NUMPY magic)");
  }
  const auto major = uint8_t(bytes[6]);
  size_t header_len = 0, offset = 0;
  if (major == 1) {
    header_len = size_t(uint8_t(bytes[8])) | size_t(uint8_t(bytes[9])) << 8;
    offset = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) throw ParseError(name, 0, "truncated .npy header");
    for (int i = 0; i < 4; ++i) header_len |= size_t(uint8_t(bytes[8 + size_t(i)])) << (8 * i);
    offset = 12;
  } else {
    throw ParseError(name, 0, "unsupported .npy format version " + std::to_string(major));
  }
  if (header_len > bytes.size() - offset) {
    throw ParseError(name, 0,
                     "truncated .npy header: " + std::to_string(header_len) + " bytes announced, " +
                         std::to_string(bytes.size() - offset) + " left");
  }
  const Header h = parse_header(bytes.substr(offset, header_len), name);
  if (h.kind == 'f' && !threshold) {
    throw ParseError(name, 0,
                     "npy array of floats: give a threshold (cells at or above it are blocked; "
                     "gridnav plan --threshold T)");
  }
  if (threshold && !std::isfinite(*threshold)) {
    throw ParseError(name, 0, "the npy threshold must be a finite number");
  }
  const std::string_view data = bytes.substr(offset + header_len);
  const int64_t count = h.shape.size() == 3 ? h.shape[0] : 1;
  const int64_t rows = h.shape[h.shape.size() - 2];
  const int64_t cols = h.shape.back();
  if (rows < 1 || cols < 1 || rows > Grid::kMaxSide || cols > Grid::kMaxSide ||
      rows * cols > Grid::kMaxCells || (h.shape.size() == 3 && count < 1)) {
    throw ParseError(name, 0,
                     "npy array of " + std::to_string(rows) + " x " + std::to_string(cols) +
                         " is outside 1.." + std::to_string(Grid::kMaxSide) + " a side");
  }
  // Check the data size before allocating anything (count * rows * cols may be absurd).
  const uint64_t per_grid = uint64_t(rows) * uint64_t(cols) * uint64_t(h.item);
  if (uint64_t(count) > data.size() / per_grid || uint64_t(count) * per_grid != data.size()) {
    throw ParseError(name, 0,
                     "npy data holds " + std::to_string(data.size()) + " bytes, the shape needs " +
                         std::to_string(count) + " x " + std::to_string(per_grid));
  }
  std::vector<Grid> out;
  out.reserve(size_t(count));
  const auto* p = reinterpret_cast<const unsigned char*>(data.data());
  for (int64_t k = 0; k < count; ++k) {
    Grid g{int32_t(cols), int32_t(rows)};
    for (int64_t r = 0; r < rows; ++r) {
      for (int64_t c = 0; c < cols; ++c) {
        const unsigned char* item = p + element(h, count, k, r, c) * uint64_t(h.item);
        if (item_blocked(item, h, threshold, r, c, name))
          g.set_blocked(int32_t(c), int32_t(rows - 1 - r), true);
      }
    }
    out.push_back(std::move(g));
  }
  return out;
}

std::vector<Grid> read_npy_grids(const std::string& path, std::optional<double> threshold) {
  return parse_npy_grids(detail::read_file(path), path, threshold);
}

MapData read_npy_map(const std::string& path, std::optional<double> threshold) {
  std::vector<Grid> grids = read_npy_grids(path, threshold);
  if (grids.size() != 1) {
    throw ParseError(path, 0,
                     "holds a stack of " + std::to_string(grids.size()) + " grids; expected one 2-D array");
  }
  MapData map;
  map.grid = std::move(grids.front());
  map.format = MapFormat::Npy;
  map.source = path;
  return map;
}

}  // namespace gridnav::io
