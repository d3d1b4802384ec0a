#pragma once
// Episode results and traces as JSON (the renderer and the replay page read these).
#include <string>

#include "gridnav/config/scenario.hpp"
#include "gridnav/sim/episode.hpp"

namespace gridnav::report {

/// One object: success, collision, timeout, no_path, time_s, path_length, min_clearance,
/// time_below_safe_s, replans, steps, mean_cycle_us, p50_cycle_us, p95_cycle_us, p99_cycle_us,
/// max_cycle_us.
std::string summary_json(const sim::EpisodeResult& r);

/// The summary with the scenario (map size, resolution, origin, start, goal, movers) and the
/// trace: one entry per step with t, x, y, yaw, v, omega, left, right (wheel speeds), subgoal,
/// gap, replan reason, revealed cells, mover positions; and the plans (t, reason, found, jump
/// points as cells, the smoothed reference in metres), the first at t = 0; the navigator's
/// sensor range, look-ahead, dt, horizon and speed limits. With EpisodeSpec::record_search also
/// each plan's "expanded" cells and each step's "rollouts" [[v, omega, admissible, chosen], ...],
/// sampled at the previous step's pose (the start's for the first). Wall-clock fields
/// (cycle times) are left out, so the same scenario gives the same bytes. Each step also has the
/// navigator's tracked movers ("tracked": [[x, y, vx, vy], ...]) and "evasive" / "holding" when
/// set; the result its "contacts". With `without_movers` (the same scenario run with no mover),
/// "without_movers": [[t, v, omega], ...] for the replay page's plots.
std::string trace_json(const config::Scenario& s, const sim::EpisodeResult& r,
                       const sim::EpisodeResult* without_movers = nullptr);

/// The scenario run once more with its movers taken out (its trace recorded), for trace_json's
/// without_movers.
sim::EpisodeResult run_without_movers(const config::Scenario& s);

}  // namespace gridnav::report
