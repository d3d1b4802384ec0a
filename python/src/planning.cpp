// The global planners with their statistics, and the B-spline smoother.
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <string>

#include "bindings.hpp"
#include "gridnav/core/clearance.hpp"
#include "gridnav/core/costmap.hpp"
#include "gridnav/core/grid.hpp"
#include "gridnav/core/path_poses.hpp"
#include "gridnav/io/path_formats.hpp"
#include "gridnav/plan/planner.hpp"
#include "gridnav/smooth/smoother.hpp"

namespace gridnav::python {

namespace {

py::dict stats_dict(const plan::PlanStats& s) {
  py::dict d;
  d["expanded"] = s.expanded;
  d["generated"] = s.generated;
  d["scanned"] = s.scanned;
  d["length"] = s.length;
  d["turns"] = s.turns;
  d["search_us"] = s.search_us;
  d["preprocess_us"] = s.preprocess_us;
  d["preprocess_bytes"] = s.preprocess_bytes;
  d["fallback"] = s.fallback;
  d["searches"] = s.searches;
  d["cost"] = s.cost;
  return d;
}

// A planner with the grid it searches (the planner keeps a reference to it).
// With a costmap the planner keeps it alive too.
class PyPlanner {
 public:
  PyPlanner(const std::string& name, Grid grid, plan::PlannerOptions options,
            std::shared_ptr<const Costmap> costmap)
      : grid_(std::make_shared<Grid>(std::move(grid))), costmap_(std::move(costmap)) {
    options.cost.costmap = costmap_.get();
    planner_ = plan::make_planner(name, *grid_, options);
  }
  std::string name() const { return std::string(planner_->name()); }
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
  std::shared_ptr<const Costmap> costmap_;
  std::unique_ptr<plan::GlobalPlanner> planner_;
};

PyPlanner make_planner(const std::string& name, const Grid& grid, bool pruning, const std::string& weight,
                       const std::string& heuristic, bool reopen, bool fallback, double turn_penalty,
                       std::shared_ptr<const Costmap> costmap, double cost_multiplier) {
  plan::PlannerOptions o;
  o.improved.quadrant_pruning = pruning;
  o.improved.weight = plan::parse_weight_form(weight, "weight");
  o.improved.heuristic = plan::parse_base_heuristic(heuristic, "heuristic");
  o.improved.reopen = reopen;
  o.improved.fallback = fallback;
  o.bijps.fallback = fallback;
  set_turn_penalty(o, turn_penalty);
  o.cost.travel_multiplier = cost_multiplier;
  return PyPlanner(name, grid, o, std::move(costmap));
}

void bind_plan_result(py::module_& m) {
  py::class_<plan::PlanResult>(m, "PlanResult", "A planner's answer: a status, the path and its statistics")
      .def_property_readonly(
          "status", [](const plan::PlanResult& r) { return std::string(plan::to_string(r.status)); },
          "ok, start_out_of_bounds, goal_out_of_bounds, start_occupied, goal_occupied, no_path, timeout or "
          "cancelled")
      .def_property_readonly("ok", &plan::PlanResult::ok, "True when a path was found")
      .def_property_readonly(
          "waypoints", [](const plan::PlanResult& r) { return cells_array(r.waypoints); },
          "(n, 2) int32: the turning points (for JPS the jump points), start to goal [cells]")
      .def_property_readonly(
          "cells", [](const plan::PlanResult& r) { return cells_array(r.cells); },
          "(n, 2) int32: every cell of the path, 8-connected [cells]")
      .def_property_readonly(
          "expanded", [](const plan::PlanResult& r) { return cells_array(r.expanded_cells); },
          "(n, 2) int32: the expanded nodes in order (with record_expanded=True)")
      .def_property_readonly(
          "stats", [](const plan::PlanResult& r) { return stats_dict(r.stats); },
          "expanded, generated, scanned, length [cells], turns, search_us [us], preprocess_us [us] and "
          "preprocess_bytes (jps-plus, jps2-plus: the jump table, subgoal: the subgoal graph built before "
          "this query), fallback, searches, cost "
          "(the length, or with a costmap the weighted cost)")
      .def_property_readonly(
          "length", [](const plan::PlanResult& r) { return r.stats.length; }, "the path's length [cells]")
      .def("__repr__", [](const plan::PlanResult& r) {
        return "<gridnav.PlanResult " + std::string(plan::to_string(r.status)) + ", length " +
               std::to_string(r.stats.length) + ", " + std::to_string(r.stats.expanded) + " expanded>";
      });
}

void bind_planner(py::module_& m) {
  py::class_<PyPlanner>(m, "Planner", "A global planner bound to (a copy of) a grid")
      .def(py::init(&make_planner), py::arg("name"), py::arg("grid"), py::arg("pruning") = true,
           py::arg("weight") = "one-plus-sine", py::arg("heuristic") = "euclidean", py::arg("reopen") = true,
           py::arg("fallback") = true, py::arg("turn_penalty") = 0.5, py::arg("costmap") = py::none(),
           py::arg("cost_multiplier") = 2.0,
           "name: one of planner_names() (dijkstra, astar, jps, jps-improved, bijps, jps-plus, jps2, "
           "jps2-plus, subgoal); the other "
           "options are "
           "jps-improved's (and bijps's turn_penalty [cells] and fallback); with a costmap (of the grid's "
           "size) "
           "astar and dijkstra make a move of length L onto a cell of cost c cost L (1 + cost_multiplier "
           "min(c, 252) / 252), JPS keeps to the grid's cells (give it costmap.lethal())")
      .def(py::init([](const std::string& name, const Grid& grid, const plan::PlannerOptions& options,
                       std::shared_ptr<const Costmap> costmap) {
             return PyPlanner(name, grid, options, std::move(costmap));
           }),
           py::arg("name"), py::arg("grid"), py::arg("options"), py::arg("costmap") = py::none(),
           "A planner with its options as a PlannerOptions (a NavigatorParams' planner_options, say)")
      .def_property_readonly("name", &PyPlanner::name, "the planner's name")
      .def(
          "plan",
          [](PyPlanner& p, std::pair<int32_t, int32_t> start, std::pair<int32_t, int32_t> goal,
             bool record_expanded, double time_budget_ms) {
            return p.plan({start.first, start.second}, {goal.first, goal.second}, record_expanded,
                          time_budget_ms);
          },
          py::arg("start"), py::arg("goal"), py::arg("record_expanded") = false,
          py::arg("time_budget_ms") = 0.0,
          "Plan from start (x, y) to goal (x, y) [cells], within time_budget_ms [ms] (0: none); never raises "
          "for a query: see PlanResult.status");
  m.def("planner_names", &plan::planner_names, "The names Planner takes");
  m.def(
      "path_length", [](const py::object& cells) { return plan::path_length(cells_from(cells, "cells")); },
      py::arg("cells"), "Length [cells] of a path of 8-connected cells, shape (n, 2)");
}

// Poses from an (n, 3) number sequence or array: x [m], y [m], yaw [rad].
std::vector<Pose2D> poses_from(const py::object& obj) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a || a.ndim() != 2 || a.shape(1) != 3) {
    if (a && a.ndim() == 2 && a.shape(0) == 0) return {};
    throw py::value_error("poses: expected an (n, 3) array of x [m], y [m], yaw [rad]");
  }
  std::vector<Pose2D> out;
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) out.push_back({r(i, 0), r(i, 1), r(i, 2)});
  return out;
}

