// The gridnav Python module (_gridnav; python/gridnav/__init__.py re-exports it): grids to and
// from numpy, map loading, every planner with its statistics, the smoother, one DWA cycle, and a
// whole simulated episode with its trace.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gridnav/config/dwa_params.hpp"
#include "gridnav/config/scenario.hpp"
#include "gridnav/control/dwa.hpp"
#include "gridnav/core/clearance.hpp"
#include "gridnav/core/distance_field.hpp"
#include "gridnav/core/grid.hpp"
#include "gridnav/io/error.hpp"
#include "gridnav/io/map.hpp"
#include "gridnav/plan/planner.hpp"
#include "gridnav/report/trace.hpp"
#include "gridnav/sim/episode.hpp"
#include "gridnav/smooth/smoother.hpp"

namespace py = pybind11;
using namespace gridnav;

namespace {

using Cells = py::array_t<int32_t>;

// A (n, 2) int32 array of cells.
Cells cells_array(const std::vector<Cell>& cells) {
  Cells out({py::ssize_t(cells.size()), py::ssize_t(2)});
  auto a = out.mutable_unchecked<2>();
  for (size_t i = 0; i < cells.size(); ++i) {
    a(py::ssize_t(i), 0) = cells[i].x;
    a(py::ssize_t(i), 1) = cells[i].y;
  }
  return out;
}

// Cells from any (n, 2) integer sequence or array.
std::vector<Cell> cells_from(const py::object& obj, const char* what) {
  const auto a = py::array_t<int64_t, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a || a.ndim() != 2 || (a.shape(1) != 2 && a.shape(0) != 0)) {
    throw std::invalid_argument(std::string(what) + " must be a sequence of (x, y) cells, shape (n, 2)");
  }
  std::vector<Cell> out;
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out.push_back({int32_t(r(i, 0)), int32_t(r(i, 1))});
  return out;
}

// A grid from a 2-D array: nonzero (or True) blocked; row 0 is y = 0, the bottom row.
Grid grid_from_numpy(const py::array& arr) {
  const auto a = py::array_t<uint8_t, py::array::c_style | py::array::forcecast>::ensure(arr);
  if (!a || a.ndim() != 2) throw std::invalid_argument("a grid must be a 2-D array (rows, columns)");
  const auto h = a.shape(0), w = a.shape(1);
  if (h < 1 || w < 1 || h * w > Grid::kMaxCells) {
    throw std::invalid_argument("a grid must have 1 .. 2^28 cells, got " + std::to_string(h) + " x " +
                                std::to_string(w));
  }
  Grid g{int32_t(w), int32_t(h)};
  auto r = a.unchecked<2>();
  for (py::ssize_t y = 0; y < h; ++y) {
    for (py::ssize_t x = 0; x < w; ++x) {
      if (r(y, x) != 0) g.set_blocked(int32_t(x), int32_t(y), true);
    }
  }
  return g;
}

// A read-only (height, width) uint8 view of the grid's own bytes (no copy; the grid's padding
// is stepped over by the strides). It keeps the grid alive.
py::array grid_view(const py::object& self) {
  const Grid& g = self.cast<const Grid&>();
  const uint8_t* first = g.bytes() + g.index(0, 0);
  py::array view(py::dtype::of<uint8_t>(), {py::ssize_t(g.height()), py::ssize_t(g.width())},
                 {py::ssize_t(g.stride()), py::ssize_t(1)}, first, self);
  view.attr("flags").attr("writeable") = false;  // writing would bypass the grid's bit rows
  return view;
}

py::dict stats_dict(const plan::PlanStats& s) {
  py::dict d;
  d["expanded"] = s.expanded;
  d["generated"] = s.generated;
  d["scanned"] = s.scanned;
  d["length"] = s.length;
  d["turns"] = s.turns;
  d["search_us"] = s.search_us;
  d["fallback"] = s.fallback;
  d["searches"] = s.searches;
  return d;
}

