#include "gridnav/io/ascii.hpp"
#include "gridnav/io/map.hpp"
#include "gridnav/io/movingai.hpp"
#include "gridnav/io/npy.hpp"
#include "gridnav/io/rosmap.hpp"

namespace gridnav::io {
namespace {
bool ends_with(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

MapData load_map(const std::string& path) {
  if (ends_with(path, ".map")) return read_movingai_map(path);
  if (ends_with(path, ".yaml") || ends_with(path, ".yml")) return read_ros_map_data(path);
  if (ends_with(path, ".npy")) return read_npy_map(path);
  return read_ascii_map(path);
}

}  // namespace gridnav::io
