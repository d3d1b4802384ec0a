// Grids to and from numpy, inflation, the distance field, map files and Moving AI queries.
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "gridnav/core/costmap.hpp"
#include "gridnav/core/distance_field.hpp"
#include "gridnav/core/grid.hpp"
#include "gridnav/io/map.hpp"
#include "gridnav/io/movingai.hpp"

namespace gridnav::python {

namespace {

// An (n, 2) array of the x and y of points or cells.
template <class T, class P>
py::array_t<T> xy_array(const std::vector<P>& v) {
  py::array_t<T> out({py::ssize_t(v.size()), py::ssize_t(2)});
  auto a = out.template mutable_unchecked<2>();
  for (size_t i = 0; i < v.size(); ++i) {
    a(py::ssize_t(i), 0) = v[i].x;
    a(py::ssize_t(i), 1) = v[i].y;
  }
  return out;
}

// Points or cells from any (n, 2) sequence or array (read as T); ValueError naming `what`.
template <class T, class P>
std::vector<P> xy_from(const py::object& obj, const std::string& what) {
  const auto a = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a || a.ndim() != 2 || (a.shape(1) != 2 && a.shape(0) != 0)) {
    throw std::invalid_argument(what + ", shape (n, 2)");
  }
  std::vector<P> out;
  auto r = a.template unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    out.push_back({decltype(P::x)(r(i, 0)), decltype(P::y)(r(i, 1))});
  return out;
}

}  // namespace

Cells cells_array(const std::vector<Cell>& cells) { return xy_array<int32_t>(cells); }

std::vector<Cell> cells_from(const py::object& obj, const char* what) {
  return xy_from<int64_t, Cell>(obj, std::string(what) + " must be a sequence of (x, y) cells");
}

py::array_t<double> points_array(const std::vector<Point2D>& points) { return xy_array<double>(points); }

std::vector<Point2D> points_from(const py::object& obj, const char* what) {
  return xy_from<double, Point2D>(obj, std::string(what) + " must be a sequence of (x, y) points [m]");
}

