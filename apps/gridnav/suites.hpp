#pragma once
// The benchmark suites as functions: `gridnav bench ...` prints what they return, `gridnav paper`
// puts it into the report.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gridnav/io/movingai.hpp"
#include "gridnav/plan/planner.hpp"

namespace gridnav::app {

// ---- Moving AI (.scen) ----

/// One row of a table: a planner with its options.
struct Entry {
  std::string label;
  std::string planner;
  plan::PlannerOptions options;
};

/// Per planner figures over a set of queries.
struct Tally {
  std::string planner;
  int64_t queries = 0, optimal = 0, suboptimal = 0, failed = 0, invalid = 0, fallbacks = 0;
  /// Valid paths shorter than the file's optimum: the optimum in the file is wrong (not counted
  /// as optimal, nor invalid); the .scen lines of the first few.
  int64_t optimum_wrong = 0;
  std::vector<int64_t> optimum_wrong_lines;
  double max_ratio = 0.0, ratio_sum = 0.0, expanded_sum = 0.0;
  std::vector<double> times_us;

  void add(const Tally& o) {
    queries += o.queries;
    optimal += o.optimal;
    suboptimal += o.suboptimal;
    failed += o.failed;
    invalid += o.invalid;
    fallbacks += o.fallbacks;
    optimum_wrong += o.optimum_wrong;
    max_ratio = std::max(max_ratio, o.max_ratio);
    ratio_sum += o.ratio_sum;
    expanded_sum += o.expanded_sum;
    times_us.insert(times_us.end(), o.times_us.begin(), o.times_us.end());
  }
  int64_t answered() const { return queries - failed; }
  double mean_ratio() const { return answered() > 0 ? ratio_sum / double(answered()) : 0.0; }
  double mean_us() const {
    double s = 0.0;
    for (const double t : times_us) s += t;
    return times_us.empty() ? 0.0 : s / double(times_us.size());
  }
  double p95_us() const {
    if (times_us.empty()) return 0.0;
    std::vector<double> t = times_us;
    const size_t k = size_t(std::ceil(0.95 * double(t.size()))) - 1;
    std::nth_element(t.begin(), t.begin() + std::ptrdiff_t(k), t.end());
    return t[k];
  }
  double mean_expanded() const { return queries > 0 ? expanded_sum / double(queries) : 0.0; }
};

/// jps-improved with the quadrant pruning only ("jps-imp:prune"), the sine weight only
/// ("jps-imp:weight") and neither ("jps-imp:none"; still the Euclidean heuristic), from `base`.
std::vector<Entry> ablation_entries(const plan::PlannerOptions& base);

/// The map of a .scen file: the file its map column names, beside the .scen, or the .scen's name
/// without ".scen". Throws io::ParseError naming what was tried.
std::string find_map(const std::string& scen, const std::vector<io::ScenQuery>& queries);

/// Runs every `every`-th query with one planner (the time budget: timeout_ms, 0 none) and checks
/// each path's validity and length against the optimum.
Tally run_planner(const Entry& entry, const Grid& grid, const std::vector<io::ScenQuery>& queries,
                  int64_t every, double timeout_ms);

// ---- BARN ----

struct BarnArgs {
  std::string data = "../shared/data/barn";
  std::string worlds = "all";       // all | eval (the 50 evaluation worlds 0, 6, ..., 294)
  std::string evaluation = "both";  // classic | improved | both
  bool known = false;               // the field's obstacles known from the start
  int jobs = 0;
  bool json = false;
  bool ablation = false;
  std::string dwa_set;
  std::string navigator_set;
};

/// One summary per evaluation: dwa, outcome_json's fields, score, tuning and held_out (the
/// same for the even worlds, where parameters were chosen, and the odd ones), wall time,
/// threads, failures [[world, "collision"|"timeout"], ...].
std::vector<nlohmann::json> barn_suite(const BarnArgs& a);

// ---- MRPB ----

struct MrpbArgs {
  std::string data = "../shared/data/mrpb";
  std::string evaluation = "both";
  bool ablation = false;
  std::string dwa_set;
  std::string navigator_set;
  int jobs = 0;
  bool json = false;
  std::string traces;                   // a directory for one trace JSON per case, or empty
  std::vector<std::string> ros_params;  // ROS parameter files: each evaluation again with them
};

struct MrpbRun {
  std::string dwa;                    // classic | improved | an ablation
  std::vector<nlohmann::json> cases;  // scene, test, success, collision, no_path, time_s, ...
  int success = 0, collision = 0;
  nlohmann::json summary;  // outcome_json of all cases; tuning (test 1), held_out (2, 3)
};

std::vector<MrpbRun> mrpb_suite(const MrpbArgs& a);

// ---- randomized dynamic worlds ----

struct DynamicArgs {
  int count = 100;
  uint64_t seed = 1;
  std::string evaluation = "both";
  int jobs = 0;
  bool json = false;
  bool ablation = false;      // also classic-goal and the improved evaluation without each part
  std::string dwa_set;        // DWA parameters over the suite's (YAML)
  std::string navigator_set;  // navigator parameters over the suite's (YAML)
  std::string traces;         // a directory for the trace of every world that was not reached, or empty
};

/// One summary per evaluation and level: dwa, level, movers, speeds, outcome_json's fields,
/// reached (per world), paired (against the first evaluation, McNemar), wall time, threads.
std::vector<nlohmann::json> dynamic_suite(const DynamicArgs& a);

// ---- the paper's dynamic scenarios with random mover phases ----

struct PhasesArgs {
  std::vector<std::string> scenarios;  // empty: the three *_dynamic.yaml of experiments
  std::string experiments = "experiments";
  int phases = 100;
  uint64_t seed = 1;
  std::string evaluation = "both";
  bool ablation = false;
  std::string dwa_set;
  std::string navigator_set;
  int jobs = 0;
  bool json = false;
  std::string traces;  // a directory for the trace of every draw that was not reached, or empty
};

/// One summary per scenario and evaluation: scenario, dwa, phases, outcome_json's fields,
/// reached (per draw), failures [[draw, "collision"|"timeout"]], paired (McNemar against the
/// first evaluation), wall time. The improved evaluation is the paper preset, the classic the
/// classic one, each with the scenario's robot.
std::vector<nlohmann::json> phases_suite(const PhasesArgs& a);

}  // namespace gridnav::app