py::array_t<double> poses_array(const std::vector<Pose2D>& poses) {
  py::array_t<double> out({py::ssize_t(poses.size()), py::ssize_t(3)});
  auto a = out.mutable_unchecked<2>();
  for (size_t i = 0; i < poses.size(); ++i) {
    a(py::ssize_t(i), 0) = poses[i].x;
    a(py::ssize_t(i), 1) = poses[i].y;
    a(py::ssize_t(i), 2) = poses[i].yaw;
  }
  return out;
}

void bind_path_formats(py::module_& m) {
  m.def(
      "cell_path_poses",
      [](const py::object& cells, double resolution, std::pair<double, double> origin) {
        if (!std::isfinite(resolution) || !(resolution > 0.0))
          throw py::value_error("resolution must be a finite number > 0 [m/cell]");
        if (!std::isfinite(origin.first) || !std::isfinite(origin.second))
          throw py::value_error("origin must be finite [m]");
        return poses_array(cell_path_poses(cells_from(cells, "cells"), point_of(origin), resolution));
      },
      py::arg("cells"), py::arg("resolution") = 1.0, py::arg("origin") = std::pair{0.0, 0.0},
      "(n, 3) poses [m, m, rad] of a path of cells (n, 2): each cell's centre in the map frame "
      "(resolution [m/cell], origin (x, y) [m]) heading to the next cell, the last keeping the heading "
      "before it (what `gridnav plan --csv` writes for an unsmoothed path)");
  m.def(
      "nav_path_json",
      [](const py::object& poses, const std::string& frame_id) {
        return io::nav_path_json(poses_from(poses), frame_id);
      },
      py::arg("poses"), py::arg("frame_id") = "map",
      "The poses (n, 3) as a ROS nav_msgs/Path in JSON (`gridnav plan --format nav-path`): each a "
      "geometry_msgs/PoseStamped with header.frame_id, z = 0 and the yaw as a quaternion about z; "
      "ValueError on a pose that is not finite");
  m.def(
      "write_poses_csv",
      [](const std::string& path, const py::object& poses) { io::write_poses_csv(path, poses_from(poses)); },
      py::arg("path"), py::arg("poses"),
      "Writes the poses (n, 3) as `x,y,yaw` CSV (`gridnav plan --csv`), 17 significant digits, whole or "
      "not at all (a failed write leaves the old file and raises)");
}

