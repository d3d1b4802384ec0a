// gridnav paper: the paper's experiments end to end -> report.md, CSV tables, pictures, replays
// (paper/paper.hpp does the work; this reads the flags and prints where the report went).
#include <fmt/core.h>

#include <memory>
#include <string>

#include "commands.hpp"
#include "common.hpp"
#include "gridnav/paper/paper.hpp"

namespace gridnav::app {
namespace {

int run_paper(paper::PaperOptions o) {
  o.log = [](const std::string& line) { fmt::print(stderr, "{}\n", line); };
  o.progress = progress_line;
  const paper::PaperSummary s = paper::write_paper(o);
  fmt::print("report: {} ({:.0f} s)\n", s.report, s.wall_s);
  return kExitOk;
}

}  // namespace

void add_paper_command(CLI::App& root, Action& run) {
  auto args = std::make_shared<paper::PaperOptions>();
  CLI::App* sub = root.add_subcommand(
      "paper", "Reproduce the paper: Table 2, Figures 5-10, the dynamic runs, the suites -> DIR/report.md");
  sub->add_option(
         "--out", args->out,
         "Directory for report.md, the CSV tables, pictures and replay pages (replaced whole at the end of a "
         "run; a failed or interrupted run leaves the last one)")
      ->capture_default_str();
  sub->add_option("--runs", args->runs,
                  "Runs to average each search time and each dynamic run's compute time over")
      ->capture_default_str();
  sub->add_option("--experiments", args->experiments, "The directory of maps/ and scenarios/")
      ->capture_default_str();
  sub->add_option("--data", args->data, "The directory of movingai/, barn/ and mrpb/")->capture_default_str();
  sub->add_option("--every", args->every, "Run every Nth Moving AI query")->capture_default_str();
  sub->add_flag(
      "--no-suites", [args](int64_t) { args->suites = false; },
      "Leave out the BARN, MRPB and randomized dynamic suites (about a minute)");
  sub->add_option("--jobs", args->jobs, "Threads for the suites (0: all cores)")->capture_default_str();
  sub->add_option("--phases", args->phases, "Random mover phases per dynamic scenario")
      ->capture_default_str();
  sub->add_option("--worlds", args->worlds, "Randomized dynamic worlds per level (bench dynamic --count)")
      ->capture_default_str();
  sub->add_flag("--ablation", args->ablation,
                "Run the ablations on BARN and MRPB too (the dynamic ones always)");
  sub->callback([args, &run] { run = [args] { return run_paper(*args); }; });
}

}  // namespace gridnav::app
