#include "gridnav/core/atomic_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <set>
#include <stdexcept>

namespace gridnav {
namespace {

namespace fs = std::filesystem;

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}

std::set<std::string>& registry() {
  static std::set<std::string> pending;
  return pending;
}

void track(const std::string& temp, bool on) {
  const std::lock_guard<std::mutex> lock(registry_mutex());
  if (on) {
    registry().insert(temp);
  } else {
    registry().erase(temp);
  }
}

std::string reason() { return std::strerror(errno); }

// Flushes the file's data to the disk (a full disk shows here at the latest).
void sync_file(const std::string& temp, const std::string& path) {
  const int fd = ::open(temp.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw OutputError(path + ": cannot write: " + reason());
  const bool ok = ::fsync(fd) == 0 || errno == EINVAL;  // EINVAL: a file that cannot be synced
  const std::string why = ok ? "" : reason();
  ::close(fd);
  if (!ok) throw OutputError(path + ": cannot write: " + why);
}

}  // namespace

AtomicOutput::AtomicOutput(std::string path) : path_(std::move(path)) {
  static std::atomic<unsigned> counter{0};
  std::error_code ec;
  fs::path p(path_);
  if (fs::is_symlink(p, ec)) p = fs::weakly_canonical(p, ec);  // replace the file, keep the link
  const fs::file_status st = fs::status(p, ec);
  if (fs::is_directory(st)) throw OutputError(path_ + ": cannot write: it is a directory");
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    temp_ = p.string();  // a device or a pipe (/dev/stdout): written directly, nothing to rename
    direct_ = true;
    return;
  }
  const fs::path dir = p.has_parent_path() ? p.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) throw OutputError(path_ + ": cannot write: no directory " + dir.string());
  target_ = p.string();
  temp_ = (dir / ("." + p.filename().string() + ".tmp-" + std::to_string(::getpid()) + "-" +
                  std::to_string(counter.fetch_add(1))))
              .string();
  track(temp_, true);
}

AtomicOutput::~AtomicOutput() {
  if (done_ || direct_) return;
  std::remove(temp_.c_str());
  track(temp_, false);
}

void AtomicOutput::commit() {
  if (direct_) return;
  try {
    sync_file(temp_, path_);
    if (std::rename(temp_.c_str(), target_.c_str()) != 0) {
      throw OutputError(path_ + ": cannot write: " + reason());
    }
  } catch (...) {
    std::remove(temp_.c_str());
    track(temp_, false);
    done_ = true;
    throw;
  }
  track(temp_, false);
  done_ = true;
}

void write_file_atomic(const std::string& path, std::string_view content) {
  AtomicOutput out(path);
  std::FILE* f = std::fopen(out.temp_path().c_str(), "wb");
  if (f == nullptr) throw OutputError(path + ": cannot write: " + reason());
  const bool written = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  const std::string why = written ? "" : reason();
  if (std::fclose(f) != 0 || !written)
    throw OutputError(path + ": cannot write: " + (written ? reason() : why));
  out.commit();
}

AtomicDirectory::AtomicDirectory(std::string dir) : dir_(std::move(dir)) {
  while (dir_.size() > 1 && dir_.back() == '/') dir_.pop_back();
  std::error_code made;
  const fs::path parent = fs::path(dir_).parent_path();
  if (!parent.empty()) fs::create_directories(parent, made);  // out/ of out/paper, on a fresh clone
  const std::string lock = dir_ + ".lock";
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) throw OutputError(dir_ + ": cannot make the lock " + lock + ": " + reason());
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_fd_);
    throw OutputError(dir_ + ": another run is writing into it (" + lock + " is locked)");
  }
  track(lock, true);  // removed on a signal too
  staging_ = dir_ + ".partial-" + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(staging_, ec);  // left by a killed run of the same pid
  track(staging_, true);
  if (!fs::create_directories(staging_, ec) || ec) {
    track(staging_, false);
    track(lock, false);
    ::unlink(lock.c_str());
    ::close(lock_fd_);
    throw OutputError(staging_ + ": cannot make the directory: " + ec.message());
  }
}

AtomicDirectory::~AtomicDirectory() {
  if (!done_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
    track(staging_, false);
  }
  const std::string lock = dir_ + ".lock";
  track(lock, false);
  ::unlink(lock.c_str());  // still held: a run that opened it meanwhile fails at once (LOCK_NB)
  ::close(lock_fd_);
}

void AtomicDirectory::publish() {
  std::error_code ec;
  if (!fs::exists(dir_, ec)) {
    if (std::rename(staging_.c_str(), dir_.c_str()) != 0)
      throw OutputError(dir_ + ": cannot write: " + reason());
  } else if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) != 0) {
    // A file system without the exchange: the old one aside, the new one in, the old one gone.
    const std::string old = dir_ + ".old-" + std::to_string(::getpid());
    if (std::rename(dir_.c_str(), old.c_str()) != 0)
      throw OutputError(dir_ + ": cannot replace: " + reason());
    if (std::rename(staging_.c_str(), dir_.c_str()) != 0) {
      const std::string why = reason();
      std::rename(old.c_str(), dir_.c_str());
      throw OutputError(dir_ + ": cannot replace: " + why);
    }
    fs::remove_all(old, ec);
    track(staging_, false);
    done_ = true;
    return;
  }
  fs::remove_all(staging_, ec);  // after the exchange: the old directory
  track(staging_, false);
  done_ = true;
}

void remove_pending_outputs() {
  const std::lock_guard<std::mutex> lock(registry_mutex());
  std::error_code ec;
  for (const std::string& t : registry()) fs::remove_all(t, ec);
  registry().clear();
}

}  // namespace gridnav
