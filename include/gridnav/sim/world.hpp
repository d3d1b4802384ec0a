#pragma once
// The simulated world: static obstacles (known and unknown), moving obstacles, a range sensor,
// and exact collision checks of a disc robot (SPEC sections 5 and 6).
#include <string>
#include <string_view>
#include <vector>

#include "gridnav/core/enum_names.hpp"
#include "gridnav/core/footprint.hpp"
#include "gridnav/core/grid.hpp"
#include "gridnav/core/types.hpp"

namespace gridnav::sim {

/// What a blocked cell is physically: its square, or a disc of half a cell at its centre (the
/// BARN worlds are cylinders).
enum class CellShape { Square, Disc };
inline constexpr EnumNames<CellShape, 2> kCellShapeNames{
    {{CellShape::Square, "square"}, {CellShape::Disc, "disc"}}};
inline const char* to_string(CellShape c) { return enum_name(kCellShapeNames, c); }
/// Throws std::invalid_argument "must be square or disc, got '...'".
inline CellShape parse_cell_shape(std::string_view name, const std::string& what = "") {
  return enum_parse(kCellShapeNames, name, what);
}

/// A moving obstacle: a disc or an axis-aligned box going along its waypoints at constant speed,
/// back and forth (two waypoints: a segment) or round a loop.
struct Mover {
  std::vector<Point2D> waypoints;  // [m], at least two
  double speed = 0.5;              // [m/s]
  bool loop = false;               // false: back and forth; true: last waypoint joins the first
  double phase = 0.0;              // [m] distance along the route at t = 0
  bool box = false;
  double radius = 0.5;            // [m] (disc)
  Point2D half_extent{0.5, 0.5};  // [m] (box)

  Point2D position(double t) const;
  Point2D velocity(double t) const;
  /// Throws std::invalid_argument for fewer than two waypoints, a zero-length route, a waypoint
  /// beyond kMaxCoordinate, or a size <= 0, a speed <= 0 or anything non-finite.
  void validate() const;
};

/// Free distance [m] between a disc robot (centre p, radius r) and the mover at time t; <= 0 is a
/// collision.
double mover_gap(const Mover& m, Point2D p, double r, double t);
/// The same for a robot of outline f at `pose` (a polygon exactly).
double mover_gap(const Mover& m, Pose2D pose, const Footprint& f, double t);

/// [m] Where a world may lie: every coordinate (origin, waypoints, the map's far corner) within
/// +-1e7 m, a cell at most 1 km. Beyond, positions lose their precision (waypoints at +-1e308
/// made a route of infinite length and a mover at NaN).
inline constexpr double kMaxCoordinate = 1e7;
inline constexpr double kMaxResolution = 1000.0;

struct World {
  Grid truth;               // every static obstacle
  Grid known;               // what the robot knows at the start (a subset of truth)
  double resolution = 1.0;  // [m / cell]
  Point2D origin;           // [m] lower-left corner of cell (0, 0)
  CellShape cell_shape = CellShape::Square;
  std::vector<Mover> movers;

  Point2D centre(Cell c) const { return cell_centre(c, origin, resolution); }
  Cell cell_at(Point2D p) const;
  /// Exact free distance [m] from a disc robot at p to the true static obstacles and the map
  /// edge (leaving the map counts as a collision), up to `cap`.
  double static_gap(Point2D p, double r, double cap) const;
  /// min(static_gap, every mover's gap) at time t.
  double gap(Point2D p, double r, double t, double cap) const;
  /// The same two for a robot of outline f at `pose` (a polygon exactly; a disc as above).
  double static_gap(Pose2D pose, const Footprint& f, double cap) const;
  double gap(Pose2D pose, const Footprint& f, double t, double cap) const;
  /// Throws std::invalid_argument when the grids differ in size, known is not a subset of
  /// truth, the resolution is not in (0, kMaxResolution], the map reaches beyond kMaxCoordinate,
  /// or a mover is invalid.
  void validate() const;
};

/// Free ray between two points on the true map: no blocked cell other than `target` lies on it
/// (sampled at a quarter cell).
bool line_of_sight(const World& world, Point2D from, Point2D to, Cell target);

/// The range sensor's static part: marks in `belief` every truly blocked cell whose centre lies within
/// `range` of p (and, with line_of_sight, that a ray from p reaches without crossing another blocked cell).
/// Returns the cells newly marked.
std::vector<Cell> sense_static(const World& world, Grid& belief, Point2D p, double range, bool line_of_sight);

}  // namespace gridnav::sim
