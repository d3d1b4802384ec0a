#include "gridnav/config/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "dwa_node.hpp"
#include "gridnav/io/map.hpp"
#include "io_shared.hpp"
#include "param_yaml.hpp"

namespace gridnav::config {

using io::load_map;
using io::MapData;

namespace {

using detail::line_of;

struct Reader {
  std::string file;

  [[noreturn]] void fail(const YAML::Node& n, const std::string& what) const {
    throw ParseError(file, line_of(n), what);
  }
  double number(const YAML::Node& n, const std::string& key) const {
    return detail::yaml_number(n, key, file);
  }
  double positive(const YAML::Node& n, const std::string& key) const {
    const double v = number(n, key);
    if (!(v > 0.0)) fail(n, "'" + key + "' must be > 0");
    return v;
  }
  bool boolean(const YAML::Node& n, const std::string& key) const { return detail::yaml_bool(n, key, file); }
  /// One of an enum's names (parse: its parse_* function), or a failure naming the key.
  template <class Parse>
  auto choice(const YAML::Node& n, const std::string& key, Parse parse) const {
    const std::string name = text(n, key);
    try {
      return parse(name, "'" + key + "'");
    } catch (const std::invalid_argument& e) {
      fail(n, e.what());  // at the key's line
    }
  }
  std::string text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar() || n.Scalar().empty()) fail(n, "'" + key + "' must be a string");
    return n.Scalar();
  }
  std::vector<double> numbers(const YAML::Node& n, const std::string& key, size_t count) const {
    if (!n.IsSequence() || n.size() != count) {
      fail(n, "'" + key + "' must be a list of " + std::to_string(count) + " numbers");
    }
    std::vector<double> out;
    for (size_t i = 0; i < count; ++i) out.push_back(number(n[i], key));
    return out;
  }
  void only(const YAML::Node& map, const std::set<std::string>& keys, const std::string& where) const {
    if (!map.IsMap()) fail(map, "'" + where + "' must be a mapping");
    for (const auto& kv : map) {
      if (!keys.count(kv.first.Scalar())) {
        fail(kv.first, "unknown key '" + (where.empty() ? "" : where + ".") + kv.first.Scalar() + "'");
      }
    }
  }
};

// The map (relative to the scenario file), its resolution, origin and cell shape.
void read_world_map(const Reader& r, const YAML::Node& root, const std::string& name, Scenario& s) {
  std::string map_path = r.text(root["map"], "map");
  if (map_path.front() != '/' && !detail::dirname(name).empty())
    map_path = detail::dirname(name) + "/" + map_path;
  MapData map;
  try {
    map = load_map(map_path);
  } catch (const ParseError& e) {
    r.fail(root["map"], std::string("cannot read the map: ") + e.what());
  }
  s.world.truth = map.grid;
  s.world.resolution = root["resolution"] ? r.positive(root["resolution"], "resolution") : map.resolution;
  s.world.origin = {map.origin.x, map.origin.y};
  if (root["origin"]) {
    const auto o = r.numbers(root["origin"], "origin", 2);
    s.world.origin = {o[0], o[1]};
  }
  if (root["cell_shape"])
    s.world.cell_shape = r.choice(root["cell_shape"], "cell_shape", sim::parse_cell_shape);
  s.world.known = s.world.truth;
  try {
    s.world.validate();
  } catch (const std::invalid_argument& e) {
    r.fail(root["resolution"] ? root["resolution"] : root["origin"] ? root["origin"] : root["map"], e.what());
  }
}

// Unknown obstacles: blocked in the truth only.
void read_unknown(const Reader& r, const YAML::Node& u, Scenario& s) {
  r.only(u, {"cells", "rects"}, "unknown");
  auto mark = [&](const YAML::Node& at, int64_t x0, int64_t y0, int64_t x1, int64_t y1) {
    if (x0 > x1 || y0 > y1 || x0 < 0 || y0 < 0 || x1 >= s.world.truth.width() ||
        y1 >= s.world.truth.height()) {
      r.fail(at, "unknown obstacle outside the " + std::to_string(s.world.truth.width()) + " x " +
                     std::to_string(s.world.truth.height()) + " map (or x0 > x1, y0 > y1)");
    }
    for (int64_t y = y0; y <= y1; ++y) {
      for (int64_t x = x0; x <= x1; ++x) s.world.truth.set_blocked(int32_t(x), int32_t(y), true);
    }
  };
  auto integer = [&](const YAML::Node& n) {
    const double v = r.number(n, "unknown");
    // Beyond +-2^31 no cell of any map (and the cast would be undefined).
    if (v != std::floor(v) || std::abs(v) > 2147483647.0)
      r.fail(n, "'unknown' cells are integers (cell indices)");
    return int64_t(v);
  };
  if (const YAML::Node cells = u["cells"]) {
    if (!cells.IsSequence()) r.fail(cells, "'unknown.cells' must be a list of [x, y]");
    for (const auto& c : cells) {
      if (!c.IsSequence() || c.size() != 2) r.fail(c, "'unknown.cells' entries are [x, y]");
      mark(c, integer(c[0]), integer(c[1]), integer(c[0]), integer(c[1]));
    }
  }
  if (const YAML::Node rects = u["rects"]) {
    if (!rects.IsSequence()) r.fail(rects, "'unknown.rects' must be a list of [x0, y0, x1, y1]");
    for (const auto& c : rects) {
      if (!c.IsSequence() || c.size() != 4) r.fail(c, "'unknown.rects' entries are [x0, y0, x1, y1]");
      mark(c, integer(c[0]), integer(c[1]), integer(c[2]), integer(c[3]));
    }
  }
}

