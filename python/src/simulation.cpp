// Scenarios (read or built), the navigator cycle by cycle, and whole episodes with their traces.
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <tuple>

#include "bindings.hpp"
#include "gridnav/config/ros_params.hpp"
#include "gridnav/config/scenario.hpp"
#include "gridnav/core/param_table.hpp"
#include "gridnav/report/trace.hpp"
#include "gridnav/sim/episode.hpp"

namespace gridnav::python {

namespace {

using Pose = std::tuple<double, double, double>;
using XY = std::pair<double, double>;

Pose2D pose_of(const Pose& p) { return {std::get<0>(p), std::get<1>(p), std::get<2>(p)}; }
py::tuple pose_tuple(const Pose2D& p) { return py::make_tuple(p.x, p.y, p.yaw); }

// The trace's per-step fields as numpy arrays.
py::dict trace_steps(const sim::EpisodeResult& r) {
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
  return d;
}

// The trace: the per-step arrays, and the plans as dicts.
py::dict trace_dict(const sim::EpisodeResult& r) {
  py::dict d = trace_steps(r);
  py::list plans;
  for (const sim::PlanRecord& p : r.plans) {
    py::dict e;
    e["t"] = p.t;
    e["reason"] = p.reason;
    e["found"] = p.found;
    e["jump_points"] = cells_array(p.jump_points);
    e["reference"] = points_array(p.reference);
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

sim::Mover make_mover(const py::object& waypoints, double speed, bool loop, double phase, double radius,
                      std::optional<XY> half_extent) {
  sim::Mover mv;
  mv.waypoints = points_from(waypoints, "waypoints");
  mv.speed = speed;
  mv.loop = loop;
  mv.phase = phase;
  mv.radius = radius;
  if (half_extent) {
    mv.box = true;
    mv.half_extent = point_of(*half_extent);
  }
  mv.validate();
  return mv;
}

void bind_mover(py::module_& m) {
  using sim::Mover;
  py::class_<Mover>(m, "Mover",
                    "A moving obstacle of a scenario's world: a disc or an axis-aligned box going along its "
                    "waypoints at constant speed, back and forth or round a loop")
      .def(py::init(&make_mover), py::arg("waypoints"), py::arg("speed") = 0.5, py::arg("loop") = false,
           py::arg("phase") = 0.0, py::arg("radius") = 0.5, py::arg("half_extent") = py::none(),
           "waypoints (n >= 2, 2) [m], speed [m/s], phase [m] along the route at t = 0, a disc of radius [m] "
           "or "
           "with half_extent (hx, hy) [m] a box; raises ValueError for an invalid mover")
      .def_property_readonly(
          "waypoints", [](const Mover& o) { return points_array(o.waypoints); }, "(n, 2) [m]")
      .def_readonly("speed", &Mover::speed, "[m/s]")
      .def_readonly("loop", &Mover::loop, "True: the last waypoint joins the first; False: back and forth")
      .def_readonly("phase", &Mover::phase, "[m] distance along the route at t = 0")
      .def_readonly("box", &Mover::box, "True for a box, False for a disc")
      .def_readonly("radius", &Mover::radius, "[m] (a disc's)")
      .def_property_readonly(
          "half_extent", [](const Mover& o) { return tuple_of(o.half_extent); }, "(hx, hy) [m] (a box's)")
      .def(
          "position", [](const Mover& o, double t) { return tuple_of(o.position(t)); }, py::arg("t"),
          "Its centre (x, y) [m] at time t [s]")
      .def(
          "velocity", [](const Mover& o, double t) { return tuple_of(o.velocity(t)); }, py::arg("t"),
          "Its velocity (vx, vy) [m/s] at time t [s]")
      .def("__repr__", [](const Mover& o) {
        return "<gridnav.Mover " + std::string(o.box ? "box" : "disc") + ", " +
               std::to_string(o.waypoints.size()) + " waypoints, " + number_text(o.speed) + " m/s>";
      });
}

// A scenario from Python values, checked as the YAML reader checks one (ValueError otherwise).
config::Scenario make_scenario(const Grid& grid, const Pose& start, XY goal, double resolution, XY origin,
                               const std::optional<Grid>& known, const std::vector<sim::Mover>& movers,
                               const sim::NavigatorParams& navigator, double time_limit, double d_safe,
                               const std::string& cell_shape, double sensor_noise, uint64_t seed,
                               const std::string& name) {
  config::Scenario s;
  s.name = name;
  s.world.truth = grid;
  s.world.known = known ? *known : grid;
  s.world.resolution = resolution;
  s.world.origin = point_of(origin);
  s.world.cell_shape = sim::parse_cell_shape(cell_shape, "cell_shape");
  s.world.movers = movers;
  s.world.validate();
  s.navigator = navigator;
  s.navigator.validate();
  s.episode.start = pose_of(start);
  s.episode.goal = point_of(goal);
  s.episode.time_limit = time_limit;
  s.episode.d_safe = d_safe;
  if (!(sensor_noise >= 0.0) || !std::isfinite(sensor_noise)) {
    throw std::invalid_argument("sensor_noise must be a finite number >= 0 [m]");
  }
  s.episode.sensor_noise = sensor_noise;
  s.seed = s.episode.seed = seed;
  sim::check_episode(s.episode, s.navigator);
  if (const std::string why = config::start_problem(s); !why.empty()) throw std::invalid_argument(why);
  if (const std::string why = config::goal_problem(s); !why.empty()) throw std::invalid_argument(why);
  return s;
}

void bind_scenario(py::module_& m) {
  using config::Scenario;
  py::class_<Scenario>(m, "Scenario", "A world, an episode (start, goal, limits) and the navigator settings")
      .def(py::init(&make_scenario), py::arg("grid"), py::arg("start"), py::arg("goal"),
           py::arg("resolution") = 1.0, py::arg("origin") = XY{0.0, 0.0}, py::arg("known") = py::none(),
           py::arg("movers") = std::vector<sim::Mover>{}, py::arg("navigator") = sim::NavigatorParams{},
           py::arg("time_limit") = 200.0, py::arg("d_safe") = 0.5, py::arg("cell_shape") = "square",
           py::arg("sensor_noise") = 0.0, py::arg("seed") = 0, py::arg("name") = "scenario",
           "A scenario built in Python: grid is every static obstacle, known what the robot knows at the "
           "start "
           "(default: all of grid); start (x [m], y [m], yaw [rad]), goal (x, y) [m], resolution [m/cell], "
           "origin (x, y) [m], time_limit [s], d_safe [m], cell_shape square or disc, sensor_noise [m]. "
           "Checked "
           "as read_scenario checks a file: ValueError for a start or goal in an obstacle, an invalid mover, "
           "...")
      .def_readonly("name", &Scenario::name, "its name (the file's base name when read)")
      .def_property_readonly(
          "truth", [](const Scenario& s) { return s.world.truth; }, "every static obstacle (Grid)")
      .def_property_readonly(
          "known", [](const Scenario& s) { return s.world.known; },
          "what the robot knows at the start (Grid)")
      .def_property_readonly(
          "resolution", [](const Scenario& s) { return s.world.resolution; }, "[m/cell]")
      .def_property_readonly(
          "origin", [](const Scenario& s) { return tuple_of(s.world.origin); },
          "(x, y) [m] of the lower-left corner of cell (0, 0)")
      .def_property_readonly(
          "cell_shape", [](const Scenario& s) { return std::string(sim::to_string(s.world.cell_shape)); },
          "square or disc: what a blocked cell is physically")
      .def_property_readonly(
          "start", [](const Scenario& s) { return pose_tuple(s.episode.start); }, "(x [m], y [m], yaw [rad])")
      .def_property_readonly(
          "goal", [](const Scenario& s) { return tuple_of(s.episode.goal); }, "(x, y) [m]")
      .def_property_readonly(
          "time_limit", [](const Scenario& s) { return s.episode.time_limit; }, "[s]")
      .def_property_readonly(
          "d_safe", [](const Scenario& s) { return s.episode.d_safe; },
          "[m] time closer than this is reported")
      .def_property_readonly(
          "sensor_noise", [](const Scenario& s) { return s.episode.sensor_noise; },
          "[m] standard deviation of the detected movers' positions")
      .def_readonly("seed", &Scenario::seed, "seeds the sensor noise")
      .def_property_readonly(
          "movers", [](const Scenario& s) { return s.world.movers; },
          "the moving obstacles (a list of Mover)")
      .def_readwrite("navigator", &Scenario::navigator, "the navigator's settings (NavigatorParams)");
  m.def("read_scenario", &config::read_scenario, py::arg("path"),
        "Read a scenario YAML file; raises gridnav.ParseError naming the file, line and key");
  m.def(
      "apply_ros_params",
      [](const std::vector<std::string>& files, sim::NavigatorParams navigator) {
        const config::RosParamReport r = config::apply_ros_params(files, navigator);
        return std::make_tuple(navigator, r.applied, r.unmatched);
      },
      py::arg("files"), py::arg("navigator"),
      "move_base / nav2 parameter files over a copy of navigator (NavigatorParams): returns (navigator, "
      "applied, unmatched), the lists as `bench mrpb --ros-params` prints them ('FILE:LINE: key -> ours = "
      "value', 'FILE:LINE: key: why'); raises gridnav.ParseError naming the file, line and key");
  m.def("parse_scenario", &config::parse_scenario, py::arg("yaml"), py::arg("name"),
        "A scenario from YAML text (its map path is relative to the current directory; name is used in "
        "errors)");
}

void bind_episode_result(py::module_& m) {
  using sim::EpisodeResult;
  py::class_<EpisodeResult>(m, "EpisodeResult", "The outcome of one episode, its figures and its trace")
      .def_property_readonly(
          "summary", &summary_dict,
          "success, collision, timeout, no_path, time_s, path_length [m], min_clearance [m], "
          "time_below_safe_s, replans, steps, cycle times [us] (the keys of simulate --json)")
      .def_property_readonly(
          "trace", &trace_dict,
          "per step numpy arrays t [s], x [m], y [m], yaw [rad], v [m/s], omega [rad/s], gap "
          "[m], subgoal_x, subgoal_y [m], replanned; plans: a list of dicts (t [s], reason, "
          "found, jump_points [cells], reference [m], expanded [cells])")
      .def_readonly("success", &EpisodeResult::success, "reached the goal within goal_tolerance")
      .def_readonly("collision", &EpisodeResult::collision, "touched an obstacle, a mover or the map edge")
      .def_readonly("timeout", &EpisodeResult::timeout, "ran out of time_limit")
      .def_readonly("no_path", &EpisodeResult::no_path, "no path on the known map at the start or at the end")
      .def_readonly("time_s", &EpisodeResult::time_s, "[s] the episode's duration")
      .def_readonly("path_length", &EpisodeResult::path_length, "[m] driven")
      .def_readonly("min_clearance", &EpisodeResult::min_clearance, "[m] least free distance over the run")
      .def_readonly("replans", &EpisodeResult::replans, "global plans after the first")
      .def_readonly("steps", &EpisodeResult::steps, "control cycles run");
}

void bind_navigator_step(py::module_& m) {
  using sim::NavigatorStep;
  py::class_<NavigatorStep>(m, "NavigatorStep", "What the navigator decided in one control cycle")
      .def_property_readonly(
          "command", [](const NavigatorStep& s) { return py::make_tuple(s.command.v, s.command.omega); },
          "(v [m/s], omega [rad/s])")
      .def_property_readonly(
          "subgoal", [](const NavigatorStep& s) { return tuple_of(s.subgoal); }, "(x, y) [m] DWA aimed at")
      .def_readonly("replanned", &NavigatorStep::replanned, "a global plan ran this cycle")
      .def_property_readonly(
          "replan_reason",
          [](const NavigatorStep& s) { return std::string(sim::to_string(s.replan_reason)); },
          "why it planned again: blocked, deviation, no_admissible, stall or mover_lane; empty when it did "
          "not")
      .def_readonly("no_admissible", &NavigatorStep::no_admissible, "no rollout was admissible: it braked")
      .def_readonly("no_path", &NavigatorStep::no_path, "a replan found no path (the robot brakes)")
      .def_readonly("evasive", &NavigatorStep::evasive, "DWA evaded the movers (no admissible rollout)")
      .def_readonly("holding", &NavigatorStep::holding, "waiting before a mover's lane")
      .def_property_readonly(
          "tracked",
          [](const NavigatorStep& s) {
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
          "(n, 4): the movers as the navigator tracks them, x, y [m], vx, vy [m/s] (from its sensor, not the "
          "world)")
      .def_property_readonly(
          "revealed", [](const NavigatorStep& s) { return cells_array(s.revealed); },
          "(n, 2): static cells newly seen this cycle [cells]");
}

void bind_navigator(py::module_& m) {
  py::class_<PyNavigator>(m, "Navigator", "The hybrid navigator (Algorithm 1) in a scenario's world")
      .def(py::init([](const config::Scenario& s) { return PyNavigator(s); }), py::arg("scenario"),
           "A navigator that senses the scenario's world through the scenario's sensor")
      .def(
          "start",
          [](PyNavigator& n, std::optional<Pose> pose, std::optional<XY> goal) {
            const Pose2D p = pose ? pose_of(*pose) : n.scenario->episode.start;
            const Point2D g = goal ? point_of(*goal) : n.scenario->episode.goal;
            return n.nav->start(p, g);
          },
          py::arg("pose") = py::none(), py::arg("goal") = py::none(),
          "Plan the first path from pose (x [m], y [m], yaw [rad]) to goal (x, y) [m], by default the "
          "scenario's start and goal; False when there is none")
      .def(
          "step",
          [](PyNavigator& n, const Pose& pose, XY velocity, double t) {
            const Pose2D p = pose_of(pose);
            return n.nav->step(n.sensor->observe({p.x, p.y}, t), p, {velocity.first, velocity.second});
          },
          py::arg("pose"), py::arg("velocity"), py::arg("t"),
          "One control cycle at time t [s] from pose (x [m], y [m], yaw [rad]) at velocity (v [m/s], omega "
          "[rad/s]): the scenario's sensor observes, the navigator runs DWA and maybe replans. RuntimeError "
          "before start()")
      .def_property_readonly(
          "jump_points", [](const PyNavigator& n) { return cells_array(n.nav->jump_points()); },
          "(n, 2): the current plan's jump points [cells]")
      .def_property_readonly(
          "reference", [](const PyNavigator& n) { return samples_array(n.nav->reference()); },
          "(n, 5): the smoothed path x [m], y [m], yaw [rad], s [m], curvature [1/m]")
      .def_property_readonly(
          "belief", [](const PyNavigator& n) { return n.nav->belief(); },
          "the static map as the navigator knows it now (Grid)")
      .def_property_readonly(
          "has_path", [](const PyNavigator& n) { return n.nav->has_path(); },
          "False after the last (re)plan found no path on the known map")
      .def_property_readonly(
          "replans", [](const PyNavigator& n) { return n.nav->replans(); }, "global plans after the first");
}

void bind_episodes(py::module_& m) {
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
      "Run the navigator through the scenario; the result holds the summary and the trace (with "
      "record_search, "
      "each plan's expanded nodes too). Ctrl-C stops it");
  m.def(
      "trace_json",
      [](const config::Scenario& s, const sim::EpisodeResult& r) { return report::trace_json(s, r); },
      py::arg("scenario"), py::arg("result"),
      "The trace as gridnav-trace-1 JSON text (what gridnav render reads)");
}

}  // namespace

std::function<void()> check_signals_every(int cycles) {
  return [cycles, n = 0]() mutable {
    if (++n % cycles != 0) return;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  };
}

void bind_simulation(py::module_& m) {
  bind_mover(m);
  bind_scenario(m);
  bind_episode_result(m);
  bind_navigator_step(m);
  bind_navigator(m);
  bind_episodes(m);
}

}  // namespace gridnav::python
