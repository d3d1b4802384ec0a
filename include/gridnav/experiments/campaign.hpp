#pragma once
// Campaigns: a suite spread over runs and machines (record.hpp has the records and shards). The
// records of many runs, sharded or resumed, merge into the summaries one run of all of them
// gives: the same numbers, in the same order.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gridnav/experiments/movingai.hpp"
#include "gridnav/experiments/record.hpp"
#include "gridnav/experiments/smoothing.hpp"
#include "gridnav/report/stats.hpp"
#include "gridnav/sim/navigator.hpp"

namespace gridnav::experiments {

/// 16 hex digits of a 64-bit FNV-1a hash of every parameter of `p`'s tables (robot, DWA,
/// navigator, tracker; numbers exactly, "%.17g"), its planner and footprint: the same digest is
/// the same navigator.
std::string params_digest(const sim::NavigatorParams& p);

/// The summary of one (suite, group, evaluation, seed, params): what one run of the suite
/// reports for it, made from its records.
struct CampaignSummary {
  RecordKey key;  // index 0; for the total over a suite's .scen files, group "all" and params ""
  report::OutcomeSummary summary;                          // of episodes
  std::optional<Tally> tally;                              // of queries (bench scen): then `summary` is empty
  std::optional<SmoothTally> paths;                        // of smoothed paths (bench smooth): the same
  std::optional<report::OutcomeSummary> tuning, held_out;  // where the records have splits
  std::optional<double> score;                             // the mean of the records' scores
  std::vector<std::pair<size_t, std::string>> failures;    // (index, miss) in index order
  /// Against the group's first evaluation (same suite, group, seed) on the indices both have.
  std::optional<report::Paired> paired;
  std::string paired_with;
};

/// The summaries of a set of records, each group's episodes in index order, the summaries in the
/// order their first records come. The records of shards 1..N (in that order) of a run merge to
/// exactly the summaries of the unsharded run. Throws std::invalid_argument naming the key (and
/// the sources) of a record that comes twice, and a set with records of more than one kind. The
/// queries of more than one .scen file also get a total a planner (group "all") and the smoothed
/// paths of the Moving AI files theirs ("movingai (all files)"), each after the last summary of
/// its suite, as bench scen and bench smooth print them.
std::vector<CampaignSummary> merge_records(const std::vector<Record>& records);

}  // namespace gridnav::experiments
