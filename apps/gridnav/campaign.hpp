#pragma once
// A suite's campaign flags (--jsonl, --shard, --resume) and the record file they write
// (experiments/campaign.hpp has the records, the shards and the merge).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <set>
#include <string>

#include "gridnav/core/atomic_file.hpp"
#include "gridnav/experiments/record.hpp"

namespace gridnav::app {

struct CampaignFlags {
  std::string jsonl;          // one record an episode, or empty
  std::string shard = "1/1";  // I/N
  bool resume = false;        // leave out the episodes jsonl has, and append to it
  void add_to(CLI::App& sub);
};

/// The record file of one run. Without --resume the records go to a temporary file beside FILE,
/// renamed over it by finish() (a failed run leaves the old FILE). With --resume FILE's records
/// are read (a last line an interrupted run left half-written is cut off), the episodes they
/// have are not run again, and each new record is appended and flushed as its episode ends, so
/// that an interrupted run loses none that finished.
class CampaignOutput {
 public:
  /// Throws std::invalid_argument for a bad --shard or --resume without --jsonl, io::ParseError
  /// for a FILE to resume that is not a record file, OutputError when FILE cannot be written.
  explicit CampaignOutput(const CampaignFlags& flags);
  ~CampaignOutput();
  CampaignOutput(const CampaignOutput&) = delete;
  CampaignOutput& operator=(const CampaignOutput&) = delete;

  /// Sets the hooks' shard, and with a file recorded and on_record.
  void attach(experiments::CampaignHooks& o);
  /// Closes the file (and renames it into place). Throws OutputError naming the file.
  void finish();
  /// The records FILE had before (resumed), and those this run wrote.
  size_t resumed() const { return done_.size(); }
  size_t written() const { return written_; }
  /// "(shard 1/2; 40 episodes recorded before were not run again; ...)" for the end of a run, or
  /// "" for a plain run.
  std::string summary_note() const;

 private:
  CampaignFlags flags_;
  experiments::Shard shard_;
  std::set<std::string> done_;  // RecordKey::text() of the records there before
  std::unique_ptr<AtomicOutput> staged_;
  std::FILE* file_ = nullptr;
  size_t written_ = 0;
};

}  // namespace gridnav::app
