#pragma once
// A campaign's records: one JSON line an episode or query, what made it (suite, set of worlds,
// evaluation, index, seed, a digest of the parameters) and what came of it; the shards a run
// makes and the hooks through which a suite reads and writes them (campaign.hpp merges them).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gridnav/report/stats.hpp"

namespace gridnav::experiments {

/// One deterministic slice of every set of worlds: the k-th episode of a set (k from 0, in the
/// set's order) is shard (k mod count) + 1's.
struct Shard {
  size_t index = 1, count = 1;  // 1 <= index <= count
  bool has(size_t i) const { return i % count == index - 1; }
};
/// "I/N" with 1 <= I <= N <= 100000; throws std::invalid_argument naming --shard otherwise.
Shard parse_shard(const std::string& text);

/// What made one episode or query. Two records with the same key are the same episode.
struct RecordKey {
  std::string suite;       // dynamic | phases | barn | mrpb | scen | smooth-movingai | smooth-barn
  std::string group;       // its set of worlds: the level, the scenario, the BARN field (known or
                           // unknown), the MRPB scenes, the .scen file's name
  std::string evaluation;  // classic, improved, an ablation; the planner's label
  size_t index = 0;        // the world, draw, BARN world or MRPB case within the group; the
                           // query's .scen line
  uint64_t seed = 0;       // of the suite's generator (0 where it has none)
  std::string params;      // params_digest of the navigator it ran with; planner_digest
  bool operator==(const RecordKey&) const = default;
  /// "suite/group/evaluation/seed/params/index", for messages and look-ups.
  std::string text() const;
};

/// One query's outcome, as a Tally counts it and a campaign record keeps it.
struct QueryOutcome {
  std::string status;  // optimal | suboptimal | failed | invalid | optimum_wrong (shorter than the file's)
  int64_t line = 0;    // of the .scen
  double length = 0.0, optimal = 0.0;  // [cells] the path's (0 when failed) and the file's
  double expanded = 0.0;
  bool fallback = false;
  double time_us = 0.0;
};

/// One smoothed path's outcome (bench smooth), as a SmoothTally counts it.
struct SmoothOutcome {
  bool no_path = false;  // the planner found none: nothing smoothed, not counted
  bool fallback = false, repaired = false;
  bool violation = false;           // the curve closer than the radius (dense check or its own)
  double radius_cells = 0.0;        // the robot's
  double margin_cells = 0.0;        // the dense check's least clearance less the radius
  double increase = 0.0;            // of the length over the polyline's (a fraction)
  std::optional<double> curvature;  // the largest |curvature| [1/cell], where finite
};

/// One episode (or query) of a campaign.
struct Record {
  RecordKey key;
  std::string split;                    // "tuning" | "held_out" | "" (the suite has no split)
  std::optional<double> score;          // BARN's score of the episode
  std::string miss;                     // "" (reached), "collision" or "timeout" (miss_reason)
  report::EpisodeOutcome outcome;       // of an episode
  std::optional<QueryOutcome> query;    // of a query (bench scen): then `outcome` is unused
  std::optional<SmoothOutcome> smooth;  // of a smoothed path (bench smooth): the same
  std::string source;  // "FILE:LINE" where read_records read it ("" for one a run made; not written)
};

/// The record as one line of JSON (no newline); record_from_json reads it back (the same record,
/// numbers exactly). Throws std::invalid_argument naming the key that is missing or of the wrong
/// type.
std::string record_json(const Record& r);
Record record_from_json(const std::string& line);

/// The records of a JSONL file in order. A last line without its newline (a run interrupted
/// while writing it) is left out when `torn_tail` is given (it is set to the bytes kept) and is
/// an error when not. Throws io::ParseError naming the file and line for a line that is not a
/// record, and for a file that is not a regular file or cannot be read.
std::vector<Record> read_records(const std::string& path, size_t* torn_tail = nullptr);
/// The same from text read already, `name` standing for the file in messages.
std::vector<Record> parse_records(std::string_view text, const std::string& name,
                                  size_t* torn_tail = nullptr);

/// 16 hex digits of the 64-bit FNV-1a hash of `text`: the parameters' digests.
std::string hex_digest(const std::string& text);

/// How a suite takes part in a campaign.
struct CampaignHooks {
  Shard shard;  // only this slice of every set of worlds (or queries) is run
  /// Resume: true for an episode recorded already, which is then not run again.
  std::function<bool(const RecordKey&)> recorded;
  /// Each episode's record, from the worker that ran it, one call at a time; what it throws
  /// stops the suite as an episode's exception does.
  std::function<void(const Record&)> on_record;
};

}  // namespace gridnav::experiments