void read_movers(const Reader& r, const YAML::Node& movers, Scenario& s) {
  if (!movers.IsSequence()) r.fail(movers, "'movers' must be a list");
  for (const auto& m : movers) {
    r.only(m, {"shape", "radius", "half_extent", "speed", "waypoints", "loop", "phase"}, "movers");
    sim::Mover mv;
    if (m["shape"]) {
      const std::string shape = r.text(m["shape"], "movers.shape");
      if (shape != "disc" && shape != "box") r.fail(m["shape"], "'movers.shape' must be disc or box");
      mv.box = shape == "box";
    }
    if (m["radius"]) mv.radius = r.positive(m["radius"], "movers.radius");
    if (m["half_extent"]) {
      const auto h = r.numbers(m["half_extent"], "movers.half_extent", 2);
      if (!(h[0] > 0 && h[1] > 0)) r.fail(m["half_extent"], "'movers.half_extent' must be > 0");
      mv.half_extent = {h[0], h[1]};
    }
    if (m["speed"]) {
      mv.speed = r.number(m["speed"], "movers.speed");
      if (!(mv.speed > 0.0))
        r.fail(m["speed"], "'movers.speed' must be > 0 [m/s] (a mover that stands is a static obstacle)");
    }
    if (m["loop"]) mv.loop = r.boolean(m["loop"], "movers.loop");
    if (m["phase"]) mv.phase = r.number(m["phase"], "movers.phase");
    if (!m["waypoints"] || !m["waypoints"].IsSequence() || m["waypoints"].size() < 2) {
      r.fail(m, "'movers.waypoints' must list at least two [x, y]");
    }
    for (const auto& w : m["waypoints"]) {
      const auto xy = r.numbers(w, "movers.waypoints", 2);
      mv.waypoints.push_back({xy[0], xy[1]});
    }
    try {
      mv.validate();
    } catch (const std::invalid_argument& e) {
      r.fail(m, e.what());
    }
    s.world.movers.push_back(mv);
  }
}

// The global planner's name, one of plan::planner_names().
void read_planner_name(const Reader& r, const YAML::Node& name, const std::string& key, Scenario& s) {
  s.navigator.planner = r.text(name, key);
  const auto& known = plan::planner_names();
  if (std::find(known.begin(), known.end(), s.navigator.planner) == known.end()) {
    r.fail(name, "unknown planner '" + s.navigator.planner + "'");
  }
}

// The global planner: its name and the improved JPS's switches.
void read_planner(const Reader& r, const YAML::Node& pl, Scenario& s) {
  r.only(pl, {"name", "pruning", "weight", "weight_scale", "heuristic", "reopen", "fallback", "defer_pruned"},
         "planner");
  if (pl["name"]) read_planner_name(r, pl["name"], "planner.name", s);
  auto& o = s.navigator.planner_options.improved;
  if (pl["pruning"]) o.quadrant_pruning = r.boolean(pl["pruning"], "planner.pruning");
  if (pl["reopen"]) o.reopen = r.boolean(pl["reopen"], "planner.reopen");
  if (pl["defer_pruned"]) o.defer_pruned = r.boolean(pl["defer_pruned"], "planner.defer_pruned");
  if (pl["fallback"])
    o.fallback = s.navigator.planner_options.bijps.fallback = r.boolean(pl["fallback"], "planner.fallback");
  if (pl["weight"]) o.weight = r.choice(pl["weight"], "planner.weight", plan::parse_weight_form);
  if (pl["weight_scale"]) {
    o.weight_scale = r.number(pl["weight_scale"], "planner.weight_scale");
    try {
      o.validate();
    } catch (const std::invalid_argument& e) {
      r.fail(pl["weight_scale"], std::string("planner.") + e.what());
    }
  }
  if (pl["heuristic"])
    o.heuristic = r.choice(pl["heuristic"], "planner.heuristic", plan::parse_base_heuristic);
}

