#pragma once
// The record file of one run of a campaign (record.hpp): written whole, or, resumed, appended to
// as each episode ends. The command line's --jsonl, --shard and --resume and the Python suites'
// jsonl, shard and resume arguments are these settings.
#include <cstdio>
#include <memory>
#include <set>
#include <string>

#include "gridnav/core/atomic_file.hpp"
#include "gridnav/experiments/record.hpp"

namespace gridnav::experiments {

struct CampaignSettings {
  std::string jsonl;          // one record an episode (query, path), or empty: none written
  std::string shard = "1/1";  // I/N (parse_shard)
  bool resume = false;        // leave out the episodes jsonl has, and append to it
};

/// The record file of one run. Without `resume` the records go to a temporary file beside FILE,
/// renamed over it by finish() (a failed run leaves the old FILE). With `resume` FILE's records
/// are read (a last line an interrupted run left half-written is cut off), the episodes they
/// have are not run again, and each new record is appended and flushed as its episode ends, so
/// that an interrupted run loses none that finished; the file is locked (flock) while it is
/// written, and a second run resuming into it is refused.
class CampaignFile {
 public:
  /// Throws std::invalid_argument for a bad shard or resume without a file, io::ParseError
  /// for a FILE to resume that is not a record file, OutputError when FILE cannot be written.
  explicit CampaignFile(const CampaignSettings& settings);
  ~CampaignFile();
  CampaignFile(const CampaignFile&) = delete;
  CampaignFile& operator=(const CampaignFile&) = delete;

  /// Sets the hooks' shard, and with a file recorded and on_record.
  void attach(CampaignHooks& o);
  /// Closes the file (and renames it into place). Throws OutputError naming the file.
  void finish();
  /// The records FILE had before (resumed), and those this run wrote.
  size_t resumed() const { return done_.size(); }
  size_t written() const { return written_; }
  /// "(shard 1/2; 40 episodes recorded before were not run again; ...)" for the end of a run, or
  /// "" for a plain run.
  std::string summary_note() const;

 private:
  CampaignSettings flags_;
  Shard shard_;
  std::set<std::string> done_;  // RecordKey::text() of the records there before
  std::unique_ptr<AtomicOutput> staged_;
  std::FILE* file_ = nullptr;
  size_t written_ = 0;
};

/// Runs suite() as one run of a campaign: the record file opened and attached to `hooks` first,
/// finished after (a suite that throws leaves the file as CampaignFile says); `note`, when
/// given, receives summary_note().
template <class Suite>
auto with_campaign(const CampaignSettings& settings, CampaignHooks& hooks, Suite&& suite,
                   std::string* note = nullptr) {
  CampaignFile file(settings);
  file.attach(hooks);
  auto out = suite();
  file.finish();
  if (note != nullptr) *note = file.summary_note();
  return out;
}

}  // namespace gridnav::experiments
