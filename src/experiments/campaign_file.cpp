#include "gridnav/experiments/campaign_file.hpp"

#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace gridnav::experiments {

namespace fs = std::filesystem;

namespace {

std::FILE* open_or_throw(const std::string& path, const char* mode, const std::string& shown) {
  std::FILE* f = std::fopen(path.c_str(), mode);
  if (f == nullptr) throw OutputError(shown + ": cannot write: " + std::strerror(errno));
  return f;
}

}  // namespace

CampaignFile::CampaignFile(const CampaignSettings& flags) : flags_(flags), shard_(parse_shard(flags.shard)) {
  if (flags_.jsonl.empty()) {
    if (flags_.resume) throw std::invalid_argument("resume needs a jsonl file (the records to go on from)");
    return;
  }
  if (!flags_.resume) {
    staged_ = std::make_unique<AtomicOutput>(flags_.jsonl);
    file_ = open_or_throw(staged_->temp_path(), "wb", flags_.jsonl);
    return;
  }
  // Resumed: appended to from the start (a new file too), so that an interrupted run keeps what
  // it finished; locked first, so that a second run cannot write the same records beside it.
  file_ = open_or_throw(flags_.jsonl, "ab", flags_.jsonl);
  if (flock(fileno(file_), LOCK_EX | LOCK_NB) != 0)
    throw OutputError(flags_.jsonl + ": another run is writing its records (--resume: one run a file)");
  size_t kept = 0;
  for (const Record& r : read_records(flags_.jsonl, &kept)) done_.insert(r.key.text());
  std::error_code error;
  if (fs::file_size(flags_.jsonl, error) != kept &&
      ftruncate(fileno(file_), off_t(kept)) != 0)  // the torn line
    throw OutputError(flags_.jsonl + ": cannot cut off the unfinished last line: " + std::strerror(errno));
}

CampaignFile::~CampaignFile() {
  if (file_ != nullptr) std::fclose(file_);
}

void CampaignFile::attach(CampaignHooks& o) {
  o.shard = shard_;
  if (file_ == nullptr) return;
  o.recorded = [this](const RecordKey& k) { return done_.count(k.text()) > 0; };
  o.on_record = [this](const Record& r) {
    const std::string line = record_json(r) + "\n";
    if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() ||
        (staged_ == nullptr && std::fflush(file_) != 0))
      throw OutputError(flags_.jsonl + ": cannot write: " + std::strerror(errno));
    ++written_;
  };
}

void CampaignFile::finish() {
  if (file_ == nullptr) return;
  const bool failed = std::ferror(file_) != 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (failed || !closed) throw OutputError(flags_.jsonl + ": cannot write: " + std::strerror(errno));
  if (staged_) staged_->commit();
}

std::string CampaignFile::summary_note() const {
  std::string note;
  if (shard_.count > 1) note = "shard " + flags_.shard;
  if (flags_.resume) {
    note += (note.empty() ? "" : "; ") + std::to_string(done_.size()) + " records in " + flags_.jsonl +
            " before were not run again";
  }
  if (note.empty()) return "";
  const std::string ran = flags_.jsonl.empty() ? "" : " " + std::to_string(written_);
  return "(" + note + ": the figures above are of this run's" + ran +
         " episodes or queries alone; `gridnav bench merge` of the record files gives the whole campaign's)";
}

}  // namespace gridnav::experiments