// A planner with the grid it searches (the planner keeps a reference to it).
class PyPlanner {
 public:
  PyPlanner(const std::string& name, Grid grid, const plan::PlannerOptions& options)
      : grid_(std::make_shared<Grid>(std::move(grid))), planner_(plan::make_planner(name, *grid_, options)) {}
  std::string name() const { return std::string(planner_->name()); }
  const Grid& grid() const { return *grid_; }
  plan::PlanResult plan(Cell start, Cell goal, bool record_expanded, double time_budget_ms) {
    if (!std::isfinite(time_budget_ms) || time_budget_ms < 0.0) {
      throw std::invalid_argument("time_budget_ms must be a finite number >= 0");
    }
    plan::PlanQuery q;
    q.start = start;
    q.goal = goal;
    q.record_expanded = record_expanded;
    q.time_budget = std::chrono::microseconds(int64_t(time_budget_ms * 1000.0));
    py::gil_scoped_release release;
    return planner_->plan(q);
  }

 private:
  std::shared_ptr<Grid> grid_;
  std::unique_ptr<plan::GlobalPlanner> planner_;
};

// One Python property per row of a parameter table, its docstring the row's help, unit and
// range (so every C++ field has its property).
template <class P>
void add_param_properties(py::class_<P>& cls, const std::vector<Param<P>>& table) {
  for (const Param<P>& f : table) {
    std::string doc = f.help;
    if (*f.unit) doc += std::string(" [") + f.unit + "]";
    if (f.kind == ParamKind::Number || f.kind == ParamKind::Integer) doc += "; valid: " + f.range_text();
    if (f.kind == ParamKind::Choice) doc += std::string("; one of ") + f.choices;
    switch (f.kind) {
      case ParamKind::Number:
        cls.def_property(
            f.name, [f](P& p) { return f.number(p); }, [f](P& p, double v) { f.number(p) = v; }, doc.c_str());
        break;
      case ParamKind::Flag:
        cls.def_property(
            f.name, [f](P& p) { return f.flag(p); }, [f](P& p, bool v) { f.flag(p) = v; }, doc.c_str());
        break;
      case ParamKind::Integer:
        cls.def_property(
            f.name, [f](P& p) { return f.integer(p); }, [f](P& p, int v) { f.integer(p) = v; }, doc.c_str());
        break;
      case ParamKind::Choice:
        cls.def_property(
            f.name, [f](const P& p) { return std::string(f.get_choice(p)); },
            [f](P& p, const std::string& v) { f.set_choice(p, v); }, doc.c_str());
        break;
    }
  }
}

plan::WeightForm weight_of(const std::string& w) { return plan::parse_weight_form(w, "weight"); }

plan::BaseHeuristic heuristic_of(const std::string& h) { return plan::parse_base_heuristic(h, "heuristic"); }

// The smoothed samples as an (n, 5) float array: x, y, yaw, s, curvature.
py::array_t<double> samples_array(const std::vector<smooth::PathSample>& samples) {
  py::array_t<double> out({py::ssize_t(samples.size()), py::ssize_t(5)});
  auto a = out.mutable_unchecked<2>();
  for (size_t i = 0; i < samples.size(); ++i) {
    const auto& p = samples[i];
    const double row[5] = {p.pose.x, p.pose.y, p.pose.yaw, p.s, p.curvature};
    for (int k = 0; k < 5; ++k) a(py::ssize_t(i), k) = row[k];
  }
  return out;
}

// A DWA planner with the clearance map it reads.
class PyDwa {
 public:
  PyDwa(const Grid& grid, double resolution, Point2D origin, const control::DwaParams& params)
      : map_(std::make_shared<ClearanceMap>(grid, resolution, origin, true)),
        dwa_(std::make_unique<control::DwaPlanner>(*map_, params)) {}
  control::DwaResult plan(const control::DwaInput& in) {
    py::gil_scoped_release release;
    return dwa_->plan(in);
  }
  const control::DwaParams& params() const { return dwa_->params(); }

 private:
  std::shared_ptr<ClearanceMap> map_;
  std::unique_ptr<control::DwaPlanner> dwa_;
};

// For a long call with the GIL released: every `cycles` calls, take the GIL and let Python run its
// signal handlers; KeyboardInterrupt (or any exception they raise) then propagates out.
std::function<void()> check_signals_every(int cycles) {
  return [cycles, n = 0]() mutable {
    if (++n % cycles != 0) return;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  };
}

