#pragma once
// Pieces the subcommands share.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "gridnav/core/types.hpp"
#include "gridnav/experiments/barn.hpp"
#include "gridnav/experiments/suite.hpp"
#include "gridnav/plan/planner.hpp"
#include "gridnav/report/stats.hpp"
#include "gridnav/sim/episode.hpp"
#include "gridnav/sim/navigator.hpp"

namespace gridnav::app {

/// Exit codes: 0 done, 1 the query has no answer (no path, blocked start, ...), 2 bad input.
inline constexpr int kExitOk = 0;
inline constexpr int kExitNoAnswer = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitOutputFailed = 3;  // an output could not be written (the old one stays)

/// Parses "X,Y" (integers); throws std::invalid_argument naming `what`.
Cell parse_cell(const std::string& text, const std::string& what);
/// "X,Y" or "X,Y,YAW" [m, m, rad], finite; throws std::invalid_argument naming `what`. `has_yaw`
/// (optional) tells whether the yaw was given.
Pose2D parse_pose(const std::string& text, const std::string& what, bool* has_yaw = nullptr);

/// Planner options as the command line sets them.
struct PlannerFlags {
  std::string planner = "jps-improved";
  bool no_pruning = false;
  std::string weight = "one-plus-sine";
  std::string heuristic = "euclidean";
  bool no_reopen = false;
  bool defer_pruned = false;
  double weight_scale = plan::ImprovedJpsOptions{}.weight_scale;
  bool no_fallback = false;
  double turn_penalty = 0.5;
  double timeout_ms = 0.0;
  double cost_multiplier = 2.0;  // nav2 Smac 2D's cost_travel_multiplier

  void add_to(CLI::App& app, bool planner_flag);
  /// Throws std::invalid_argument for an unknown weight or heuristic name.
  plan::PlannerOptions options() const;
};

/// Peak resident memory of this process [MiB].
double peak_rss_mib();

/// What a preprocessed planner builds, for the lines that report it: "subgoal graph" for
/// subgoal, else (jps-plus, jps2-plus) "jump table".
inline const char* preprocessing_name(std::string_view planner) {
  return planner == "subgoal" ? "subgoal graph" : "jump table";
}

/// How the suites run their episodes from the command line: on `jobs` threads with the progress
/// line, and with `traces` (a directory, or empty) the trace of every episode not reached
/// written there (the directory made at the first).
experiments::RunOptions run_options(int jobs, const std::string& traces);
/// The progress line "LABEL: k/n" on stderr when it is a terminal, for the experiments' progress
/// callbacks (the last, done == n, ends the line).
void progress_line(const std::string& label, size_t done, size_t n);

// The suites' evaluations and threads (experiments/suite.hpp).
using experiments::Evaluation;
using experiments::evaluation_navigator;
using experiments::thread_count;
/// experiments::evaluations for --dwa and --ablation.
inline std::vector<Evaluation> dwa_evaluations(const std::string& which, bool ablation = false) {
  return experiments::evaluations(which, ablation, "--dwa");
}
/// Adds --dwa, --ablation and --dwa-set to a suite's subcommand.
/// And --navigator-set (the scenario's navigator: keys and planner, over the suite's).
void add_evaluation_flags(CLI::App& sub, std::string& dwa, bool& ablation, std::string& dwa_set,
                          std::string& navigator_set);

/// The external suites' navigator (experiments/barn.hpp).
using experiments::suite_navigator;

/// A suite's summary as JSON: success, collision and timeout rates with their 95% intervals
/// (*_ci: [lo, hi]), collisions_moving / collisions_hit, mean_time_s, mean_min_clearance, and the
/// control cycle (cycle_mean_us, cycle_p99_us, cycle_max_us).
nlohmann::json outcome_json(const report::OutcomeSummary& s);
/// A suite's failures, [[index, "collision"|"timeout"], ...].
template <class Index>
nlohmann::json failures_json(const std::vector<std::pair<Index, std::string>>& failures) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [index, why] : failures) out.push_back({index, why});
  return out;
}
/// "success 97.0% [93.2, 98.7], collision 1.0% [...] (1 driving into it, 0 hit), timeout ...,
/// cycle 150 / 900 / 2000 us (mean / p99 / max)" (the cycle only where j has cycle_mean_us).
std::string outcome_text(const nlohmann::json& j);

/// Writes a case's trace (report::trace_json) as dir/name.json, through a temporary file renamed
/// into place (a failed write leaves no half-written trace). Throws std::runtime_error naming
/// the file.
void write_case_trace(const std::string& dir, const std::string& name, const sim::World& world,
                      const sim::EpisodeSpec& spec, const sim::NavigatorParams& params,
                      const sim::EpisodeResult& result);

}  // namespace gridnav::app
