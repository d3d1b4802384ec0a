// One DWA control cycle on a static map, with the movers it is given.
#include <pybind11/stl.h>

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <tuple>

#include "bindings.hpp"
#include "gridnav/control/dwa.hpp"
#include "gridnav/core/clearance.hpp"
#include "gridnav/core/costmap.hpp"
#include "gridnav/core/param_table.hpp"

namespace gridnav::python {

namespace {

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
  void read_costmap(const Costmap& c) { dwa_->read_costmap(c.params()); }

 private:
  std::shared_ptr<ClearanceMap> map_;
  std::unique_ptr<control::DwaPlanner> dwa_;
};

// The cycle's result as a dict of numpy arrays (one entry per sampled rollout).
py::dict dwa_result_dict(const control::DwaResult& r) {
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
  out["d_near"] = r.d_near;
  out["admissible_count"] = r.admissible_count;
  out["way_out"] = r.way_out;
  return out;
}

std::string mover_repr(const control::MovingObstacle& o) {
  std::string s = "<gridnav.MovingObstacle at (" + number_text(o.position.x) + ", " +
                  number_text(o.position.y) + ") m, velocity (" + number_text(o.velocity.x) + ", " +
                  number_text(o.velocity.y) + ") m/s, ";
  if (o.box)
    return s + "box half_extent (" + number_text(o.half_extent.x) + ", " + number_text(o.half_extent.y) +
           ") m>";
  return s + "disc radius " + number_text(o.radius) + " m>";
}

void bind_moving_obstacle(py::module_& m) {
  using control::MovingObstacle;
  py::class_<MovingObstacle>(
      m, "MovingObstacle",
      "A mover as the robot predicts it: a disc or an axis-aligned box at a constant velocity")
      .def(py::init([](std::pair<double, double> position, std::pair<double, double> velocity, double radius,
                       std::optional<std::pair<double, double>> half_extent) {
             MovingObstacle o;
             o.position = point_of(position);
             o.velocity = point_of(velocity);
             o.radius = radius;
             if (half_extent) {
               o.box = true;
               o.half_extent = point_of(*half_extent);
             }
             return o;
           }),
           py::arg("position"), py::arg("velocity") = std::pair{0.0, 0.0}, py::arg("radius") = 0.5,
           py::arg("half_extent") = py::none(),
           "A disc of radius [m], or with half_extent (hx, hy) [m] an axis-aligned box, at position (x, y) "
           "[m] "
           "moving at velocity (vx, vy) [m/s]")
      .def_property_readonly(
          "position", [](const MovingObstacle& o) { return tuple_of(o.position); },
          "(x, y) [m] of its centre")
      .def_property_readonly(
          "velocity", [](const MovingObstacle& o) { return tuple_of(o.velocity); }, "(vx, vy) [m/s]")
      .def_readonly("box", &MovingObstacle::box, "True for a box, False for a disc")
      .def_readonly("radius", &MovingObstacle::radius, "[m] (a disc's)")
      .def_property_readonly(
          "half_extent", [](const MovingObstacle& o) { return tuple_of(o.half_extent); },
          "(hx, hy) [m] (a box's half sizes)")
      .def("__repr__", &mover_repr);
}

void bind_dwa_planner(py::module_& m) {
  py::class_<PyDwa>(m, "DwaPlanner", "One DWA planner on a static map (the map edge counts as an obstacle)")
      .def(py::init([](const Grid& grid, double resolution, std::pair<double, double> origin,
                       const control::DwaParams& params) {
             return PyDwa(grid, resolution, point_of(origin), params);
           }),
           py::arg("grid"), py::arg("resolution") = 1.0, py::arg("origin") = std::pair{0.0, 0.0},
           py::arg("params") = control::DwaParams::improved(),
           "On grid with resolution [m/cell] and origin (x, y) [m]; raises ValueError for invalid params")
      .def_property_readonly(
          "params", [](const PyDwa& d) { return d.params(); }, "a copy of its parameters (DwaParams)")
      .def(
          "plan",
          [](PyDwa& d, std::tuple<double, double, double> pose, std::pair<double, double> velocity,
             std::pair<double, double> goal, std::optional<std::pair<double, double>> subgoal,
             const std::vector<control::MovingObstacle>& movers, double v_limit, double path_clearance,
             bool require_motion, double goal_tolerance) {
            control::DwaInput in;
            in.pose = {std::get<0>(pose), std::get<1>(pose), std::get<2>(pose)};
            in.velocity = {velocity.first, velocity.second};
            in.goal = point_of(goal);
            in.subgoal = subgoal ? point_of(*subgoal) : in.goal;
            in.movers = movers;
            in.v_limit = v_limit;
            in.path_clearance = path_clearance;
            in.require_motion = require_motion;
            in.goal_tolerance = goal_tolerance;
            return dwa_result_dict(d.plan(in));
          },
          py::arg("pose"), py::arg("velocity"), py::arg("goal"), py::arg("subgoal") = py::none(),
          py::arg("movers") = std::vector<control::MovingObstacle>{},
          py::arg("v_limit") = std::numeric_limits<double>::infinity(),
          py::arg("path_clearance") = std::numeric_limits<double>::infinity(),
          py::arg("require_motion") = false, py::arg("goal_tolerance") = 0.0,
          "One control cycle from pose (x [m], y [m], yaw [rad]) at velocity (v [m/s], omega [rad/s]) "
          "towards "
          "subgoal (else goal) [m], with a speed limit v_limit [m/s] and the global path's clearance ahead "
          "path_clearance [m] (goal_tolerance [m]: the goal is reached this near, for goal_arrival; 0: not "
          "known): a dict with ok, evasive, command (v, omega), best, samples (n, 2), "
          "admissible, "
          "verdict (why each rollout is or is not admissible), score, min_gap [m] (exact up to what the "
          "critics and constraints tell apart: the clearance cap, d_safe, the braking distance, plus 0.25 m "
          "and two steps' travel; beyond, at least that), mover_contact [s], "
          "critics "
          "{name: (weight, raw, normalized)}, lambda, d_near [m], admissible_count, way_out (False when "
          "none of the best commands kept an escape from a mover's unseen turn, with contingency on)")
      .def("read_costmap", &PyDwa::read_costmap, py::arg("costmap"),
           "From now on the clearance critic scores a rollout by the highest inflation cost it crosses "
           "(nav2 DWB's BaseObstacle), with this Costmap's inscribed_radius, inflation_radius and "
           "cost_scaling_factor");
}

}  // namespace

void bind_control(py::module_& m) {
  bind_moving_obstacle(m);
  bind_dwa_planner(m);
}

}  // namespace gridnav::python