// The mover tracker's keys (navigator.tracker), from its parameter table.
void read_tracker(const Reader& r, const YAML::Node& tr, const std::string& name, sim::TrackerParams& p) {
  const auto& table = sim::tracker_param_table();
  std::set<std::string> keys;
  for (const auto& f : table) keys.insert(f.name);
  r.only(tr, keys, "navigator.tracker");
  for (const auto& f : table) {
    if (const YAML::Node v = tr[f.name])
      detail::read_param(f, p, v, std::string("navigator.tracker.") + f.name, name);
  }
}

// The navigator's keys, from its parameter table.
// `extra_keys`: keys the caller reads itself (a suite's --navigator-set reads planner).
void read_navigator(const Reader& r, const YAML::Node& nv, const std::string& name, Scenario& s,
                    const std::set<std::string>& extra_keys = {}) {
  const auto& table = sim::navigator_param_table();
  std::set<std::string> keys = extra_keys;
  for (const auto& f : table) keys.insert(f.name);
  keys.insert("tracker");
  r.only(nv, keys, "navigator");
  for (const auto& f : table) {
    if (const YAML::Node v = nv[f.name])
      detail::read_param(f, s.navigator, v, std::string("navigator.") + f.name, name);
  }
  if (const YAML::Node tr = nv["tracker"]) read_tracker(r, tr, name, s.navigator.tracker);
  try {
    s.navigator.validate();
  } catch (const std::invalid_argument& e) {
    r.fail(nv, e.what());
  }
}

// Start, goal and the episode's limits; the start and the goal must be free for the robot.
void read_episode(const Reader& r, const YAML::Node& root, Scenario& s) {
  const auto st = r.numbers(root["start"], "start", 3);
  const auto gl = r.numbers(root["goal"], "goal", 2);
  s.episode.start = {st[0], st[1], st[2]};
  s.episode.goal = {gl[0], gl[1]};
  if (root["time_limit"]) s.episode.time_limit = r.positive(root["time_limit"], "time_limit");
  if (root["d_safe"]) {
    s.episode.d_safe = r.number(root["d_safe"], "d_safe");
    if (!(s.episode.d_safe >= 0.0)) r.fail(root["d_safe"], "'d_safe' must be >= 0 [m]");
  }
  try {
    sim::check_episode(s.episode, s.navigator);
  } catch (const std::invalid_argument& e) {
    r.fail(root["time_limit"] ? root["time_limit"] : root, e.what());
  }
  if (root["seed"]) {
    const double v = r.number(root["seed"], "seed");
    // Every integer up to 2^53 is exact in a double (and fits the uint64 seed).
    if (v < 0 || v != std::floor(v) || v > 9007199254740992.0)
      r.fail(root["seed"], "'seed' must be an integer in 0..2^53");
    s.seed = uint64_t(v);
  }
  s.episode.seed = s.seed;
  if (root["sensor_noise"]) {
    s.episode.sensor_noise = r.number(root["sensor_noise"], "sensor_noise");
    if (!(s.episode.sensor_noise >= 0.0)) r.fail(root["sensor_noise"], "'sensor_noise' must be >= 0 [m]");
  }
  if (const std::string why = start_problem(s); !why.empty()) r.fail(root["start"], why);
  if (const std::string why = goal_problem(s); !why.empty()) r.fail(root["goal"], why);
}

}  // namespace

sim::NavigatorParams override_navigator_params(const sim::NavigatorParams& base, std::string_view yaml,
                                               const std::string& name) {
  const YAML::Node root = detail::load_yaml(yaml, name);
  const Reader r{name};
  if (root.IsNull()) return base;
  if (!root.IsMap()) throw ParseError(name, 0, "expected a YAML mapping of navigator parameters");
  Scenario s;
  s.navigator = base;
  if (const YAML::Node pl = root["planner"]; pl && pl.IsMap()) {
    read_planner(r, pl, s);  // a scenario's planner: mapping ({name: jps-improved, weight_scale: 1})
  } else if (pl) {
    read_planner_name(r, pl, "planner", s);
  }
  read_navigator(r, root, name, s, {"planner"});
  return s.navigator;
}

