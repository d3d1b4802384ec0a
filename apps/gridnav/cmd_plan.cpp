// gridnav plan: one query on one map.
#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.hpp"
#include "common.hpp"
#include "gridnav/core/costmap.hpp"
#include "gridnav/core/distance_field.hpp"
#include "gridnav/core/param_table.hpp"
#include "gridnav/core/path_poses.hpp"
#include "gridnav/io/map.hpp"
#include "gridnav/io/movingai.hpp"
#include "gridnav/io/path_formats.hpp"
#include "gridnav/io/rosmap.hpp"
#include "gridnav/report/render.hpp"
#include "gridnav/smooth/smoother.hpp"

namespace gridnav::app {
namespace {

struct PlanArgs {
  std::string map;
  std::string start, goal;
  double radius = 0.0;  // [m]
  bool json = false;
  std::string picture;  // --png FILE
  bool crop = false;    // --crop: the picture shows only the occupied area
  bool smooth = false;
  smooth::SmoothOptions smoothing;
  std::string spline = "approximate";  // --spline, read into smoothing.spline
  PlannerFlags flags;
  bool costmap = false;         // --costmap: nav2's inflation-layer costs (inscribed radius = --radius)
  CostmapParams cost;           // its inflation_radius and cost_scaling_factor
  std::string costmap_out;      // --costmap-out STEM: STEM.pgm + STEM.yaml (map_server raw mode)
  std::string frame = "cells";  // --start/--goal in cells, or metres in the map frame ("world")
  std::string format = "text";  // text, json (= --json) or nav-path
  std::string csv;              // --csv FILE: the path's poses x, y, yaw [m, m, rad]
  std::optional<double> resolution, threshold;  // what a map file may not say itself
  std::string origin;                           // --origin X,Y [m]
  bool allow_unknown = false;                   // --allow-unknown: unknown cells are free to plan through
};

io::MapLoadOptions load_options(const PlanArgs& a) {
  io::MapLoadOptions o;
  o.resolution = a.resolution;
  o.threshold = a.threshold;
  if (!a.origin.empty()) {
    const Pose2D p = parse_pose(a.origin, "--origin");
    o.origin = Point2D{p.x, p.y};
  }
  return o;
}

// Moving AI queries are written as .scen files write them: y counted down from the top row.
struct Frame {
  bool y_down = false;
  int32_t height = 0;
  Cell to_grid(Cell c) const { return y_down ? io::from_movingai(c, height) : c; }
  Cell to_user(Cell c) const { return y_down ? io::to_movingai(c, height) : c; }
};

// Why a start or goal cell (the user's frame) cannot be planned from: unknown, an obstacle, or
// too near one (or the map's edge) for the robot's radius.
std::string blocked_endpoint(const char* which, Cell user, Cell c, const io::MapData& map, double radius,
                             bool allow_unknown) {
  const std::string at = fmt::format("{} ({},{})", which, user.x, user.y);
  if (!allow_unknown && map.unknown.in_bounds(c) && map.unknown.blocked(c))
    return at + " is in unknown space (the map marks it unknown; --allow-unknown plans through it)";
  if (map.grid.blocked(c) && !(allow_unknown && map.unknown.in_bounds(c) && map.unknown.blocked(c)))
    return at + " is inside an obstacle";
  return fmt::format("{} is within {} m of an obstacle or the map's edge (--radius)", at, radius);
}

std::string describe(plan::PlanStatus s, Cell start, Cell goal, const io::MapData& map, const Frame& f,
                     double radius, bool allow_unknown) {
  switch (s) {
    case plan::PlanStatus::StartOutOfBounds:
      return fmt::format("start ({},{}) is outside the map", start.x, start.y);
    case plan::PlanStatus::GoalOutOfBounds:
      return fmt::format("goal ({},{}) is outside the map", goal.x, goal.y);
    case plan::PlanStatus::StartOccupied:
      return blocked_endpoint("start", start, f.to_grid(start), map, radius, allow_unknown);
    case plan::PlanStatus::GoalOccupied:
      return blocked_endpoint("goal", goal, f.to_grid(goal), map, radius, allow_unknown);
    case plan::PlanStatus::NoPath:
      return "no path between start and goal";
    case plan::PlanStatus::Timeout:
      return "the search ran out of its time budget";
    case plan::PlanStatus::Cancelled:
      return "the search was cancelled";
    case plan::PlanStatus::Ok:
      break;
  }
  return "ok";
}

// A point in metres of the map frame as the user's cell; off the map: an error naming the map's extent.
Cell world_cell(const Pose2D& p, const io::MapData& map, const Frame& f, const char* flag) {
  const Point2D o{map.origin.x, map.origin.y};
  const Cell c = cell_at({p.x, p.y}, o, map.resolution);
  if (!map.grid.in_bounds(c)) {
    throw std::invalid_argument(fmt::format(
        "{} ({:g}, {:g}) m is off the map, which spans x {:g} .. {:g} m and y {:g} .. {:g} m", flag, p.x, p.y,
        o.x, o.x + map.grid.width() * map.resolution, o.y, o.y + map.grid.height() * map.resolution));
  }
  return f.to_user(c);
}

// --start / --goal (cells, or with --frame world metres and an optional yaw), else the map's S / G
// marker; in the user's cell frame. `yaw` receives a yaw the user gave.
Cell endpoint(const PlanArgs& a, const std::string& text, const std::optional<Cell>& marker, const char* flag,
              const io::MapData& map, const Frame& f, std::optional<double>* yaw = nullptr) {
  if (!text.empty() && a.frame == "world") {
    bool has_yaw = false;
    const Pose2D p = parse_pose(text, flag, &has_yaw);
    if (yaw && has_yaw) *yaw = p.yaw;
    return world_cell(p, map, f, flag);
  }
  if (!text.empty()) return parse_cell(text, flag);
  if (marker) return f.to_user(*marker);
  throw std::invalid_argument(std::string(flag) + " X,Y is required (the map has no '" +
                              (std::string(flag) == "--start" ? "S" : "G") + "' marker)");
}

// The grid the planner searches: the map inflated by the radius, the map's edge counted as an
// obstacle; with --costmap the costs beside it (its lethal cells are the same: inscribed = --radius).
struct PlanningMap {
  Grid grid;
  std::optional<Costmap> costmap;
};

// The obstacles to plan round: the map's blocked cells, without its unknown ones when
// --allow-unknown makes them free (nav2's allow_unknown; they are not inflated either).
Grid obstacles(const PlanArgs& a, const io::MapData& map) {
  if (!a.allow_unknown || map.unknown.width() == 0) return map.grid;
  Grid g = map.grid;
  for (int32_t y = 0; y < g.height(); ++y)
    for (int32_t x = 0; x < g.width(); ++x)
      if (map.unknown.blocked(x, y)) g.set_blocked(x, y, false);
  return g;
}

PlanningMap planning_map(const PlanArgs& a, const io::MapData& map) {
  PlanningMap out;
  const Grid blocked = obstacles(a, map);
  out.grid = inflate(blocked, a.radius / map.resolution, true);  // the edge too, as the navigator
  if (!a.costmap) return out;
  CostmapParams p = a.cost;
  p.inscribed_radius = a.radius;
  out.costmap.emplace(blocked, map.resolution, p);
  if (!a.costmap_out.empty())
    io::write_ros_map(a.costmap_out, io::to_occupancy(*out.costmap, map.origin), io::RosMapMode::Raw);
  return out;
}

void draw_plan(const PlanArgs& a, const io::MapData& map, const plan::PlanQuery& query,
               const plan::PlanResult& r, const std::optional<smooth::SmoothResult>& curve,
               std::string_view planner) {
  report::PlanPicture pic;
  pic.map = &map.grid;
  pic.resolution = map.resolution;
  pic.origin = {map.origin.x, map.origin.y};
  pic.start = query.start;
  pic.goal = query.goal;
  pic.expanded = r.expanded_cells;
  pic.jump_points = r.waypoints;
  pic.path = r.cells;
  if (curve) {
    for (const auto& p : curve->samples) pic.curve.push_back({p.pose.x, p.pose.y});
  }
  report::RenderOptions o;
  o.crop = a.crop;
  o.title = fmt::format("{}: {}, {} expanded{}", std::filesystem::path(a.map).filename().string(), planner,
                        r.stats.expanded,
                        !r.ok()              ? std::string(", ") + std::string(plan::to_string(r.status))
                        : map.has_resolution ? fmt::format(", {:.2f} m", r.stats.length * map.resolution)
                                             : fmt::format(", {:.2f} cells", r.stats.length));
  report::render_plan(pic, a.picture, o);
}

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json curve_json(const smooth::SmoothResult& curve, double radius, const io::MapData& map,
                          const Frame& f) {
  nlohmann::json c;
  c["fallback"] = curve.fallback;
  c["length"] = curve.length;
  c["polyline_length"] = curve.polyline_length;
  c["length_increase"] = curve.length_increase;
  c["max_curvature"] = finite_or_null(curve.max_curvature);
  c["min_clearance"] = finite_or_null(curve.min_clearance);
  c["repaired"] = curve.repaired;
  c["radius"] = radius;
  c["fields"] = {"x", "y", "yaw", "s", "curvature"};
  // Samples in the user's frame: metres in the map frame, or for Moving AI maps cell units with y
  // counted down from the top edge (the continuous form of the .scen convention).
  const double height_m = map.grid.height() * map.resolution;
  nlohmann::json samples = nlohmann::json::array();
  for (const auto& p : curve.samples) {
    samples.push_back(f.y_down ? nlohmann::json{p.pose.x, height_m - p.pose.y, -p.pose.yaw, p.s, -p.curvature}
                               : nlohmann::json{p.pose.x, p.pose.y, p.pose.yaw, p.s, p.curvature});
  }
  c["samples"] = std::move(samples);
  return c;
}

nlohmann::json plan_json(const PlanArgs& a, const io::MapData& map, const Frame& f, const plan::PlanResult& r,
                         std::string_view planner) {
  nlohmann::json j;
  j["status"] = std::string(plan::to_string(r.status));
  j["planner"] = std::string(planner);
  j["length"] = r.stats.length;
  j["cost"] = r.stats.cost;
  j["expanded"] = r.stats.expanded;
  j["generated"] = r.stats.generated;
  j["scanned"] = r.stats.scanned;
  j["turns"] = r.stats.turns;
  j["time_us"] = r.stats.search_us;
  // jps-plus, jps2-plus, subgoal: the table or graph built before this query
  j["preprocess_us"] = r.stats.preprocess_us;
  j["preprocess_bytes"] = r.stats.preprocess_bytes;
  j["fallback"] = r.stats.fallback;
  j["searches"] = r.stats.searches;
  j["resolution"] = map.resolution;
  j["resolution_given"] = map.has_resolution;  // else 1 is a placeholder and no length is in metres
  if (map.has_resolution) j["length_m"] = r.stats.length * map.resolution;
  if (a.costmap) {
    j["costmap"] = {{"inscribed_radius", a.radius},
                    {"inflation_radius", a.cost.inflation_radius},
                    {"cost_scaling_factor", a.cost.cost_scaling_factor},
                    {"travel_multiplier", a.flags.cost_multiplier},
                    {"costs_used", plan::uses_costs(planner)}};
  }
  auto cells = [&](const std::vector<Cell>& v) {
    nlohmann::json out = nlohmann::json::array();
    for (const Cell c : v) {
      const Cell u = f.to_user(c);
      out.push_back({u.x, u.y});
    }
    return out;
  };
  j["waypoints"] = cells(r.waypoints);
  j["path"] = cells(r.cells);
  return j;
}

void print_plan(const plan::PlanResult& r, const io::MapData& map, const Frame& f,
                const std::optional<smooth::SmoothResult>& curve, std::string_view planner, bool costs) {
  fmt::print("planner   {}\nstatus    ok\nlength    {:.5f} cells{}\n", planner, r.stats.length,
             map.has_resolution ? fmt::format(" ({:.3f} m)", r.stats.length * map.resolution)
                                : std::string(" (the map gives no resolution)"));
  if (costs) fmt::print("cost      {:.5f} (with the costmap's costs)\n", r.stats.cost);
  fmt::print("expanded  {}\ngenerated {}\nscanned   {}\nturns     {}\ntime      {:.1f} us\n",
             r.stats.expanded, r.stats.generated, r.stats.scanned, r.stats.turns, r.stats.search_us);
  if (r.stats.preprocess_bytes > 0) {
    fmt::print("preprocessing {:.1f} ms, a {:.1f} MiB {} (before the search, not in its time)\n",
               r.stats.preprocess_us / 1000.0, double(r.stats.preprocess_bytes) / (1 << 20),
               preprocessing_name(planner));
  }
  if (r.stats.fallback) fmt::print("fallback  yes ({} searches)\n", r.stats.searches);
  std::string pts;
  for (const Cell c : r.waypoints) {
    const Cell u = f.to_user(c);
    pts += fmt::format(" ({},{})", u.x, u.y);
  }
  fmt::print("waypoints{}\n", pts);
  if (curve) {
    fmt::print(
        "smoothed  {:.3f} m ({:+.2f}% over the polyline), {} samples, max curvature {:.3f} "
        "1/m, min clearance {:.3f} m{}{}\n",
        curve->length, 100.0 * curve->length_increase, curve->samples.size(), curve->max_curvature,
        curve->min_clearance,
        curve->repaired > 0 ? fmt::format(", {} corners repaired", curve->repaired) : "",
        curve->fallback ? ", FALLBACK to the polyline" : "");
  }
}

// The path as poses in metres of the map frame: the smoothed samples, or every cell's centre
// heading to the next; the last takes the goal's yaw when one was given.
std::vector<Pose2D> path_poses(const plan::PlanResult& r, const io::MapData& map,
                               const std::optional<smooth::SmoothResult>& curve,
                               std::optional<double> goal_yaw) {
  std::vector<Pose2D> out = curve ? smooth::sample_poses(curve->samples)
                                  : cell_path_poses(r.cells, {map.origin.x, map.origin.y}, map.resolution);
  if (goal_yaw && !out.empty()) out.back().yaw = *goal_yaw;
  return out;
}

int run_plan(const PlanArgs& a) {
  const io::MapData map = io::load_map(a.map, load_options(a));
  if (!std::isfinite(a.radius) || a.radius < 0.0) {
    throw std::invalid_argument("--radius must be a finite number >= 0 [m]");
  }
  const Frame f{map.format == io::MapFormat::MovingAi, map.grid.height()};
  if (a.frame == "world" && map.origin.yaw != 0.0) {
    throw std::invalid_argument("--frame world: the map's origin has a yaw (" + number_text(map.origin.yaw) +
                                " rad); map_server ignores it and so does gridnav: give cells instead");
  }
  std::optional<double> goal_yaw;
  const Cell start = endpoint(a, a.start, map.start, "--start", map, f);
  const Cell goal = endpoint(a, a.goal, map.goal, "--goal", map, f, &goal_yaw);
  const PlanningMap planning = planning_map(a, map);
  plan::PlannerOptions options = a.flags.options();
  if (planning.costmap) {
    options.cost.costmap = &*planning.costmap;
    if (!plan::uses_costs(a.flags.planner)) {
      fmt::print(stderr,
                 "gridnav plan: note: {} plans on the costmap's lethal cells only (its pruning needs uniform "
                 "costs); astar or dijkstra read the costs\n",
                 a.flags.planner);
    }
  }
  auto planner = plan::make_planner(a.flags.planner, planning.grid, options);
  plan::PlanQuery query;
  query.start = f.to_grid(start);
  query.goal = f.to_grid(goal);
  query.time_budget = std::chrono::microseconds(int64_t(a.flags.timeout_ms * 1000.0));
  query.record_expanded = !a.picture.empty();
  const plan::PlanResult r = planner->plan(query);
  std::optional<smooth::SmoothResult> curve;
  if (a.smooth && r.ok()) {
    // Clearance is measured on the map itself, the robot radius being what it must keep.
    const ClearanceMap clearance(map.grid, map.resolution, {map.origin.x, map.origin.y});
    smooth::SmoothOptions o = a.smoothing;
    o.spline = smooth::parse_spline_kind(a.spline);
    o.radius = a.radius;
    curve = smooth::smooth_path(r.waypoints, clearance, o);
  }
  if (!a.picture.empty()) draw_plan(a, map, query, r, curve, planner->name());
  const std::vector<Pose2D> poses = r.ok() ? path_poses(r, map, curve, goal_yaw) : std::vector<Pose2D>{};
  if (!a.csv.empty() && r.ok()) io::write_poses_csv(a.csv, poses);
  if (a.format == "nav-path" && r.ok()) {
    fmt::print("{}\n", io::nav_path_json(poses));
  } else if (a.json || a.format == "json") {
    nlohmann::json j = plan_json(a, map, f, r, planner->name());
    if (!r.ok()) j["message"] = describe(r.status, start, goal, map, f, a.radius, a.allow_unknown);
    if (curve) j["smooth"] = curve_json(*curve, a.radius, map, f);
    j["frame"] = a.frame;
    j["origin"] = {map.origin.x, map.origin.y, map.origin.yaw};
    nlohmann::json m = nlohmann::json::array();
    for (const Pose2D& p : poses) m.push_back({p.x, p.y, p.yaw});
    j["poses_m"] = std::move(m);
    fmt::print("{}\n", j.dump());
  } else if (r.ok()) {
    print_plan(r, map, f, curve, planner->name(), planning.costmap && plan::uses_costs(a.flags.planner));
  } else {
    fmt::print(stderr, "gridnav plan: {}: {}\n", plan::to_string(r.status),
               describe(r.status, start, goal, map, f, a.radius, a.allow_unknown));
  }
  return r.ok() ? kExitOk : kExitNoAnswer;
}

}  // namespace

void add_plan_command(CLI::App& root, Action& run) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* sub = root.add_subcommand("plan", "Plan one path on a map");
  sub->add_option("--map", args->map, "Map file: .map (Moving AI), .yaml (ROS), .npy, ASCII")->required();
  sub->add_option(
      "--start", args->start,
      "Start cell X,Y [cells] (Moving AI maps: as a .scen line writes it, y down; others: y up); with "
      "--frame world X,Y[,YAW] in metres of the map frame (y up)");
  sub->add_option("--goal", args->goal, "Goal, as --start (with --frame world, a yaw sets the last pose's)");
  sub->add_option("--frame", args->frame,
                  "What --start and --goal are: cells, or world (metres in the map frame)")
      ->capture_default_str()
      ->check(CLI::IsMember({"cells", "world"}));
  sub->add_option(
         "--format", args->format,
         "Output: text, json (as --json) or nav-path (a nav_msgs/Path as JSON: frame_id map, poses with "
         "quaternions)")
      ->capture_default_str()
      ->check(CLI::IsMember({"text", "json", "nav-path"}));
  sub->add_option("--csv", args->csv,
                  "Write the path's poses to this CSV file: x, y [m], yaw [rad] (map frame)");
  sub->add_option(
      "--resolution", args->resolution,
      "[m / cell] for a map without one (.npy, .map, ASCII, a bare image; a ROS YAML gives its own)");
  sub->add_option("--origin", args->origin,
                  "X,Y [m]: cell (0, 0)'s lower-left corner, for a map without one");
  sub->add_option(
      "--threshold", args->threshold,
      ".npy: a cell at or above this value is blocked (a float array needs it; default: nonzero)");
  sub->add_flag("--allow-unknown", args->allow_unknown,
                "Plan through the cells the map marks unknown (nav2's allow_unknown; they are not inflated)");
  sub->add_option("--radius", args->radius, "Robot radius [m]; the map is inflated by it")
      ->capture_default_str();
  sub->add_flag("--json", args->json, "Print one JSON object");
  sub->add_option("--png", args->picture,
                  "Draw the map, the expanded nodes, jump points, path (and the --smooth curve) into this "
                  "picture (.png or .svg)");
  sub->add_flag("--crop", args->crop,
                "--png: show only the occupied area (the free cells with the path and search, one cell of "
                "margin; a ROS map's unknown margin left out)");
  sub->add_flag("--smooth", args->smooth,
                "Smooth the path with a cubic B-spline kept --radius from obstacles");
  sub->add_option("--smooth-spacing", args->smoothing.sample_spacing,
                  "Arc-length spacing of the smoothed samples [m]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--spline", args->spline,
                  "approximate: the control polygon's points are the B-spline's control points (it cuts "
                  "corners); interpolate: the curve passes through them (the paper's interpolation)")
      ->capture_default_str()
      ->check(CLI::IsMember({"approximate", "interpolate"}));
  sub->add_option("--densify", args->smoothing.densify,
                  "Control point spacing along a segment: at least one every this many [cells]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  args->flags.planner = "jps";  // exact: a new user gets the shortest path
  args->flags.add_to(*sub, true);
  sub->add_flag(
      "--costmap", args->costmap,
      "Plan on a nav2-style costmap (lethal 254, inscribed 253 within --radius, 252 exp(-k (d - radius)) out "
      "to --inflation-radius): astar and dijkstra add the costs (--cost-multiplier), JPS keeps to the "
      "lethal cells");
  sub->add_option("--inflation-radius", args->cost.inflation_radius,
                  "Costmap: costs fall off out to here [m]")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  sub->add_option("--cost-scaling-factor", args->cost.cost_scaling_factor,
                  "Costmap: the exponential fall-off's rate k [1/m]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option(
      "--costmap-out", args->costmap_out,
      "Costmap: write it as STEM.pgm + STEM.yaml (map_server raw mode: nav2's occupancy 0..100, 255 "
      "unknown)");
  sub->callback([args, &run] { run = [args] { return run_plan(*args); }; });
}

}  // namespace gridnav::app
