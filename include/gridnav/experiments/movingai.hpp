#pragma once
// The Moving AI benchmark (Sturtevant 2012) as an experiment: each planner on the queries of a
// .scen file, its paths checked for validity and against the file's optimum. `gridnav bench
// scen`, `gridnav paper` and Python's movingai_file run it from here.
#include <cstdint>
#include <string>
#include <vector>

#include "gridnav/core/grid.hpp"
#include "gridnav/experiments/record.hpp"
#include "gridnav/io/movingai.hpp"
#include "gridnav/plan/planner.hpp"

namespace gridnav::experiments {

/// One row of a table: a planner (plan::make_planner's name) with its options, under a label.
struct PlannerEntry {
  std::string label;  // e.g. jps-imp:prune
  std::string planner;
  plan::PlannerOptions options;
};

/// jps-improved with the quadrant pruning only ("jps-imp:prune"), the sine weight only
/// ("jps-imp:weight") and neither ("jps-imp:none"; still the Euclidean heuristic), from `base`.
std::vector<PlannerEntry> ablation_entries(const plan::PlannerOptions& base);

/// The label of jps-improved at the literal reading's k (plan::kLiteralWeightScale), beside the
/// default (the README rule's k).
inline constexpr const char* kLiteralLabel = "jps-improved k=1";
/// jps-improved from `base` with the literal k, labelled kLiteralLabel.
PlannerEntry literal_weight_entry(const plan::PlannerOptions& base);

/// One planner's figures over a set of queries.
struct Tally {
  std::string planner;  // the entry's label
  int64_t queries = 0, optimal = 0, suboptimal = 0, failed = 0, invalid = 0, fallbacks = 0;
  /// Valid paths shorter than the file's optimum: the optimum in the file is wrong (not counted
  /// as optimal, nor invalid); the .scen lines of the first few.
  int64_t optimum_wrong = 0;
  std::vector<int64_t> optimum_wrong_lines;
  double max_ratio = 0.0, ratio_sum = 0.0, expanded_sum = 0.0;
  std::vector<double> times_us;  // every query's search time
  /// A preprocessed planner's (jps-plus, jps2-plus, subgoal) table or graph builds, not in
  /// times_us: their time summed over the files [us] and the largest [bytes].
  int builds = 0;
  double preprocess_us = 0.0;
  size_t preprocess_bytes = 0;

  /// Adds another set's figures (the lines of the first few wrong optima are not merged).
  void add(const Tally& o);
  /// Counts one query.
  void add(const QueryOutcome& q);
  int64_t answered() const { return queries - failed; }
  double mean_ratio() const { return answered() > 0 ? ratio_sum / double(answered()) : 0.0; }
  double mean_us() const;
  double p95_us() const;
  double mean_expanded() const { return queries > 0 ? expanded_sum / double(queries) : 0.0; }
};

/// The map of a .scen file: the file its map column names, beside the .scen, or the .scen's name
/// without ".scen". Throws io::ParseError naming what was tried.
std::string find_map(const std::string& scen, const std::vector<io::ScenQuery>& queries);

/// 16 hex digits of a hash of every option of a planner entry (its planner's name and each
/// field of PlannerOptions but the costmap): the same digest is the same planner.
std::string planner_digest(const PlannerEntry& entry);

/// Every `every`-th query (from the first) with one planner, a time budget of timeout_ms a query
/// (0: none); each path checked for validity and its length against the optimum. With `hooks`,
/// only the queries of hooks.shard (the k-th query run is shard k mod N + 1's) that hooks.recorded
/// does not have, each one's record (suite "scen", group `group`, the entry's label, the query's
/// .scen line as index) to hooks.on_record.
Tally run_planner(const PlannerEntry& entry, const Grid& grid, const std::vector<io::ScenQuery>& queries,
                  int64_t every, double timeout_ms, const CampaignHooks& hooks = {},
                  const std::string& group = "");

/// The .scen files of `path`: the file itself, or every .scen under the directory, sorted.
/// Throws std::invalid_argument for a directory without one.
std::vector<std::string> scen_files(const std::string& path);

/// Every planner on one .scen file.
struct ScenFileResult {
  std::string file;
  std::string map;  // the map file read
  int32_t width = 0, height = 0;
  size_t queries = 0;          // in the file (every `every`-th was run)
  std::vector<Tally> tallies;  // one per planner, in order
};

/// Reads `file` and its map (`map`, or find_map's), checks that every query fits the map, then
/// runs each planner (run_planner). Throws io::ParseError for a bad file or a query for another
/// map size, std::invalid_argument for every < 1. The records' group is the file's name.
ScenFileResult run_scen_file(const std::string& file, const std::string& map,
                             const std::vector<PlannerEntry>& planners, int64_t every, double timeout_ms,
                             const CampaignHooks& hooks = {});

}  // namespace gridnav::experiments
