#include "gridnav/io/rosmap.hpp"

#include "gridnav/io/png.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "gridnav/core/atomic_file.hpp"
#include "gridnav/io/error.hpp"
#include "gridnav/io/pgm.hpp"
#include "text.hpp"
#include "yaml_nodes.hpp"

namespace gridnav::io {
namespace {

using detail::line_of;

double number(const YAML::Node& root, const char* key, const std::string& name, bool required,
              double fallback) {
  const YAML::Node n = root[key];
  if (!n) {
    if (!required) return fallback;
    throw ParseError(name, 0, std::string("missing key '") + key + "'");
  }
  return detail::yaml_number(n, key, name);
}

}  // namespace

RosMapMeta parse_ros_map_yaml(std::string_view text, const std::string& name) {
  const YAML::Node root = detail::load_yaml(text, name);
  if (!root.IsMap()) throw ParseError(name, 0, "expected a YAML mapping of map_server keys");
  RosMapMeta meta;
  const YAML::Node image = root["image"];
  if (!image) throw ParseError(name, 0, "missing key 'image'");
  if (!image.IsScalar() || image.Scalar().empty()) {
    throw ParseError(name, line_of(image), "'image' must be a file name");
  }
  meta.image = image.Scalar();
  meta.resolution = number(root, "resolution", name, true, 0.0);
  if (meta.resolution <= 0.0) {
    throw ParseError(name, line_of(root["resolution"]), "'resolution' must be > 0 [m/pixel]");
  }
  const YAML::Node origin = root["origin"];
  if (!origin) throw ParseError(name, 0, "missing key 'origin'");
  if (!origin.IsSequence() || origin.size() != 3) {
    throw ParseError(name, line_of(origin), "'origin' must be a list [x, y, yaw]");
  }
  double o[3];
  for (size_t i = 0; i < 3; ++i) {
    if (!origin[i].IsScalar() || !detail::parse_double(origin[i].Scalar(), o[i])) {
      throw ParseError(name, line_of(origin), "'origin' entries must be finite numbers");
    }
  }
  meta.origin = {o[0], o[1], o[2]};
  meta.occupied_thresh = number(root, "occupied_thresh", name, true, 0.0);
  meta.free_thresh = number(root, "free_thresh", name, true, 0.0);
  if (meta.occupied_thresh < 0.0 || meta.occupied_thresh > 1.0 || meta.free_thresh < 0.0 ||
      meta.free_thresh > 1.0 || meta.free_thresh >= meta.occupied_thresh) {
    throw ParseError(name, line_of(root["free_thresh"]),
                     "thresholds must satisfy 0 <= free_thresh < occupied_thresh <= 1");
  }
  if (const YAML::Node n = root["negate"]) {
    const std::string& s = n.IsScalar() ? n.Scalar() : std::string();
    if (s == "0" || s == "false" || s == "False") {
      meta.negate = false;
    } else if (s == "1" || s == "true" || s == "True") {
      meta.negate = true;
    } else {
      throw ParseError(name, line_of(n), "'negate' must be 0 or 1");
    }
  } else {
    throw ParseError(name, 0, "missing key 'negate'");
  }
  if (const YAML::Node n = root["mode"]) {
    meta.mode = n.IsScalar() ? n.Scalar() : std::string();
    if (meta.mode != "trinary" && meta.mode != "scale" && meta.mode != "raw") {
      throw ParseError(name, line_of(n), "'mode' must be trinary, scale or raw");
    }
  }
  return meta;
}

OccupancyGrid to_occupancy(const GreyImage& image, const RosMapMeta& meta, const std::string& name) {
  (void)name;
  OccupancyGrid map;
  map.width = image.width;
  map.height = image.height;
  map.resolution = meta.resolution;
  map.origin = meta.origin;
  map.data.resize(size_t(image.width) * size_t(image.height));
  const double maxval = image.maxval;
  for (int32_t row = 0; row < image.height; ++row) {
    const int32_t y = image.height - 1 - row;  // image row 0 is the top
    for (int32_t x = 0; x < image.width; ++x) {
      const double px = image.at(x, row);
      int8_t v = -1;
      if (!image.unknown.empty() && image.unknown[size_t(row) * size_t(image.width) + size_t(x)]) {
        v = -1;  // map_server: a pixel that is not fully opaque is unknown
      } else if (meta.mode == "raw") {
        v = px > 100.0 ? int8_t(-1) : int8_t(px);
      } else {
        const double p = meta.negate ? px / maxval : (maxval - px) / maxval;
        if (p > meta.occupied_thresh) {
          v = 100;
        } else if (p < meta.free_thresh) {
          v = 0;
        } else if (meta.mode == "scale") {
          v = int8_t(1 + int(98.0 * (p - meta.free_thresh) / (meta.occupied_thresh - meta.free_thresh)));
        }
      }
      map.data[size_t(y) * size_t(map.width) + size_t(x)] = v;
    }
  }
  return map;
}

OccupancyGrid read_ros_map(const std::string& yaml_path) {
  const RosMapMeta meta = parse_ros_map_yaml(detail::read_file(yaml_path, 1 << 20), yaml_path);
  std::string image = meta.image;
  if (image.front() != '/') {
    const std::string dir = detail::dirname(yaml_path);
    if (!dir.empty()) image = dir + "/" + image;
  }
  // access(), not an open: opening a FIFO would block (read_file refuses what is not a file).
  if (::access(image.c_str(), R_OK) != 0) {
    throw ParseError(yaml_path, 0,
                     "names the image '" + meta.image +
                         "', which cannot be "
                         "opened (looked for " +
                         image + ")");
  }
  return to_occupancy(parse_map_image(detail::read_file(image), image), meta, image);
}

MapData read_ros_map_data(const std::string& yaml_path) {
  const OccupancyGrid occ = read_ros_map(yaml_path);
  MapData map;
  map.grid = to_grid(occ);
  map.unknown = unknown_cells(occ);
  map.format = MapFormat::RosYaml;
  map.resolution = occ.resolution;
  map.has_resolution = true;
  map.origin = occ.origin;
  map.source = yaml_path;
  return map;
}

OccupancyGrid to_occupancy(const Grid& grid, double resolution, Pose2D origin) {
  OccupancyGrid map;
  map.width = grid.width();
  map.height = grid.height();
  map.resolution = resolution;
  map.origin = origin;
  map.data.resize(size_t(map.width) * size_t(map.height));
  for (int32_t y = 0; y < map.height; ++y) {
    for (int32_t x = 0; x < map.width; ++x) {
      map.data[size_t(y) * size_t(map.width) + size_t(x)] = grid.blocked(x, y) ? 100 : 0;
    }
  }
  return map;
}

void write_ros_map(const std::string& stem, const OccupancyGrid& map, RosMapMode mode) {
  GreyImage img;
  img.width = map.width;
  img.height = map.height;
  img.pixels.resize(size_t(map.width) * size_t(map.height));
  for (int32_t y = 0; y < map.height; ++y) {
    const int32_t row = map.height - 1 - y;
    for (int32_t x = 0; x < map.width; ++x) {
      const int v = map.at(x, y);
      uint16_t pixel = 0;
      if (mode == RosMapMode::Raw) {
        pixel = uint16_t(v < 0 ? 255 : v);
      } else {  // map_saver's trinary colours
        pixel = uint16_t(v < 0 ? 205 : v >= 65 ? 0 : v <= 19 ? 254 : 205);
      }
      img.pixels[size_t(row) * size_t(map.width) + size_t(x)] = pixel;
    }
  }
  write_file_atomic(stem + ".pgm", format_pgm(img));
  std::ostringstream yaml;
  yaml.precision(17);
  yaml << "image: " << detail::basename(stem) << ".pgm\n"
       << "mode: " << (mode == RosMapMode::Raw ? "raw" : "trinary") << "\n"
       << "resolution: " << map.resolution << "\n"
       << "origin: [" << map.origin.x << ", " << map.origin.y << ", " << map.origin.yaw << "]\n"
       << "negate: 0\n"
       << "occupied_thresh: 0.65\n"
       << "free_thresh: 0.196\n";
  write_file_atomic(stem + ".yaml", yaml.str());
}

OccupancyGrid to_occupancy(const Costmap& costmap, Pose2D origin) {
  OccupancyGrid out;
  out.width = costmap.width();
  out.height = costmap.height();
  out.resolution = costmap.resolution();
  out.origin = origin;
  out.data.reserve(costmap.costs().size());
  for (const uint8_t c : costmap.costs()) {
    int v = 0;
    if (c == kUnknownCost) {
      v = -1;
    } else if (c == kLethalCost) {
      v = 100;
    } else if (c == kInscribedCost) {
      v = 99;
    } else if (c > 0) {
      v = 1 + 97 * (c - 1) / 251;
    }
    out.data.push_back(int8_t(v));
  }
  return out;
}

}  // namespace gridnav::io
