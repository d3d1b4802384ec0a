#include <sys/stat.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "gridnav/core/param_table.hpp"
#include "gridnav/io/ascii.hpp"
#include "gridnav/io/error.hpp"
#include "gridnav/io/map.hpp"
#include "gridnav/io/movingai.hpp"
#include "gridnav/io/npy.hpp"
#include "gridnav/io/png.hpp"
#include "gridnav/io/rosmap.hpp"
#include "text.hpp"

namespace gridnav::io {
namespace {

bool ends_with(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The file's first bytes ("" when it is no regular file or cannot be opened: the reader then
// says why). Not opened unless regular: opening a FIFO blocks until someone writes to it.
std::string head_of(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return "";
  std::ifstream f(path, std::ios::binary);
  char buf[16] = {};
  f.read(buf, sizeof buf);
  return std::string(buf, size_t(f.gcount()));
}

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

// A bare PNG or PGM (no YAML beside it): map_server's defaults (trinary, thresholds 0.65 / 0.196),
// 1 m cells at the origin, unknown cells blocked.
MapData read_image_map(const std::string& path) {
  const GreyImage image = parse_map_image(detail::read_file(path), path);
  MapData map;
  const OccupancyGrid occ = to_occupancy(image, RosMapMeta{}, path);
  map.grid = to_grid(occ);
  map.unknown = unknown_cells(occ);
  map.resolution = 1.0;
  map.format = MapFormat::Image;
  map.source = path;
  return map;
}

// The format to read a file as: by the first bytes where the format has a signature, else by
// the name, else ASCII.
MapFormat format_of(const std::string& path, const std::string& head) {
  if (is_png(head) || is_pgm(head)) return MapFormat::Image;
  if (starts_with(head, "\x93NUMPY")) return MapFormat::Npy;
  if (ends_with(path, ".yaml") || ends_with(path, ".yml")) return MapFormat::RosYaml;
  if (ends_with(path, ".map") || starts_with(head, "type ") || starts_with(head, "height ")) {
    return MapFormat::MovingAi;
  }
  if (ends_with(path, ".npy")) return MapFormat::Npy;
  return MapFormat::Ascii;
}

MapData read_by_format(const std::string& path, std::optional<double> threshold) {
  const MapFormat format = format_of(path, head_of(path));
  if (threshold && format != MapFormat::Npy) throw ParseError(path, 0, "a threshold is for .npy maps only");
  switch (format) {
    case MapFormat::Image:
      return read_image_map(path);
    case MapFormat::Npy:
      return read_npy_map(path, threshold);
    case MapFormat::RosYaml:
      return read_ros_map_data(path);
    case MapFormat::MovingAi:
      return read_movingai_map(path);
    case MapFormat::Ascii:
      break;
  }
  try {
    return read_ascii_map(path);
  } catch (const ParseError& e) {
    throw ParseError(e.file(), e.line(),
                     e.message() +
                         " (read as an ASCII map: tried PNG, PGM and npy by their first bytes, a Moving "
                         "AI map by its header and a ROS map by a .yaml name)");
  }
}

}  // namespace

MapData load_map(const std::string& path, const MapLoadOptions& options) {
  if (options.resolution && !(std::isfinite(*options.resolution) && *options.resolution > 0.0)) {
    throw std::invalid_argument("the map resolution must be a finite number > 0 [m / cell]");
  }
  if (options.origin && !(std::isfinite(options.origin->x) && std::isfinite(options.origin->y))) {
    throw std::invalid_argument("the map origin must be two finite numbers [m]");
  }
  MapData map = read_by_format(path, options.threshold);
  if ((options.resolution || options.origin) && map.has_resolution) {
    throw ParseError(path, 0,
                     "its YAML gives the resolution (" + number_text(map.resolution) +
                         " m) and origin; a resolution or origin is for maps without one");
  }
  if (options.resolution) {
    map.resolution = *options.resolution;
    map.has_resolution = true;
  }
  if (options.origin) map.origin = {options.origin->x, options.origin->y, 0.0};
  return map;
}

}  // namespace gridnav::io
