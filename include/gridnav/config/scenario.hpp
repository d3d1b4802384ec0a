#pragma once
// Simulation scenarios from YAML: the world, the start and goal, the robot and planner settings.
#include <cstdint>
#include <string>
#include <string_view>

#include "gridnav/sim/episode.hpp"
#include "gridnav/sim/navigator.hpp"
#include "gridnav/sim/world.hpp"

namespace gridnav::config {

struct Scenario {
  std::string name;
  sim::World world;
  sim::EpisodeSpec episode;
  sim::NavigatorParams navigator;
  uint64_t seed = 0;
};

/// Reads a scenario:
///
///     map: maps/standard.txt        # relative to the scenario file; any load_map format
///     resolution: 1.0               # [m/cell], overrides the map's
///     origin: [0, 0]                # [m]
///     cell_shape: square            # or disc
///     start: [2.5, 2.5, 0.0]        # [m, m, rad]
///     goal: [45.5, 45.5]            # [m]
///     time_limit: 300               # [s]
///     d_safe: 0.5                   # [m]
///     seed: 1
///     dwa: {preset: paper, ...}     # as read_dwa_params (robot: under it)
///     planner: {name: jps-improved, pruning: true, weight: one-plus-sine, heuristic: euclidean}
///     navigator: {lookahead: 1.5, adaptive_lookahead: false, goal_tolerance: 0.3,
///                 deviation: 1.0, stall_time: 10, stall_progress: 0.3, sensor_range: 3,
///                 line_of_sight: false, sensing_speed_limit: true, replan: true,
///                 inflation: -1, tight_fallback: true, recovery_time: 4}
///     unknown: {cells: [[x, y], ...], rects: [[x0, y0, x1, y1], ...]}   # cells, y up
///     movers:
///       - {shape: disc, radius: 0.5, speed: 0.5, waypoints: [[18.5, 40.5], [10.5, 40.5]]}
///       - {shape: box, half_extent: [0.5, 0.5], speed: 0.4, waypoints: [...], loop: true}
///
/// Unknown keys, missing required keys (map, start, goal), bad values, a start or goal outside
/// the map or inside an obstacle: a ParseError naming the file, the line and the key.
Scenario parse_scenario(std::string_view yaml, const std::string& name);
Scenario read_scenario(const std::string& path);

/// `base` with the keys of a YAML mapping applied: the scenario's `navigator:` keys, and
/// `planner: NAME`; for a suite's --navigator-set. ParseError naming `name` and the key otherwise.
sim::NavigatorParams override_navigator_params(const sim::NavigatorParams& base, std::string_view yaml,
                                               const std::string& name);

/// A robot preset (experiments/robots/*.yaml): `base: NAME` (the preset it builds on, which the
/// caller applies first: robot_preset_base), `dwa:` (DWA keys, the robot's nested under `robot:`;
/// no `preset:`, the evaluation chooses it) and `navigator:` (a scenario's navigator keys) over
/// `base`, then for the improved evaluation the `improved:` block's `dwa:` and `navigator:`.
/// ParseError naming `name`, the line and the key otherwise.
sim::NavigatorParams apply_robot_preset(const sim::NavigatorParams& base, std::string_view yaml,
                                        const std::string& name, bool improved);
/// The `base:` of a robot preset, or "" when it has none.
std::string robot_preset_base(std::string_view yaml, const std::string& name);

/// Why the episode's start (or goal) cannot be used in the scenario's world, or "" when it can:
/// the start must leave the robot disc free of the static obstacles, the map edge and the movers
/// at t = 0; the goal must be free and the disc must fit within goal_tolerance of it. One rule,
/// for the YAML reader and for scenarios built in code (Python).
std::string start_problem(const Scenario& s);
std::string goal_problem(const Scenario& s);

}  // namespace gridnav::config
