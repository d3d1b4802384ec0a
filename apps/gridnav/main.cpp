// gridnav: grid navigation from the command line.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "commands.hpp"
#include "common.hpp"
#include "gridnav/io/error.hpp"

namespace {

int run_cli(int argc, char** argv) {
  CLI::App app{
      "gridnav: grid planners (A*, JPS, the paper's improved JPS), B-spline smoothing, DWA and the hybrid "
      "navigator on occupancy grids"};
  app.require_subcommand(1);
  app.footer(
      "Exit codes: 0 done; 1 no answer (no path, goal not reached, a collision in a suite); 2 bad input "
      "(the message names the file, line and what was expected). `gridnav SUBCOMMAND --help` for each.");
  app.set_version_flag("--version", "gridnav 0.1.0");
  gridnav::app::Action run;
  gridnav::app::add_plan_command(app, run);
  gridnav::app::add_bench_command(app, run);
  gridnav::app::add_simulate_command(app, run);
  gridnav::app::add_render_command(app, run);
  gridnav::app::add_paper_command(app, run);
  gridnav::app::add_params_command(app, run);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : gridnav::app::kExitBadInput;
  }
  try {
    return run ? run() : gridnav::app::kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "gridnav: error: {}\n", e.what());
    return gridnav::app::kExitBadInput;
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run_cli(argc, argv);
  } catch (const std::exception& e) {  // from the parser's own error output, say
    std::fprintf(stderr, "gridnav: error: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "gridnav: error: an unknown exception\n");
  }
  return gridnav::app::kExitBadInput;
}
