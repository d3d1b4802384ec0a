#pragma once
// The measurements of `gridnav paper` as an experiment: the paper's Table 2 on its three maps and
// on the Moving AI sets, and its dynamic runs. The report (paper/paper.hpp, `gridnav paper`)
// and Python's paper_map_table, movingai_tables and paper_dynamic_run are made from them.
#include <string>
#include <vector>

#include "gridnav/config/scenario.hpp"
#include "gridnav/experiments/movingai.hpp"
#include "gridnav/plan/planner.hpp"
#include "gridnav/sim/encounters.hpp"
#include "gridnav/sim/episode.hpp"
#include "gridnav/smooth/smoother.hpp"

namespace gridnav::experiments {

/// One planner on one map: its answer (kept for the pictures) and its search time.
struct PlannerRun {
  std::string label;        // astar, jps, bijps, jps-improved, jps-imp:prune, ...
  plan::PlanResult result;  // with the expanded cells
  double length_m = 0.0;
  double ratio = 0.0;          // length / the optimum (Dijkstra's)
  double time_us = 0.0;        // mean over the runs of the mean search time in each run
  double time_min_us = 0.0;    // the fastest run's
  std::vector<double> run_us;  // each run's mean search time
  int repeats = 0;             // searches in each run (enough for >= 2 ms)
};

/// One planner's path smoothed one way (the paper smooths every planner's path).
struct SplineRun {
  std::string planner;  // astar, jps, bijps, jps-improved
  smooth::SplineKind kind = smooth::SplineKind::Approximate;
  double length_increase = 0.0;  // the curve's length / the polyline's - 1
  bool fallback = false;         // the curve could not be kept clear: the polyline
};

/// Table 2 on one of the paper's maps (from its static scenario; the map as a point robot's
/// grid, start and goal the scenario's cells).
struct MapTable {
  std::string name;  // simple, standard, complex
  config::Scenario scenario;
  Cell start, goal;
  double optimal_m = 0.0;
  std::vector<PlannerRun> planners;  // astar, jps, bijps, jps-improved, then the ablation
  smooth::SmoothResult curve;        // the B-spline of jps-improved's jump points (approximating)
  double curve_radius_m = 0.0;       // the clearance it keeps: sqrt(2)/2 cell (never in a wall)
  std::vector<SplineRun> splines;    // astar, jps, bijps, jps-improved, each approximated, then interpolated
  const PlannerRun& run(const std::string& label) const;
};

/// Runs Table 2 on `experiments/scenarios/<name>_static.yaml`: each planner `runs` times.
MapTable map_table(const std::string& experiments, const std::string& name, int runs);

/// Table 2 on one Moving AI set (a directory of .scen files and maps): every `every`-th query.
struct SetTable {
  std::string name;
  int maps = 0;
  std::vector<Tally> tallies;  // astar, jps, bijps, jps-improved, then the ablation
  const Tally& tally(const std::string& label) const;
};

/// The planners of the paper's Table 2 and its ablation, with the default options: astar, jps,
/// bijps, jps-improved, the rule's k, then ablation_entries.
std::vector<PlannerEntry> table2_entries();

/// One table per subdirectory of `movingai` holding .scen files, sorted by name, then "all".
std::vector<SetTable> movingai_tables(const std::string& movingai, int64_t every);
/// The same with other planners than Table 2's.
std::vector<SetTable> movingai_tables(const std::string& movingai, int64_t every,
                                      const std::vector<PlannerEntry>& entries);

/// Times one query: `runs` runs, each the mean of enough repeats for >= 2 ms of searching (a
/// 50 x 50 map's search takes microseconds); fills time_us (the runs' mean), time_min_us, run_us
/// and repeats.
void time_planner(plan::GlobalPlanner& planner, const plan::PlanQuery& query, int runs, PlannerRun& out);

/// One dynamic scenario driven `runs` times with one DWA evaluation (the same trajectory each
/// time: the simulation is deterministic; the runs measure the compute time).
struct DynamicRun {
  std::string scenario;       // e.g. standard_dynamic
  std::string dwa;            // improved (the scenario's paper preset) | classic
  sim::EpisodeResult result;  // the first run's, with its trace
  std::string trace_json;
  size_t reference_points = 0;             // of the first plan's smoothed path
  double reference_length = 0.0;           // [m]
  double cycle_us = 0.0;                   // mean control cycle over the runs
  double run_ms = 0.0;                     // mean compute time of a whole run (navigator steps only)
  std::vector<sim::Encounter> encounters;  // attributed against the run without movers
  double chatter = 0.0;                    // [1/s] sim::angular_chatter of the first run
  double chatter_alone = 0.0;              // [1/s] the same without movers
};

DynamicRun dynamic_run(const std::string& experiments, const std::string& name, bool improved, int runs);

}  // namespace gridnav::experiments
