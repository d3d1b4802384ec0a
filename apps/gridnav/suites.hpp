#pragma once
// The benchmark suites as the command line runs them: `gridnav bench ...` prints the JSON rows
// these return (`gridnav paper` takes the experiments' typed results instead: paper/paper.hpp).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "campaign.hpp"
#include "gridnav/experiments/smoothing.hpp"

namespace gridnav::app {

// ---- smoothing ----

/// A suite's row of `bench smooth --json` (and `bench merge`): suite, radius_cells, paths,
/// violations, fallbacks, repaired, least_margin_cells, median_increase, max_increase,
/// median_max_curvature.
nlohmann::json smooth_tally_json(const experiments::SmoothTally& t);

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
  CampaignFlags campaign;  // --jsonl, --shard, --resume
};

/// One summary per evaluation: dwa, outcome_json's fields, score, tuning and held_out (the
/// same for the even worlds, where parameters were chosen, and the odd ones), wall time,
/// threads, failures [[world, "collision"|"timeout"], ...].
std::vector<nlohmann::json> barn_suite(const BarnArgs& a, std::string& note);

// ---- MRPB ----

struct MrpbArgs {
  std::string data = "../shared/data/mrpb";
  std::vector<std::string> scenes;  // empty: every scene
  std::string evaluation = "both";
  bool ablation = false;
  std::string dwa_set;
  std::string navigator_set;
  int jobs = 0;
  bool json = false;
  std::string traces;                   // a directory for one trace JSON per case, or empty
  std::vector<std::string> ros_params;  // ROS parameter files: each evaluation again with them
  CampaignFlags campaign;               // --jsonl, --shard, --resume
};

struct MrpbRun {
  std::string dwa;                    // classic | improved | an ablation
  std::vector<nlohmann::json> cases;  // scene, test, success, collision, no_path, time_s, ...
  int success = 0, collision = 0;
  nlohmann::json summary;  // outcome_json of all cases; tuning (test 1), held_out (2, 3)
};

std::vector<MrpbRun> mrpb_suite(const MrpbArgs& a, std::string& note);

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
  CampaignFlags campaign;     // --jsonl, --shard, --resume
};

/// One summary per evaluation and level: dwa, level, movers, speeds, outcome_json's fields,
/// reached (per world), paired (against the first evaluation, McNemar), wall time, threads.
std::vector<nlohmann::json> dynamic_suite(const DynamicArgs& a, std::string& note);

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
  std::string traces;      // a directory for the trace of every draw that was not reached, or empty
  CampaignFlags campaign;  // --jsonl, --shard, --resume
};

/// One summary per scenario and evaluation: scenario, dwa, phases, outcome_json's fields,
/// reached (per draw), failures [[draw, "collision"|"timeout"]], paired (McNemar against the
/// first evaluation), wall time. The improved evaluation is the paper preset, the classic the
/// classic one, each with the scenario's robot.
std::vector<nlohmann::json> phases_suite(const PhasesArgs& a, std::string& note);

}  // namespace gridnav::app
