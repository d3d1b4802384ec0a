#include "gridnav/core/atomic_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace gridnav {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh directory for one test, removed afterwards.
struct Scratch {
  fs::path dir;
  Scratch() {
    dir = fs::temp_directory_path() / ("gridnav-atomic-" + std::to_string(::getpid()) + "-" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
  size_t entries() const {
    return size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
  }
};

TEST(AtomicFile, ReplacesTheFileWholeAndLeavesNoTemporary) {
  Scratch s;
  const fs::path f = s.dir / "out.txt";
  write_file_atomic(f.string(), "old");
  write_file_atomic(f.string(), "new content");
  EXPECT_EQ(read(f), "new content");
  EXPECT_EQ(s.entries(), 1u);
}

TEST(AtomicFile, AnUncommittedOutputLeavesTheOldFile) {
  Scratch s;
  const fs::path f = s.dir / "pic.svg";
  write_file_atomic(f.string(), "old");
  {
    AtomicOutput out(f.string());
    std::ofstream(out.temp_path()) << "half a pict";
    EXPECT_NE(out.temp_path(), f.string());
    EXPECT_EQ(fs::path(out.temp_path()).parent_path(), f.parent_path());  // same file system
  }                                                                       // an exception while drawing, say
  EXPECT_EQ(read(f), "old");
  EXPECT_EQ(s.entries(), 1u);
}

TEST(AtomicFile, ErrorsNameTheFile) {
  Scratch s;
  const std::string missing = (s.dir / "no" / "such" / "dir.txt").string();
  try {
    write_file_atomic(missing, "x");
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  EXPECT_THROW(write_file_atomic(s.dir.string(), "x"), OutputError);  // a directory
  EXPECT_THROW(write_file_atomic("/dev/full", "x"), OutputError);     // a full disk
}

TEST(AtomicFile, ADeviceIsWrittenDirectly) {
  write_file_atomic("/dev/null", "discarded");  // no temporary file in /dev, no rename
}

TEST(AtomicFile, PendingTemporariesAreRemovedOnRequest) {
  Scratch s;
  AtomicOutput out((s.dir / "trace.json").string());
  std::ofstream(out.temp_path()) << "{";
  remove_pending_outputs();  // what the signal thread does
  EXPECT_EQ(s.entries(), 0u);
}

TEST(AtomicDirectory, PublishReplacesTheDirectoryWhole) {
  Scratch s;
  const fs::path report = s.dir / "paper";
  fs::create_directories(report);
  std::ofstream(report / "report.md") << "old";
  std::ofstream(report / "stale.csv") << "old";
  {
    AtomicDirectory d(report.string());
    EXPECT_EQ(fs::path(d.staging()).parent_path(), s.dir);
    std::ofstream(fs::path(d.staging()) / "report.md") << "new";
    EXPECT_EQ(read(report / "report.md"), "old");  // until published
    d.publish();
  }
  EXPECT_EQ(read(report / "report.md"), "new");
  EXPECT_FALSE(fs::exists(report / "stale.csv"));
  EXPECT_EQ(s.entries(), 1u);  // no staging, old or lock left
}

TEST(AtomicDirectory, UnpublishedLeavesTheOldOneAndASecondWriterIsRefused) {
  Scratch s;
  const fs::path report = s.dir / "paper";
  fs::create_directories(report);
  std::ofstream(report / "report.md") << "old";
  {
    AtomicDirectory d(report.string());
    std::ofstream(fs::path(d.staging()) / "report.md") << "half";
    EXPECT_THROW(AtomicDirectory second(report.string()), OutputError);
  }  // the run failed
  EXPECT_EQ(read(report / "report.md"), "old");
  EXPECT_EQ(s.entries(), 1u);
  AtomicDirectory fresh((s.dir / "new").string());
  fresh.publish();
  EXPECT_TRUE(fs::is_directory(s.dir / "new"));
  AtomicDirectory nested((s.dir / "out" / "paper").string());  // out/ does not exist yet
  nested.publish();
  EXPECT_TRUE(fs::is_directory(s.dir / "out" / "paper"));
}

}  // namespace
}  // namespace gridnav