template <class T>
py::array_t<T> array_of(const std::vector<T>& v) {
  py::array_t<T> out(py::ssize_t(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

// The trace's per-step fields as numpy arrays, and the plans as dicts.
py::dict trace_dict(const sim::EpisodeResult& r) {
  const size_t n = r.trace.size();
  std::vector<double> t(n), x(n), y(n), yaw(n), v(n), omega(n), gap(n), sx(n), sy(n);
  std::vector<uint8_t> replanned(n);
  for (size_t i = 0; i < n; ++i) {
    const sim::TraceStep& s = r.trace[i];
    t[i] = s.t;
    x[i] = s.pose.x;
    y[i] = s.pose.y;
    yaw[i] = s.pose.yaw;
    v[i] = s.command.v;
    omega[i] = s.command.omega;
    gap[i] = s.gap;
    sx[i] = s.subgoal.x;
    sy[i] = s.subgoal.y;
    replanned[i] = s.replanned;
  }
  py::dict d;
  d["t"] = array_of(t);
  d["x"] = array_of(x);
  d["y"] = array_of(y);
  d["yaw"] = array_of(yaw);
  d["v"] = array_of(v);
  d["omega"] = array_of(omega);
  d["gap"] = array_of(gap);
  d["subgoal_x"] = array_of(sx);
  d["subgoal_y"] = array_of(sy);
  d["replanned"] = array_of(replanned).attr("astype")("bool");
  py::list plans;
  for (const sim::PlanRecord& p : r.plans) {
    py::dict e;
    e["t"] = p.t;
    e["reason"] = p.reason;
    e["found"] = p.found;
    e["jump_points"] = cells_array(p.jump_points);
    py::array_t<double> ref({py::ssize_t(p.reference.size()), py::ssize_t(2)});
    auto a = ref.mutable_unchecked<2>();
    for (size_t i = 0; i < p.reference.size(); ++i) {
      a(py::ssize_t(i), 0) = p.reference[i].x;
      a(py::ssize_t(i), 1) = p.reference[i].y;
    }
    e["reference"] = ref;
    e["expanded"] = cells_array(p.expanded);
    plans.append(e);
  }
  d["plans"] = plans;
  return d;
}

// The summary as the command line prints it (`gridnav simulate --json`): the same keys.
py::dict summary_dict(const sim::EpisodeResult& r) {
  return py::module_::import("json").attr("loads")(report::summary_json(r));
}

// A navigator with the scenario whose world it senses (the navigator keeps references to it).
struct PyNavigator {
  explicit PyNavigator(const config::Scenario& s)
      : scenario(std::make_shared<config::Scenario>(s)),
        nav(std::make_unique<sim::Navigator>(scenario->world, scenario->navigator)),
        sensor(std::make_unique<sim::Sensor>(
            scenario->world,
            scenario->navigator.sensor(scenario->episode.sensor_noise, scenario->episode.seed))) {}
  std::shared_ptr<config::Scenario> scenario;
  std::unique_ptr<sim::Navigator> nav;
  std::unique_ptr<sim::Sensor> sensor;  // the simulator's: the navigator gets its observations
};

}  // namespace

PYBIND11_MODULE(_gridnav, m) {
  m.doc() =
      "gridnav: grid planners (A*, JPS, the paper's improved JPS), B-spline smoothing, DWA and the hybrid "
      "navigator on occupancy grids";

  // io::ParseError -> gridnav.ParseError (a ValueError) with file, line and message.
  static py::exception<io::ParseError> parse_error(m, "ParseError", PyExc_ValueError);
  // pybind11's translator type takes the pointer by value.
  py::register_exception_translator([](std::exception_ptr p) {  // NOLINT(performance-unnecessary-value-param)
    try {
      if (p) std::rethrow_exception(p);
    } catch (const io::ParseError& e) {
      py::object type = py::reinterpret_borrow<py::object>(parse_error.ptr());
      py::object err = type(e.what());
      err.attr("file") = e.file();
      err.attr("line") = e.line();
      err.attr("message") = e.message();
      PyErr_SetObject(parse_error.ptr(), err.ptr());
    }
  });

  py::class_<Grid>(m, "Grid", "An occupancy grid: cell (x, y), x to the right, y up; blocked or free")
      .def(py::init<int32_t, int32_t, bool>(), py::arg("width"), py::arg("height"),
           py::arg("all_blocked") = false)
      .def_static(
          "from_numpy", &grid_from_numpy, py::arg("array"),
          "A grid from a 2-D array (rows, columns): nonzero is blocked; row 0 is y = 0 (the bottom row)")
      .def("to_numpy", &grid_view,
           "A read-only (height, width) uint8 view of the grid (1 blocked), row 0 = y 0, without a copy")
      .def_property_readonly("width", &Grid::width)
      .def_property_readonly("height", &Grid::height)
      .def(
          "blocked",
          [](const Grid& g, int32_t x, int32_t y) { return g.in_bounds(x, y) ? g.blocked(x, y) : true; },
          py::arg("x"), py::arg("y"), "True for a blocked cell and for any cell outside the map")
      .def(
          "set_blocked",
          [](Grid& g, int32_t x, int32_t y, bool value) {
            if (!g.in_bounds(x, y))
              throw py::index_error("cell (" + std::to_string(x) + ", " + std::to_string(y) +
                                    ") is outside the map");
            g.set_blocked(x, y, value);
          },
          py::arg("x"), py::arg("y"), py::arg("value") = true)
      .def("count_blocked", &Grid::count_blocked)
      .def("__eq__", [](const Grid& a, const Grid& b) { return a == b; })
      .def("__repr__", [](const Grid& g) {
        return "<gridnav.Grid " + std::to_string(g.width()) + " x " + std::to_string(g.height()) + ", " +
               std::to_string(g.count_blocked()) + " blocked>";
      });

  m.def("inflate", &inflate, py::arg("grid"), py::arg("radius_cells"), py::arg("border_is_obstacle") = false,
        "Block every cell whose centre is within radius_cells of a blocked cell's centre");
  m.def("inflate_square", &inflate_square, py::arg("grid"), py::arg("k"),
        py::arg("border_is_obstacle") = false,
        "Block every cell within a (2k+1) x (2k+1) window of a blocked cell (BARN's c-space: k = 2)");

  py::class_<io::MapData>(m, "MapData", "A loaded map: the grid (y up), its resolution [m/cell] and origin")
      .def_readonly("grid", &io::MapData::grid)
      .def_readonly("resolution", &io::MapData::resolution)
      .def_property_readonly(
          "origin", [](const io::MapData& d) { return py::make_tuple(d.origin.x, d.origin.y, d.origin.yaw); })
      .def_readonly("source", &io::MapData::source)
      .def_property_readonly("format",
                             [](const io::MapData& d) {
                               switch (d.format) {
                                 case io::MapFormat::MovingAi:
                                   return "movingai";
                                 case io::MapFormat::Ascii:
                                   return "ascii";
                                 case io::MapFormat::RosYaml:
                                   return "ros";
                                 case io::MapFormat::Npy:
                                   return "npy";
                               }
                               return "unknown";
                             })
      .def_property_readonly("start",
                             [](const io::MapData& d) -> py::object {
                               return d.start ? py::object(py::make_tuple(d.start->x, d.start->y))
                                              : py::none();
                             })
      .def_property_readonly("goal", [](const io::MapData& d) -> py::object {
        return d.goal ? py::object(py::make_tuple(d.goal->x, d.goal->y)) : py::none();
      });
  m.def("load_map", &io::load_map, py::arg("path"),
        "Read a map by its extension: .map (Moving AI), .yaml (ROS map_server), .npy, else ASCII. Raises "
        "gridnav.ParseError naming the file and line");

  // ---- planners ----
  py::class_<plan::PlanResult>(m, "PlanResult")
      .def_property_readonly("status",
                             [](const plan::PlanResult& r) { return std::string(plan::to_string(r.status)); })
      .def_property_readonly("ok", &plan::PlanResult::ok)
      .def_property_readonly(
          "waypoints", [](const plan::PlanResult& r) { return cells_array(r.waypoints); },
          "(n, 2) int32: the turning points (for JPS the jump points), start to goal")
      .def_property_readonly(
          "cells", [](const plan::PlanResult& r) { return cells_array(r.cells); },
          "(n, 2) int32: every cell of the path")
      .def_property_readonly(
          "expanded", [](const plan::PlanResult& r) { return cells_array(r.expanded_cells); },
          "(n, 2) int32: the expanded nodes in order (with record_expanded=True)")
      .def_property_readonly(
          "stats", [](const plan::PlanResult& r) { return stats_dict(r.stats); },
          "expanded, generated, scanned, length [cells], turns, search_us, fallback, searches")
      .def_property_readonly("length", [](const plan::PlanResult& r) { return r.stats.length; })
      .def("__repr__", [](const plan::PlanResult& r) {
        return "<gridnav.PlanResult " + std::string(plan::to_string(r.status)) + ", length " +
               std::to_string(r.stats.length) + ", " + std::to_string(r.stats.expanded) + " expanded>";
      });

  py::class_<PyPlanner>(m, "Planner", "A global planner bound to (a copy of) a grid")
      .def(py::init([](const std::string& name, const Grid& grid, bool pruning, const std::string& weight,
                       const std::string& heuristic, bool reopen, bool fallback, double turn_penalty) {
             plan::PlannerOptions o;
             o.improved.quadrant_pruning = pruning;
             o.improved.weight = weight_of(weight);
             o.improved.heuristic = heuristic_of(heuristic);
             o.improved.reopen = reopen;
             o.improved.fallback = fallback;
             o.bijps.fallback = fallback;
             if (!std::isfinite(turn_penalty) || turn_penalty < 0.0) {
               throw std::invalid_argument("turn_penalty must be a finite number >= 0 [cells]");
             }
             o.bijps.turn_penalty = turn_penalty;
             return PyPlanner(name, grid, o);
           }),
           py::arg("name"), py::arg("grid"), py::arg("pruning") = true, py::arg("weight") = "one-plus-sine",
           py::arg("heuristic") = "euclidean", py::arg("reopen") = true, py::arg("fallback") = true,
           py::arg("turn_penalty") = 0.5,
           "name: dijkstra, astar, jps, jps-improved or bijps; the other options are jps-improved's (and "
           "bijps's turn_penalty [cells] and fallback)")
      .def_property_readonly("name", &PyPlanner::name)
      .def(
          "plan",
          [](PyPlanner& p, std::pair<int32_t, int32_t> start, std::pair<int32_t, int32_t> goal,
             bool record_expanded, double time_budget_ms) {
            return p.plan({start.first, start.second}, {goal.first, goal.second}, record_expanded,
                          time_budget_ms);
          },
          py::arg("start"), py::arg("goal"), py::arg("record_expanded") = false,
          py::arg("time_budget_ms") = 0.0,
          "Plan from start (x, y) to goal (x, y); never raises for a query: see PlanResult.status");
  m.def("planner_names", &plan::planner_names);
  m.def(
      "path_length", [](const py::object& cells) { return plan::path_length(cells_from(cells, "cells")); },
      py::arg("cells"), "Length [cells] of a path of 8-connected cells");

  // ---- smoothing ----
  py::class_<smooth::SmoothResult>(m, "SmoothResult")
      .def_property_readonly(
          "samples", [](const smooth::SmoothResult& r) { return samples_array(r.samples); },
          "(n, 5): x [m], y [m], yaw [rad], s [m], curvature [1/m]")
      .def_readonly("fallback", &smooth::SmoothResult::fallback)
      .def_readonly("length", &smooth::SmoothResult::length)
      .def_readonly("polyline_length", &smooth::SmoothResult::polyline_length)
      .def_readonly("length_increase", &smooth::SmoothResult::length_increase)
      .def_readonly("max_curvature", &smooth::SmoothResult::max_curvature)
      .def_readonly("min_clearance", &smooth::SmoothResult::min_clearance)
      .def_readonly("repaired", &smooth::SmoothResult::repaired);
  m.def(
      "smooth_path",
      [](const py::object& waypoints, const Grid& grid, double resolution, std::pair<double, double> origin,
         double radius, double sample_spacing, double densify) {
        const std::vector<Cell> w = cells_from(waypoints, "waypoints");
        const ClearanceMap map(grid, resolution, {origin.first, origin.second});
        smooth::SmoothOptions o;
        o.radius = radius;
        o.sample_spacing = sample_spacing;
        o.densify = densify;
        py::gil_scoped_release release;
        return smooth::smooth_path(w, map, o);
      },
      py::arg("waypoints"), py::arg("grid"), py::arg("resolution") = 1.0,
      py::arg("origin") = std::pair{0.0, 0.0}, py::arg("radius") = 0.0, py::arg("sample_spacing") = 0.5,
      py::arg("densify") = 2.0,
      "A clamped cubic B-spline through the waypoints (cells) that keeps `radius` [m] from every blocked "
      "cell's centre, resampled every sample_spacing [m]");

  // ---- DWA ----
  py::class_<control::RobotParams> robot(m, "RobotParams",
                                         "The robot: a disc with velocity and acceleration limits");
  robot.def(py::init<>());
  add_param_properties(robot, control::robot_param_table());
  py::class_<control::DwaParams> dwa(m, "DwaParams",
                                     "DWA parameters; DwaParams.preset('classic'|'improved'|'paper')");
  dwa.def(py::init<>())
      .def_static(
          "preset", [](const std::string& name) { return config::dwa_preset(name); }, py::arg("name"))
      .def_readwrite("robot", &control::DwaParams::robot, "the robot (RobotParams)")
      .def("validate", &control::DwaParams::validate,
           "Raises ValueError naming the first parameter out of its range (NaN included)");
  add_param_properties(dwa, control::dwa_param_table());
  py::class_<sim::NavigatorParams> navigator(m, "NavigatorParams",
                                             "The navigator's settings (a scenario's navigator: mapping)");
  navigator.def(py::init<>())
      .def_readwrite("planner", &sim::NavigatorParams::planner, "the global planner's name")
      .def_readwrite("dwa", &sim::NavigatorParams::dwa, "the local planner (DwaParams)")
      .def("validate", &sim::NavigatorParams::validate,
           "Raises ValueError naming the first parameter out of its range (NaN included)");
  add_param_properties(navigator, sim::navigator_param_table());
  py::class_<control::MovingObstacle>(m, "MovingObstacle")
      .def(py::init([](std::pair<double, double> position, std::pair<double, double> velocity, double radius,
                       std::optional<std::pair<double, double>> half_extent) {
             control::MovingObstacle o;
             o.position = {position.first, position.second};
             o.velocity = {velocity.first, velocity.second};
             o.radius = radius;
             if (half_extent) {
               o.box = true;
               o.half_extent = {half_extent->first, half_extent->second};
             }
             return o;
           }),
           py::arg("position"), py::arg("velocity") = std::pair{0.0, 0.0}, py::arg("radius") = 0.5,
           py::arg("half_extent") = py::none(),
           "A disc of `radius` [m], or with half_extent (hx, hy) [m] an axis-aligned box, at position [m] "
           "moving at velocity [m/s]");
  py::class_<PyDwa>(m, "DwaPlanner", "One DWA planner on a static map (the map edge counts as an obstacle)")
      .def(py::init([](const Grid& grid, double resolution, std::pair<double, double> origin,
                       const control::DwaParams& params) {
             return PyDwa(grid, resolution, {origin.first, origin.second}, params);
           }),
           py::arg("grid"), py::arg("resolution") = 1.0, py::arg("origin") = std::pair{0.0, 0.0},
           py::arg("params") = control::DwaParams::improved())
      .def(
          "plan",
          [](PyDwa& d, std::tuple<double, double, double> pose, std::pair<double, double> velocity,
             std::pair<double, double> goal, std::optional<std::pair<double, double>> subgoal,
             const std::vector<control::MovingObstacle>& movers) {
            control::DwaInput in;
            in.pose = {std::get<0>(pose), std::get<1>(pose), std::get<2>(pose)};
            in.velocity = {velocity.first, velocity.second};
            in.goal = {goal.first, goal.second};
            in.subgoal = subgoal ? Point2D{subgoal->first, subgoal->second} : in.goal;
            in.movers = movers;
            const control::DwaResult r = d.plan(in);
            py::dict out;
            out["ok"] = r.status == control::DwaResult::Status::Ok;
            out["evasive"] = r.status == control::DwaResult::Status::Evasive;
            out["command"] = py::make_tuple(r.command.v, r.command.omega);
            out["best"] = r.best;
            py::array_t<double> samples({py::ssize_t(r.samples.size()), py::ssize_t(2)});
            auto a = samples.mutable_unchecked<2>();
            for (size_t i = 0; i < r.samples.size(); ++i) {
              a(py::ssize_t(i), 0) = r.samples[i].v;
              a(py::ssize_t(i), 1) = r.samples[i].omega;
            }
            out["samples"] = samples;
            out["admissible"] = array_of(r.admissible).attr("astype")("bool");
            out["score"] = array_of(r.score);
            out["min_gap"] = array_of(r.min_gap);
            out["mover_contact"] = array_of(r.mover_contact);
            py::list verdicts;
            for (const control::RolloutVerdict v : r.verdict) verdicts.append(control::to_string(v));
            out["verdict"] = verdicts;
            py::dict critics;
            for (const auto& c : r.critics) {
              critics[py::str(c.name)] = py::make_tuple(c.weight, array_of(c.raw), array_of(c.normalized));
            }
            out["critics"] = critics;
            out["lambda"] = r.lambda;
            out["admissible_count"] = r.admissible_count;
            return out;
          },
          py::arg("pose"), py::arg("velocity"), py::arg("goal"), py::arg("subgoal") = py::none(),
          py::arg("movers") = std::vector<control::MovingObstacle>{},
          "One control cycle from pose (x, y, yaw) at velocity (v, omega): a dict with ok, evasive, command "
          "(v, omega), best, samples (n, 2), admissible, verdict (why each rollout is or is not admissible), "
          "score, min_gap, mover_contact [s], critics {name: (weight, raw, normalized)}");

  // ---- scenarios and episodes ----
  py::class_<config::Scenario>(m, "Scenario",
                               "A world, an episode (start, goal, limits) and the navigator settings")
      .def_readonly("name", &config::Scenario::name)
      .def_property_readonly("truth", [](const config::Scenario& s) { return s.world.truth; })
      .def_property_readonly("known", [](const config::Scenario& s) { return s.world.known; })
      .def_property_readonly("resolution", [](const config::Scenario& s) { return s.world.resolution; })
      .def_property_readonly("start",
                             [](const config::Scenario& s) {
                               return py::make_tuple(s.episode.start.x, s.episode.start.y,
                                                     s.episode.start.yaw);
                             })
      .def_property_readonly(
          "goal",
          [](const config::Scenario& s) { return py::make_tuple(s.episode.goal.x, s.episode.goal.y); })
      .def_property_readonly("movers", [](const config::Scenario& s) { return s.world.movers.size(); })
      .def_readwrite("navigator", &config::Scenario::navigator, "the navigator's settings (NavigatorParams)");
  m.def("read_scenario", &config::read_scenario, py::arg("path"),
        "Read a scenario YAML file; raises gridnav.ParseError naming the file, line and key");
  m.def("parse_scenario", &config::parse_scenario, py::arg("yaml"), py::arg("name"),
        "A scenario from YAML text (its map path is relative to the current directory)");

  py::class_<sim::EpisodeResult>(m, "EpisodeResult")
      .def_property_readonly("summary", &summary_dict,
                             "success, collision, timeout, no_path, time_s, path_length [m], min_clearance "
                             "[m], time_below_safe_s, replans, steps, cycle times [us]")
      .def_property_readonly(
          "trace", &trace_dict,
          "per step numpy arrays t, x, y, yaw, v, omega, gap, subgoal_x, subgoal_y, replanned; plans: a list "
          "of dicts (t, reason, found, jump_points, reference, expanded)")
      .def_readonly("success", &sim::EpisodeResult::success)
      .def_readonly("collision", &sim::EpisodeResult::collision);
  // The navigator cycle by cycle, for a user's own loop (run_episode runs the whole episode).
  py::class_<sim::NavigatorStep>(m, "NavigatorStep")
      .def_property_readonly(
          "command", [](const sim::NavigatorStep& s) { return py::make_tuple(s.command.v, s.command.omega); },
          "(v [m/s], omega [rad/s])")
      .def_property_readonly(
          "subgoal", [](const sim::NavigatorStep& s) { return py::make_tuple(s.subgoal.x, s.subgoal.y); })
      .def_readonly("replanned", &sim::NavigatorStep::replanned)
      .def_property_readonly(
          "replan_reason",
          [](const sim::NavigatorStep& s) { return std::string(sim::to_string(s.replan_reason)); })
      .def_readonly("no_admissible", &sim::NavigatorStep::no_admissible)
      .def_readonly("no_path", &sim::NavigatorStep::no_path)
      .def_readonly("evasive", &sim::NavigatorStep::evasive)
      .def_readonly("holding", &sim::NavigatorStep::holding)
      .def_property_readonly(
          "tracked",
          [](const sim::NavigatorStep& s) {
            py::array_t<double> a({py::ssize_t(s.movers.size()), py::ssize_t(4)});
            auto v = a.mutable_unchecked<2>();
            for (size_t i = 0; i < s.movers.size(); ++i) {
              const auto& o = s.movers[i];
              v(py::ssize_t(i), 0) = o.position.x;
              v(py::ssize_t(i), 1) = o.position.y;
              v(py::ssize_t(i), 2) = o.velocity.x;
              v(py::ssize_t(i), 3) = o.velocity.y;
            }
            return a;
          },
          "(n, 4): the movers as the navigator tracks them, x, y, vx, vy (from its sensor, not the world)")
      .def_property_readonly("revealed", [](const sim::NavigatorStep& s) { return cells_array(s.revealed); });
  py::class_<PyNavigator>(m, "Navigator", "The hybrid navigator (Algorithm 1) in a scenario's world")
      .def(py::init([](const config::Scenario& s) { return PyNavigator(s); }), py::arg("scenario"))
      .def(
          "start",
          [](PyNavigator& n, std::tuple<double, double, double> pose, std::pair<double, double> goal) {
            return n.nav->start({std::get<0>(pose), std::get<1>(pose), std::get<2>(pose)},
                                {goal.first, goal.second});
          },
          py::arg("pose"), py::arg("goal"), "Plan the first path; False when there is none")
      .def(
          "step",
          [](PyNavigator& n, std::tuple<double, double, double> pose, std::pair<double, double> velocity,
             double t) {
            const Pose2D p{std::get<0>(pose), std::get<1>(pose), std::get<2>(pose)};
            return n.nav->step(n.sensor->observe({p.x, p.y}, t), p, {velocity.first, velocity.second});
          },
          py::arg("pose"), py::arg("velocity"), py::arg("t"),
          "One control cycle at time t [s]: the scenario's sensor observes, the navigator runs DWA and "
          "maybe replans")
      .def_property_readonly("jump_points",
                             [](const PyNavigator& n) { return cells_array(n.nav->jump_points()); })
      .def_property_readonly(
          "reference", [](const PyNavigator& n) { return samples_array(n.nav->reference()); },
          "(n, 5): the smoothed path x, y, yaw, s, curvature")
      .def_property_readonly("replans", [](const PyNavigator& n) { return n.nav->replans(); });

  m.def(
      "run_episode",
      [](const config::Scenario& s, bool record_search) {
        sim::EpisodeSpec spec = s.episode;
        spec.record_trace = true;
        spec.record_search = record_search;
        const auto interrupt = check_signals_every(50);  // Ctrl-C stops a long episode
        py::gil_scoped_release release;
        return sim::run_episode(s.world, spec, s.navigator, interrupt);
      },
      py::arg("scenario"), py::arg("record_search") = false,
      "Run the navigator through the scenario; the result holds the summary and the trace");
  m.def(
      "trace_json",
      [](const config::Scenario& s, const sim::EpisodeResult& r) { return report::trace_json(s, r); },
      py::arg("scenario"), py::arg("result"),
      "The trace as gridnav-trace-1 JSON (what gridnav render reads)");
}
