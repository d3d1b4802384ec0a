#pragma once
// `gridnav paper` as a library: the paper's experiments end to end, written into one directory
// as report.md (the claims first, then a section each: Table 2 on the paper's maps and on Moving
// AI, the sine weight's scale, the dynamic runs, the random mover phases, the suites), the CSV
// tables beside it, pictures as PNG and SVG, and replay pages. The tool's `paper` subcommand is
// a thin front of write_paper; paper/sections.hpp has the sections one by one.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "gridnav/report/claims.hpp"

namespace gridnav::paper {

struct PaperOptions {
  /// The report's directory: written into a staging directory beside it and swapped in whole at
  /// the end (a failed or interrupted run leaves the last report); one that holds something
  /// other than an earlier report is refused.
  std::string out = "out/paper";
  int runs = 10;                            // runs to average each search and dynamic run over, 1..1000
  std::string experiments = "experiments";  // the directory of maps/ and scenarios/
  std::string data = "../shared/data";      // the directory of movingai/, barn/ and mrpb/
  int64_t every = 40;                       // every Nth Moving AI query, >= 1
  bool suites = true;                       // BARN, MRPB and the randomized dynamic worlds
  int jobs = 0;                             // threads for the suites (0: all cores)
  int phases = 100;                         // random mover phases per dynamic scenario, 1..100000
  int worlds = 100;                         // randomized dynamic worlds per level, 1..100000
  bool ablation = false;                    // the ablations on BARN and MRPB too (always on the dynamic ones)
  /// Each step as it starts ("paper: Table 2 on the simple map (10 runs)"); none when empty.
  std::function<void(const std::string&)> log;
  /// A suite's progress (label, done, count), as experiments::RunOptions::progress.
  std::function<void(const std::string&, size_t, size_t)> progress;
  /// Throws std::invalid_argument naming the option at fault (as the tool's flag: "--runs must be
  /// 1..1000") or the experiments directory without scenarios/.
  void validate() const;
};

/// What a run wrote.
struct PaperSummary {
  std::string report;                 // out/report.md
  std::vector<report::Claim> claims;  // as report.md and claims.csv give them
  double wall_s = 0.0;
  unsigned threads = 0;
};

/// Runs every experiment and writes the report (validate() first). Throws std::invalid_argument
/// for bad options or input (naming the file), std::runtime_error for an output that could not
/// be written; either way the directory keeps the last complete report.
PaperSummary write_paper(const PaperOptions& options);

}  // namespace gridnav::paper
