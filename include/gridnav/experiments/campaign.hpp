#pragma once
// Campaigns: a suite spread over runs and machines. Every episode a suite runs is one record (one
// JSON line): what made it (suite, set of worlds, evaluation, index, seed, a digest of the
// navigator's parameters) and what came of it. A run can make one deterministic slice of the
// episodes (a shard) and leave out those already recorded (resume), and the records of many runs
// merge into the summaries one run of all of them gives: the same numbers, in the same order.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gridnav/report/stats.hpp"
#include "gridnav/sim/navigator.hpp"

namespace gridnav::experiments {

/// One deterministic slice of every set of worlds: the k-th episode of a set (k from 0, in the
/// set's order) is shard (k mod count) + 1's.
struct Shard {
  size_t index = 1, count = 1;  // 1 <= index <= count
  bool has(size_t i) const { return i % count == index - 1; }
};
/// "I/N" with 1 <= I <= N <= 100000; throws std::invalid_argument naming --shard otherwise.
Shard parse_shard(const std::string& text);

/// What made one episode. Two records with the same key are the same episode.
struct EpisodeKey {
  std::string suite;       // dynamic | phases | barn | mrpb
  std::string group;       // its set of worlds: the level, the scenario, the BARN field (known or
                           // unknown), the MRPB scene
  std::string evaluation;  // classic, improved, an ablation
  size_t index = 0;        // the world, draw, BARN world or MRPB case within the group
  uint64_t seed = 0;       // of the suite's generator (0 where it has none)
  std::string params;      // params_digest of the navigator it ran with
  bool operator==(const EpisodeKey&) const = default;
  /// "suite/group/evaluation/seed/params/index", for messages and look-ups.
  std::string text() const;
};

/// 16 hex digits of a 64-bit FNV-1a hash of every parameter of `p`'s tables (robot, DWA,
/// navigator, tracker; numbers exactly, "%.17g"), its planner and footprint: the same digest is
/// the same navigator.
std::string params_digest(const sim::NavigatorParams& p);

/// One episode of a campaign.
struct EpisodeRecord {
  EpisodeKey key;
  std::string split;            // "tuning" | "held_out" | "" (the suite has no split)
  std::optional<double> score;  // BARN's score of the episode
  std::string miss;             // "" (reached), "collision" or "timeout" (miss_reason)
  report::EpisodeOutcome outcome;
  std::string source;  // "FILE:LINE" where read_records read it ("" for one a run made; not written)
};

/// The record as one line of JSON (no newline); record_from_json reads it back (the same record,
/// numbers exactly). Throws std::invalid_argument naming the key that is missing or of the wrong
/// type.
std::string record_json(const EpisodeRecord& r);
EpisodeRecord record_from_json(const std::string& line);

/// The records of a JSONL file in order. A last line without its newline (a run interrupted
/// while writing it) is left out when `torn_tail` is given (it is set to the bytes kept) and is
/// an error when not. Throws io::ParseError naming the file and line for a line that is not a
/// record, and for a file that is not a regular file or cannot be read.
std::vector<EpisodeRecord> read_records(const std::string& path, size_t* torn_tail = nullptr);

/// The summary of one (suite, group, evaluation, seed, params): what one run of the suite
/// reports for it, made from its records.
struct CampaignSummary {
  EpisodeKey key;  // index 0
  report::OutcomeSummary summary;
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
/// the sources) of a record that comes twice.
std::vector<CampaignSummary> merge_records(const std::vector<EpisodeRecord>& records);

}  // namespace gridnav::experiments
