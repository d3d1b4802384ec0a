#pragma once
// A map as read from a file: the grid and what the file says about it.
#include <optional>
#include <string>

#include "gridnav/core/grid.hpp"
#include "gridnav/core/types.hpp"

namespace gridnav::io {

/// Map file formats load_map() knows.
enum class MapFormat { MovingAi, Ascii, RosYaml, Npy, Image };  // Image: a bare PNG or PGM

/// A loaded map. `grid` has y up (row 0 at the bottom) whatever the file's row order.
struct MapData {
  Grid grid;
  MapFormat format = MapFormat::Ascii;
  double resolution = 1.0;      // [m / cell]
  bool has_resolution = false;  // the file gives the resolution (ROS YAML); else 1 is a placeholder
  Pose2D origin;                // pose of cell (0, 0)'s lower-left corner in the map frame [m, rad]
  std::string source;           // the file it came from
  /// The cells the file marks unknown (blocked here, and in `grid`); 0 x 0 when the format has
  /// no unknown value (only ROS maps and images do).
  Grid unknown;
  std::optional<Cell> start;  // markers some formats carry (ASCII 'S' and 'G')
  std::optional<Cell> goal;
};

/// What a map file may not say itself.
struct MapLoadOptions {
  std::optional<double> resolution;  // [m / cell] for a map without one (all but ROS YAML)
  std::optional<Point2D> origin;     // [m] cell (0, 0)'s lower-left corner, the same
  std::optional<double> threshold;   // .npy: a cell at or above it is blocked (floats need one)
};

/// Reads a map, its format chosen by its first bytes where it has a signature (PNG, PGM, npy, a
/// Moving AI header), else by its name: .yaml/.yml (ROS map_server), .map (Moving AI), .npy,
/// anything else as an ASCII grid. Throws ParseError naming the file, line and what was expected
/// (also for options the file contradicts: a resolution for a ROS map, which gives its own; a
/// threshold for a map that is not .npy), std::invalid_argument for options not finite and > 0.
MapData load_map(const std::string& path, const MapLoadOptions& options = {});

}  // namespace gridnav::io
