// The parameter structs (robot, DWA, navigator): one Python property per row of each C++
// parameter table, so every field has its property, its unit and its range.
#include <pybind11/stl.h>

#include <cmath>
#include <string>

#include "bindings.hpp"
#include "gridnav/config/dwa_params.hpp"
#include "gridnav/control/dwa.hpp"
#include "gridnav/core/param_table.hpp"
#include "gridnav/plan/planner.hpp"
#include "gridnav/sim/navigator.hpp"

namespace gridnav::python {

void set_turn_penalty(plan::PlannerOptions& o, double v) {
  if (!std::isfinite(v) || v < 0.0)
    throw std::invalid_argument("turn_penalty must be a finite number >= 0 [cells]");
  o.bijps.turn_penalty = v;
}

namespace {

// The property's docstring: the row's help, unit and range.
template <class P>
std::string param_doc(const Param<P>& f) {
  std::string doc = f.help;
  if (*f.unit) doc += std::string(" [") + f.unit + "]";
  if (f.kind == ParamKind::Number || f.kind == ParamKind::Integer) doc += "; valid: " + f.range_text();
  if (f.kind == ParamKind::Choice) doc += std::string("; one of ") + f.choices;
  return doc;
}

template <class P>
void add_param_properties(py::class_<P>& cls, const std::vector<Param<P>>& table) {
  for (const Param<P>& f : table) {
    const std::string doc = param_doc(f);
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

// The table's names, for the parity test and for users who iterate over the parameters.
template <class P>
std::vector<std::string> param_names(const std::vector<Param<P>>& table) {
  std::vector<std::string> out;
  for (const Param<P>& f : table) out.emplace_back(f.name);
  return out;
}

void bind_planner_options(py::module_& m) {
  using plan::PlannerOptions;
  py::class_<PlannerOptions>(m, "PlannerOptions",
                             "The global planners' options (a scenario's planner: mapping)")
      .def(py::init<>(), "The defaults: the paper's improved JPS")
      .def_property(
          "pruning", [](const PlannerOptions& o) { return o.improved.quadrant_pruning; },
          [](PlannerOptions& o, bool v) { o.improved.quadrant_pruning = v; },
          "jps-improved: prune successors to the goal's quadrant (SPEC 2.3)")
      .def_property(
          "weight", [](const PlannerOptions& o) { return std::string(plan::to_string(o.improved.weight)); },
          [](PlannerOptions& o, const std::string& v) {
            o.improved.weight = plan::parse_weight_form(v, "weight");
          },
          "jps-improved: the heuristic's weight form (SPEC 2.2), e.g. one-plus-sine or one")
      .def_property(
          "weight_scale", [](const PlannerOptions& o) { return o.improved.weight_scale; },
          [](PlannerOptions& o, double v) {
            plan::ImprovedJpsOptions checked = o.improved;
            checked.weight_scale = v;
            checked.validate();
            o.improved = checked;
          },
          "jps-improved: k, the weight's scale: w = 1 + k sin(min(alpha / beta, pi / 2)) (SPEC 2.2)")
      .def_property(
          "heuristic",
          [](const PlannerOptions& o) { return std::string(plan::to_string(o.improved.heuristic)); },
          [](PlannerOptions& o, const std::string& v) {
            o.improved.heuristic = plan::parse_base_heuristic(v, "heuristic");
          },
          "jps-improved: the base heuristic, euclidean (the paper's) or octile")
      .def_property(
          "reopen", [](const PlannerOptions& o) { return o.improved.reopen; },
          [](PlannerOptions& o, bool v) { o.improved.reopen = v; },
          "jps-improved: reopen a closed node reached more cheaply (the weighted heuristic is inconsistent)")
      .def_property(
          "defer_pruned", [](const PlannerOptions& o) { return o.improved.defer_pruned; },
          [](PlannerOptions& o, bool v) { o.improved.defer_pruned = v; },
          "jps-improved: defer the quadrant-pruned directions until the open list runs empty (complete "
          "without the fallback)")
      .def_property(
          "fallback", [](const PlannerOptions& o) { return o.improved.fallback; },
          [](PlannerOptions& o, bool v) { o.improved.fallback = v; },
          "jps-improved: when the pruned search fails, search without pruning, then with plain JPS")
      .def_property(
          "turn_penalty", [](const PlannerOptions& o) { return o.bijps.turn_penalty; }, &set_turn_penalty,
          "bijps: added per direction change [cells]")
      .def_property(
          "cost_multiplier", [](const PlannerOptions& o) { return o.cost.travel_multiplier; },
          [](PlannerOptions& o, double v) {
            if (!std::isfinite(v) || v < 0.0)
              throw std::invalid_argument("cost_multiplier must be a finite number >= 0");
            o.cost.travel_multiplier = v;
          },
          "astar/dijkstra with a costmap: a move costs its length (1 + cost_multiplier cost / 252)")
      .def_property(
          "bijps_fallback", [](const PlannerOptions& o) { return o.bijps.fallback; },
          [](PlannerOptions& o, bool v) { o.bijps.fallback = v; },
          "bijps: run plain JPS when the fronts fail to meet");
}

}  // namespace

void bind_params(py::module_& m) {
  bind_planner_options(m);
  py::class_<control::RobotParams> robot(m, "RobotParams",
                                         "The robot: a disc with velocity and acceleration limits");
  robot.def(py::init<>(), "The defaults of the C++ RobotParams")
      .def_property_readonly_static(
          "names", [](const py::object&) { return param_names(control::robot_param_table()); },
          "the parameters' names, in the order of the C++ table");
  add_param_properties(robot, control::robot_param_table());
  robot
      .def_property(
          "footprint",
          [](const control::RobotParams& r) {
            std::vector<std::pair<double, double>> out;
            for (const Point2D& p : r.footprint) out.emplace_back(p.x, p.y);
            return out;
          },
          [](control::RobotParams& r, const std::vector<std::pair<double, double>>& v) {
            std::vector<Point2D> pts;
            for (const auto& [x, y] : v) pts.push_back({x, y});
            if (!pts.empty()) (void)Footprint::polygon(pts);  // ValueError for a bad polygon
            r.footprint = std::move(pts);
          },
          "nav2's footprint: [(x, y), ...] in metres about the robot's centre (x forward); [] for the disc")
      .def("inscribed_radius", &control::RobotParams::inscribed_radius,
           "[m] the disc's radius, or the polygon's inscribed radius (what planning keeps)")
      .def("bounding_radius", &control::RobotParams::bounding_radius,
           "[m] the disc's radius, or the polygon's circumscribed radius");

  py::class_<control::DwaParams> dwa(m, "DwaParams",
                                     "DWA parameters; DwaParams.preset('classic'|'improved'|'paper')");
  dwa.def(py::init<>(), "The defaults of the C++ DwaParams")
      .def_static(
          "preset", [](const std::string& name) { return config::dwa_preset(name); }, py::arg("name"),
          "The parameters of a preset: classic, improved or paper")
      .def_readwrite("robot", &control::DwaParams::robot, "the robot (RobotParams)")
      .def("validate", &control::DwaParams::validate,
           "Raises ValueError naming the first parameter out of its range (NaN included)")
      .def_property_readonly_static(
          "names", [](const py::object&) { return param_names(control::dwa_param_table()); },
          "the parameters' names (robot's apart), in the order of the C++ table");
  add_param_properties(dwa, control::dwa_param_table());

  py::class_<sim::TrackerParams> tracker(
      m, "TrackerParams", "The navigator's mover tracks: alpha-beta filters, nearest-neighbour gates");
  tracker.def(py::init<>(), "The defaults of the C++ TrackerParams")
      .def("validate", &sim::TrackerParams::validate,
           "Raises ValueError naming the first parameter out of its range (NaN included)")
      .def_property_readonly_static(
          "names", [](const py::object&) { return param_names(sim::tracker_param_table()); },
          "the parameters' names, in the order of the C++ table");
  add_param_properties(tracker, sim::tracker_param_table());

  py::class_<sim::NavigatorParams> navigator(m, "NavigatorParams",
                                             "The navigator's settings (a scenario's navigator: mapping)");
  navigator.def(py::init<>(), "The defaults of the C++ NavigatorParams")
      .def_readwrite("planner", &sim::NavigatorParams::planner, "the global planner's name (planner_names())")
      .def_readwrite("planner_options", &sim::NavigatorParams::planner_options,
                     "the global planner's options (PlannerOptions)")
      .def_readwrite("dwa", &sim::NavigatorParams::dwa, "the local planner (DwaParams)")
      .def_readwrite("tracker", &sim::NavigatorParams::tracker,
                     "the mover tracks (TrackerParams; tracker.lifetime is also track_lifetime)")
      .def("validate", &sim::NavigatorParams::validate,
           "Raises ValueError naming the first parameter out of its range (NaN included)")
      .def_property_readonly_static(
          "names", [](const py::object&) { return param_names(sim::navigator_param_table()); },
          "the parameters' names (planner, planner_options, dwa and tracker apart), in the order of the C++ "
          "table");
  add_param_properties(navigator, sim::navigator_param_table());
}

}  // namespace gridnav::python
