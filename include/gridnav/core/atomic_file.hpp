#pragma once
// Outputs written whole or not at all: a file is written beside its destination (same
// directory, so the rename cannot cross file systems), flushed to disk, and renamed into place
// only when complete. A failed or interrupted write leaves the old file as it was.

#include <stdexcept>
#include <string>
#include <string_view>

namespace gridnav {

/// An output that could not be written (no space left, no permission, not a directory, ...):
/// the message names the file and the reason.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A file being written: callers (or a library such as Cairo) write temp_path(); commit()
/// flushes it to disk and renames it over the destination. Destroyed uncommitted, the temporary
/// file is removed. Temporary names are registered until committed or removed, so that a signal
/// handler can remove them (remove_pending_outputs). A destination that exists and is not a
/// regular file (/dev/stdout, a pipe) is written directly.
class AtomicOutput {
 public:
  /// Throws OutputError naming `path` if its directory does not exist or `path` is a directory.
  explicit AtomicOutput(std::string path);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_; }
  /// fsync, then rename over path(). Throws OutputError naming path() (the temporary is removed,
  /// the destination untouched).
  void commit();

 private:
  std::string path_, target_, temp_;  // target_: path_ with a symbolic link resolved
  bool done_ = false;
  bool direct_ = false;  // a device or pipe: written in place
};

/// Writes `content` to `path` through an AtomicOutput. Throws OutputError naming the file and the
/// reason; the old file, if any, is then untouched.
void write_file_atomic(const std::string& path, std::string_view content);

/// A directory written whole: the caller writes into staging() (DIR.partial-PID beside DIR), and
/// publish() puts it in DIR's place in one step (the old DIR is swapped out atomically, then
/// removed). A lock (DIR.lock, flock) refuses a second writer into the same DIR. Destroyed
/// unpublished, or on a signal (remove_pending_outputs), the staging directory is removed and
/// DIR is as it was.
class AtomicDirectory {
 public:
  /// Throws OutputError naming `dir` if another process holds its lock or the staging
  /// directory cannot be made.
  explicit AtomicDirectory(std::string dir);
  ~AtomicDirectory();
  AtomicDirectory(const AtomicDirectory&) = delete;
  AtomicDirectory& operator=(const AtomicDirectory&) = delete;

  const std::string& staging() const { return staging_; }
  /// Throws OutputError naming dir (the old DIR then stays).
  void publish();

 private:
  std::string dir_, staging_;
  int lock_fd_ = -1;
  bool done_ = false;
};

/// Removes every registered temporary file and staging directory not yet committed (for a signal handler's
/// thread, or just before exiting on an error). Thread-safe.
void remove_pending_outputs();

}  // namespace gridnav