void bind_smoothing(py::module_& m) {
  py::class_<smooth::SmoothResult>(m, "SmoothResult",
                                   "A smoothed path: the B-spline's samples and its figures")
      .def_property_readonly(
          "samples", [](const smooth::SmoothResult& r) { return samples_array(r.samples); },
          "(n, 5): x [m], y [m], yaw [rad], s [m], curvature [1/m]")
      .def_property_readonly(
          "control", [](const smooth::SmoothResult& r) { return points_array(r.control); },
          "(n, 2): the control points finally used [m] (interpolating: solved for)")
      .def_property_readonly(
          "through", [](const smooth::SmoothResult& r) { return points_array(r.through); },
          "(n, 2): the points the curve was fitted to, the control polygon [m] (interpolating: it passes "
          "through them)")
      .def_readonly("fallback", &smooth::SmoothResult::fallback,
                    "True: the curve could not be kept clear; the samples follow the polyline")
      .def_readonly("length", &smooth::SmoothResult::length, "[m] of the curve (of the polyline on fallback)")
      .def_readonly("polyline_length", &smooth::SmoothResult::polyline_length, "[m] of the waypoint polyline")
      .def_readonly("length_increase", &smooth::SmoothResult::length_increase, "length / polyline_length - 1")
      .def_readonly("max_curvature", &smooth::SmoothResult::max_curvature, "[1/m], absolute")
      .def_readonly("min_clearance", &smooth::SmoothResult::min_clearance,
                    "[m] least clearance of the curve (a certified lower bound)")
      .def_readonly("repaired", &smooth::SmoothResult::repaired, "corners tightened to keep the clearance");
  m.def(
      "smooth_path",
      [](const py::object& waypoints, const Grid& grid, double resolution, std::pair<double, double> origin,
         double radius, double sample_spacing, double densify, double keep_path_clearance,
         const std::string& spline) {
        const std::vector<Cell> w = cells_from(waypoints, "waypoints");
        const ClearanceMap map(grid, resolution, point_of(origin));
        smooth::SmoothOptions o;
        o.radius = radius;
        o.sample_spacing = sample_spacing;
        o.densify = densify;
        o.keep_path_clearance = keep_path_clearance;
        o.spline = smooth::parse_spline_kind(spline);
        py::gil_scoped_release release;
        return smooth::smooth_path(w, map, o);
      },
      py::arg("waypoints"), py::arg("grid"), py::arg("resolution") = 1.0,
      py::arg("origin") = std::pair{0.0, 0.0}, py::arg("radius") = 0.0, py::arg("sample_spacing") = 0.5,
      py::arg("densify") = 2.0, py::arg("keep_path_clearance") = 0.0, py::arg("spline") = "approximate",
      "A clamped cubic B-spline through the waypoints (cells) that keeps radius [m] from every blocked "
      "cell's "
      "centre, resampled every sample_spacing [m]; resolution [m/cell], origin (x, y) [m], densify [cells]; "
      "keep_path_clearance [m] > 0: also the polyline's own least clearance, up to that (a costmap's "
      "inflation_radius: no higher cost than the path); spline 'interpolate': the curve passes through the "
      "control polygon's points (the paper's interpolation), 'approximate' (default): they are its control "
      "points");
}

}  // namespace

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

void bind_planning(py::module_& m) {
  bind_plan_result(m);
  bind_planner(m);
  bind_smoothing(m);
  bind_path_formats(m);
}

}  // namespace gridnav::python