namespace {

// Marks the cells whose value `blocked` accepts; reads the array through its strides, so a
// Fortran-ordered or sliced array works without a copy. Row 0 is y = 0.
template <class T, class Blocked>
Grid fill_grid(const py::array& arr, Blocked blocked) {
  const auto a = py::array_t<T, py::array::forcecast>::ensure(arr);
  const auto h = a.shape(0), w = a.shape(1);
  Grid g{int32_t(w), int32_t(h)};
  auto r = a.template unchecked<2>();
  for (py::ssize_t y = 0; y < h; ++y) {
    for (py::ssize_t x = 0; x < w; ++x) {
      if (blocked(r(y, x), x, y)) g.set_blocked(int32_t(x), int32_t(y), true);
    }
  }
  return g;
}

// A grid from a 2-D array: bool or integer values are blocked when nonzero (or, with a threshold,
// when >= threshold); float values need the threshold, and NaN is refused.
Grid grid_from_numpy(const py::array& arr, std::optional<double> threshold) {
  if (arr.ndim() != 2) throw std::invalid_argument("a grid must be a 2-D array (rows, columns)");
  const auto h = arr.shape(0), w = arr.shape(1);
  if (h < 1 || w < 1 || h * w > Grid::kMaxCells) {
    throw std::invalid_argument("a grid must have 1 .. 2^28 cells, got " + std::to_string(h) + " x " +
                                std::to_string(w));
  }
  if (threshold && !std::isfinite(*threshold))
    throw std::invalid_argument("threshold must be a finite number");
  const char kind = arr.dtype().kind();
  const double th = threshold.value_or(0.0);
  const auto nonzero = [](auto v, py::ssize_t, py::ssize_t) { return v != 0; };
  if (kind == 'b') return fill_grid<bool>(arr, [](bool v, py::ssize_t, py::ssize_t) { return v; });
  if (kind == 'i' && !threshold) return fill_grid<int64_t>(arr, nonzero);
  if (kind == 'u' && !threshold) return fill_grid<uint64_t>(arr, nonzero);
  if (kind == 'f' && !threshold) {
    throw std::invalid_argument(
        "a float array needs threshold= (cells >= threshold are blocked): casting would make 0.9 free");
  }
  if (kind != 'i' && kind != 'u' && kind != 'f') {
    throw py::type_error("a grid array holds bool, integer or float values, got dtype " +
                         std::string(py::str(arr.dtype())));
  }
  return fill_grid<double>(arr, [th](double v, py::ssize_t x, py::ssize_t y) {
    if (std::isnan(v)) {
      throw std::invalid_argument("NaN at row " + std::to_string(y) + ", column " + std::to_string(x) +
                                  ": a cell is blocked or free");
    }
    return v >= th;
  });
}

// A read-only (height, width) view of `data` (row stride `stride` elements) that keeps `owner`
// alive; no copy.
template <class T>
py::array readonly_view(const T* data, int32_t height, int32_t width, size_t stride,
                        const py::object& owner) {
  py::array view(py::dtype::of<T>(), {py::ssize_t(height), py::ssize_t(width)},
                 {py::ssize_t(stride * sizeof(T)), py::ssize_t(sizeof(T))}, data, owner);
  view.attr("flags").attr("writeable") = false;
  return view;
}

// The grid's own bytes (its padding stepped over by the strides): writing would bypass the
// grid's bit rows, hence read-only.
py::array grid_view(const py::object& self) {
  const Grid& g = self.cast<const Grid&>();
  return readonly_view(g.bytes() + g.index(0, 0), g.height(), g.width(), size_t(g.stride()), self);
}

// IndexError "cell (x, y) is outside the map" unless (x, y) lies in a width x height map.
void require_cell(int32_t x, int32_t y, int32_t width, int32_t height) {
  if (x < 0 || y < 0 || x >= width || y >= height) {
    throw py::index_error("cell (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the map");
  }
}

const char* format_name(io::MapFormat f) {
  switch (f) {
    case io::MapFormat::MovingAi:
      return "movingai";
    case io::MapFormat::Ascii:
      return "ascii";
    case io::MapFormat::RosYaml:
      return "ros";
    case io::MapFormat::Npy:
      return "npy";
    case io::MapFormat::Image:
      return "image";
  }
  return "unknown";
}

py::object optional_cell(const std::optional<Cell>& c) {
  return c ? py::object(py::make_tuple(c->x, c->y)) : py::none();
}

void bind_grid(py::module_& m) {
  py::class_<Grid>(m, "Grid",
                   "An occupancy grid: cell (x, y), x to the right, y up; each cell blocked or free")
      .def(py::init<int32_t, int32_t, bool>(), py::arg("width"), py::arg("height"),
           py::arg("all_blocked") = false, "A width x height grid [cells], all free (or all blocked)")
      .def_static("from_numpy", &grid_from_numpy, py::arg("array"), py::arg("threshold") = py::none(),
                  "A grid from a 2-D array (rows, columns), row 0 = y 0 (the bottom row): bool and integer "
                  "cells are blocked when nonzero, or with threshold when >= threshold; float arrays need "
                  "threshold (NaN raises ValueError). Any memory order or slice is read as it is.")
      .def("to_numpy", &grid_view,
           "A read-only (height, width) uint8 view of the grid (1 blocked), row 0 = y 0, without a copy")
      .def_property_readonly("width", &Grid::width, "columns [cells]")
      .def_property_readonly("height", &Grid::height, "rows [cells]")
      .def(
          "blocked",
          [](const Grid& g, int32_t x, int32_t y) { return g.in_bounds(x, y) ? g.blocked(x, y) : true; },
          py::arg("x"), py::arg("y"), "True for a blocked cell and for any cell outside the map")
      .def(
          "set_blocked",
          [](Grid& g, int32_t x, int32_t y, bool value) {
            require_cell(x, y, g.width(), g.height());
            g.set_blocked(x, y, value);
          },
          py::arg("x"), py::arg("y"), py::arg("value") = true,
          "Block (or free) cell (x, y); IndexError outside the map")
      .def("count_blocked", &Grid::count_blocked, "The number of blocked cells")
      .def(
          "__eq__", [](const Grid& a, const Grid& b) { return a == b; }, py::arg("other"),
          "Same size and the same blocked cells")
      .def("__repr__", [](const Grid& g) {
        return "<gridnav.Grid " + std::to_string(g.width()) + " x " + std::to_string(g.height()) + ", " +
               std::to_string(g.count_blocked()) + " blocked>";
      });

  m.def("inflate", &inflate, py::arg("grid"), py::arg("radius_cells"), py::arg("border_is_obstacle") = false,
        "A new grid: every cell whose centre is within radius_cells [cells] of a blocked cell's centre is "
        "blocked (a disc robot's configuration space)");
  m.def("inflate_square", &inflate_square, py::arg("grid"), py::arg("k"),
        py::arg("border_is_obstacle") = false,
        "A new grid: every cell within a (2k+1) x (2k+1) window [cells] of a blocked cell is blocked (BARN's "
        "c-space: k = 2)");
}

void bind_distance_field(py::module_& m) {
  py::class_<DistanceField>(m, "DistanceField",
                            "The exact Euclidean distance [cells] from every cell centre to the nearest "
                            "blocked cell centre (multiply by the resolution for metres)")
      .def(py::init<const Grid&, bool>(), py::arg("grid"), py::arg("border_is_obstacle") = false,
           "Computed in O(cells); with border_is_obstacle the cells just outside the map count as blocked")
      .def_property_readonly("width", &DistanceField::width, "columns [cells]")
      .def_property_readonly("height", &DistanceField::height, "rows [cells]")
      .def_property_readonly("has_obstacle", &DistanceField::has_obstacle,
                             "False when no cell is blocked (every distance is then +inf)")
      .def(
          "distance",
          [](const DistanceField& d, int32_t x, int32_t y) {
            require_cell(x, y, d.width(), d.height());
            return d.distance(x, y);
          },
          py::arg("x"), py::arg("y"),
          "Distance [cells] from the centre of (x, y); IndexError outside the map")
      .def(
          "nearest",
          [](const DistanceField& d, int32_t x, int32_t y) -> py::object {
            require_cell(x, y, d.width(), d.height());
            if (!d.has_obstacle()) return py::none();
            const Cell c = d.nearest(x, y);
            return py::make_tuple(c.x, c.y);
          },
          py::arg("x"), py::arg("y"),
          "A nearest blocked cell (x, y) of (x, y), None when no cell is blocked (with border_is_obstacle it "
          "may lie just outside the map)")
      .def(
          "to_numpy",
          [](const py::object& self) {
            const DistanceField& d = self.cast<const DistanceField&>();
            return readonly_view(d.distances().data(), d.height(), d.width(), size_t(d.width()), self);
          },
          "A read-only (height, width) float32 view of the distances [cells], row 0 = y 0, without a copy");
}

Costmap make_costmap(const Grid& grid, double resolution, double inscribed_radius, double inflation_radius,
                     double cost_scaling_factor, const std::optional<Grid>& unknown, bool inflate_unknown) {
  CostmapParams p;
  p.inscribed_radius = inscribed_radius;
  p.inflation_radius = inflation_radius;
  p.cost_scaling_factor = cost_scaling_factor;
  p.inflate_unknown = inflate_unknown;
  return Costmap(grid, resolution, p, unknown ? &*unknown : nullptr);
}

void bind_costmap(py::module_& m) {
  m.attr("FREE_COST") = kFreeCost;
  m.attr("INSCRIBED_COST") = kInscribedCost;
  m.attr("LETHAL_COST") = kLethalCost;
  m.attr("UNKNOWN_COST") = kUnknownCost;
  py::class_<Costmap, std::shared_ptr<Costmap>>(
      m, "Costmap",
      "nav2's inflation layer on the exact distance field: 254 obstacle, 253 within inscribed_radius [m], "
      "floor(252 exp(-cost_scaling_factor (d - inscribed_radius))) out to inflation_radius [m], 0 beyond; "
      "255 "
      "unknown")
      .def(py::init(&make_costmap), py::arg("grid"), py::arg("resolution") = 1.0,
           py::arg("inscribed_radius") = 0.0, py::arg("inflation_radius") = 0.55,
           py::arg("cost_scaling_factor") = 10.0, py::arg("unknown") = py::none(),
           py::arg("inflate_unknown") = false,
           "Costs of grid's cells (blocked = obstacle) at resolution [m/cell]; unknown: a Grid of the same "
           "size, "
           "its blocked cells unknown (255, unless inflate_unknown gives them an inflation cost); "
           "cost_scaling_factor [1/m]")
      .def_property_readonly("width", &Costmap::width, "columns [cells]")
      .def_property_readonly("height", &Costmap::height, "rows [cells]")
      .def_property_readonly("resolution", &Costmap::resolution, "[m/cell]")
      .def(
          "cost", [](const Costmap& c, int32_t x, int32_t y) { return c.cost(x, y); }, py::arg("x"),
          py::arg("y"), "The cost 0..255 of (x, y); LETHAL_COST outside the map")
      .def("lethal", &Costmap::lethal, py::arg("allow_unknown") = false,
           "The cells a planner may not enter (Grid): cost >= 253, and unknown cells unless allow_unknown")
      .def(
          "to_numpy",
          [](const py::object& self) {
            const Costmap& c = self.cast<const Costmap&>();
            return readonly_view(c.costs().data(), c.height(), c.width(), size_t(c.width()), self);
          },
          "A read-only (height, width) uint8 view of the costs, row 0 = y 0, without a copy");
  m.def(
      "inflation_cost",
      [](double distance, double inscribed_radius, double inflation_radius, double cost_scaling_factor) {
        CostmapParams p;
        p.inscribed_radius = inscribed_radius;
        p.inflation_radius = inflation_radius;
        p.cost_scaling_factor = cost_scaling_factor;
        p.validate();
        return inflation_cost(distance, p);
      },
      py::arg("distance"), py::arg("inscribed_radius") = 0.0, py::arg("inflation_radius") = 0.55,
      py::arg("cost_scaling_factor") = 10.0,
      "The cost of a cell distance [m] from the nearest obstacle centre (the formula Costmap uses)");
}

void bind_maps(py::module_& m) {
  py::class_<io::MapData>(m, "MapData", "A loaded map: the grid (y up), its resolution [m/cell] and origin")
      .def_readonly("grid", &io::MapData::grid, "the occupancy grid (Grid), y up")
      .def_readonly("resolution", &io::MapData::resolution, "[m/cell] (1 for formats that carry none)")
      .def_readonly("has_resolution", &io::MapData::has_resolution,
                    "True when the file gives the resolution (ROS YAML); else resolution is a placeholder 1")
      .def_property_readonly(
          "origin", [](const io::MapData& d) { return py::make_tuple(d.origin.x, d.origin.y, d.origin.yaw); },
          "(x [m], y [m], yaw [rad]) of the lower-left corner of cell (0, 0)")
      .def_readonly("source", &io::MapData::source, "the file it was read from")
      .def_readonly("unknown", &io::MapData::unknown,
                    "the cells the file marks unknown, blocked (Grid; 0 x 0 when the format has none)")
      .def_property_readonly(
          "format", [](const io::MapData& d) { return format_name(d.format); },
          "movingai, ascii, ros, npy or image (a bare PNG or PGM)")
      .def_property_readonly(
          "start", [](const io::MapData& d) { return optional_cell(d.start); },
          "the start cell (x, y) the file marks (ASCII 'S'), else None")
      .def_property_readonly(
          "goal", [](const io::MapData& d) { return optional_cell(d.goal); },
          "the goal cell (x, y) the file marks (ASCII 'G'), else None");
  m.def(
      "load_map",
      [](const std::string& path, std::optional<double> resolution,
         std::optional<std::pair<double, double>> origin, std::optional<double> threshold) {
        io::MapLoadOptions o;
        o.resolution = resolution;
        if (origin) o.origin = Point2D{origin->first, origin->second};
        o.threshold = threshold;
        return io::load_map(path, o);
      },
      py::arg("path"), py::kw_only(), py::arg("resolution") = py::none(), py::arg("origin") = py::none(),
      py::arg("threshold") = py::none(),
      "Read a map, its format chosen by its first bytes, else its name: PNG/PGM, .npy, .map (Moving AI), "
      ".yaml (ROS map_server), else ASCII. resolution [m/cell] and origin (x, y) [m] for a map without "
      "them (not a ROS YAML), threshold for .npy (cells at or above it blocked; a float array needs it). "
      "Raises gridnav.ParseError naming the file and line, ValueError for options the file contradicts");
}

void bind_scen(py::module_& m) {
  py::class_<io::ScenQuery>(m, "ScenQuery", "One query of a Moving AI .scen file")
      .def_readonly("bucket", &io::ScenQuery::bucket, "the query's bucket (its optimal length / 4)")
      .def_readonly("map", &io::ScenQuery::map, "the map column as written (use its base name)")
      .def_readonly("map_width", &io::ScenQuery::map_width, "[cells]")
      .def_readonly("map_height", &io::ScenQuery::map_height, "[cells]")
      .def_property_readonly(
          "start", [](const io::ScenQuery& q) { return py::make_tuple(q.start.x, q.start.y); },
          "(x, y) as the file writes it: y down from the top row")
      .def_property_readonly(
          "goal", [](const io::ScenQuery& q) { return py::make_tuple(q.goal.x, q.goal.y); },
          "(x, y) as the file writes it: y down from the top row")
      .def_property_readonly(
          "start_cell",
          [](const io::ScenQuery& q) {
            const Cell c = io::from_movingai(q.start, q.map_height);
            return py::make_tuple(c.x, c.y);
          },
          "the start as a cell of load_map's grid (y up)")
      .def_property_readonly(
          "goal_cell",
          [](const io::ScenQuery& q) {
            const Cell c = io::from_movingai(q.goal, q.map_height);
            return py::make_tuple(c.x, c.y);
          },
          "the goal as a cell of load_map's grid (y up)")
      .def_readonly("optimal", &io::ScenQuery::optimal, "the optimal octile length [cells]")
      .def_readonly("line", &io::ScenQuery::line, "its line in the file");
  m.def("read_scen", &io::read_scen, py::arg("path"),
        "The queries of a Moving AI .scen file; raises gridnav.ParseError naming the file and line");
  m.def("parse_scen", &io::parse_scen, py::arg("text"), py::arg("name"),
        "The queries of .scen text (`name` is used in errors)");
}

}  // namespace

void bind_grids(py::module_& m) {
  bind_grid(m);
  bind_distance_field(m);
  bind_costmap(m);
  bind_maps(m);
  bind_scen(m);
}

}  // namespace gridnav::python