namespace {

// One `dwa:` / `navigator:` pair of a robot preset over s.navigator.
void apply_preset_block(const Reader& r, const YAML::Node& block, const std::string& name, Scenario& s,
                        const std::string& where) {
  if (const YAML::Node d = block["dwa"]) {
    if (d.IsMap() && d["preset"]) {
      r.fail(d["preset"],
             "'" + where + "dwa.preset': a robot preset sets parameters over the evaluation's preset");
    }
    s.navigator.dwa = detail::apply_dwa_node(s.navigator.dwa, d, name);
  }
  if (const YAML::Node nv = block["navigator"]) read_navigator(r, nv, name, s);
}

}  // namespace

sim::NavigatorParams apply_robot_preset(const sim::NavigatorParams& base, std::string_view yaml,
                                        const std::string& name, bool improved) {
  const YAML::Node root = detail::load_yaml(yaml, name);
  const Reader r{name};
  if (root.IsNull()) return base;
  if (!root.IsMap()) throw ParseError(name, 0, "expected a YAML mapping (base, dwa, navigator, improved)");
  r.only(root, {"base", "dwa", "navigator", "improved"}, "");
  Scenario s;
  s.navigator = base;
  apply_preset_block(r, root, name, s, "");
  if (const YAML::Node imp = root["improved"]) {
    r.only(imp, {"dwa", "navigator"}, "improved");
    Scenario checked = s;  // a bad value there is refused for the classic evaluation too
    apply_preset_block(r, imp, name, improved ? s : checked, "improved.");
  }
  return s.navigator;
}

std::string robot_preset_base(std::string_view yaml, const std::string& name) {
  const YAML::Node root = detail::load_yaml(yaml, name);
  if (!root.IsMap() || !root["base"]) return "";
  return Reader{name}.text(root["base"], "base");
}

std::string start_problem(const Scenario& s) {
  const control::RobotParams& robot = s.navigator.dwa.robot;
  const Pose2D& p = s.episode.start;
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw)) return "the start is not finite";
  if (s.world.gap(p, robot.outline(), 0.0, 1.0) > 0.0) return "";
  if (robot.footprint.empty()) {
    return "the start is inside an obstacle or the map edge for a robot of radius " +
           number_text(robot.radius) + " m";
  }
  return "the start (at its yaw) is inside an obstacle or the map edge for the robot's footprint (" +
         robot.outline().describe() + ")";
}

std::string goal_problem(const Scenario& s) {
  // The robot may arrive at any heading: its inscribed disc must fit.
  const double radius = s.navigator.dwa.robot.inscribed_radius();
  const Point2D& g = s.episode.goal;
  if (!std::isfinite(g.x) || !std::isfinite(g.y)) return "the goal is not finite";
  if (s.world.static_gap(g, 0.0, 1.0) <= 0.0) return "the goal is inside an obstacle or outside the map";
  // Reached within goal_tolerance: the robot disc must fit there or that close to it.
  if (s.world.static_gap(g, radius, 1.0) + s.navigator.goal_tolerance <= 0.0) {
    return "the goal is closer to an obstacle than the robot's radius (" + number_text(radius) +
           " m) less goal_tolerance (" + number_text(s.navigator.goal_tolerance) + " m)";
  }
  return "";
}

Scenario parse_scenario(std::string_view yaml, const std::string& name) {
  const YAML::Node root = detail::load_yaml(yaml, name);
  const Reader r{name};
  if (!root.IsMap()) throw ParseError(name, 0, "expected a YAML mapping (map, start, goal, ...)");
  r.only(root,
         {"map", "resolution", "origin", "cell_shape", "start", "goal", "time_limit", "d_safe", "seed",
          "sensor_noise", "dwa", "planner", "navigator", "unknown", "movers", "name"},
         "");
  for (const char* key : {"map", "start", "goal"}) {
    if (!root[key]) throw ParseError(name, 0, std::string("missing key '") + key + "'");
  }
  Scenario s;
  s.name = root["name"] ? r.text(root["name"], "name") : detail::basename(name);
  read_world_map(r, root, name, s);
  if (const YAML::Node u = root["unknown"]) read_unknown(r, u, s);
  if (const YAML::Node movers = root["movers"]) read_movers(r, movers, s);
  if (root["dwa"]) s.navigator.dwa = detail::parse_dwa_node(root["dwa"], name);
  if (const YAML::Node pl = root["planner"]) read_planner(r, pl, s);
  if (const YAML::Node nv = root["navigator"]) read_navigator(r, nv, name, s);
  read_episode(r, root, s);
  return s;
}

Scenario read_scenario(const std::string& path) {
  return parse_scenario(detail::read_file(path, 1 << 20), path);
}

}  // namespace gridnav::config
