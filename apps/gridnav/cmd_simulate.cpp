// gridnav simulate: one scenario, one episode.
#include <fmt/core.h>

#include <stdexcept>

#include "commands.hpp"
#include "common.hpp"
#include "gridnav/config/scenario.hpp"
#include "gridnav/core/atomic_file.hpp"
#include "gridnav/report/render.hpp"
#include "gridnav/report/replay.hpp"
#include "gridnav/report/trace.hpp"
#include "gridnav/sim/episode.hpp"

namespace gridnav::app {
namespace {

struct SimulateArgs {
  std::string scenario;
  std::string trace;
  std::string picture;
  std::string html;
  bool json = false;
};

int run_simulate(const SimulateArgs& a) {
  const config::Scenario s = config::read_scenario(a.scenario);
  sim::EpisodeSpec spec = s.episode;
  spec.record_trace = !a.trace.empty() || !a.picture.empty() || !a.html.empty();
  spec.record_search = spec.record_trace;  // the replay page's expanded nodes and rollouts
  const sim::EpisodeResult r = sim::run_episode(s.world, spec, s.navigator);
  if (spec.record_trace) {
    // The replay page and the velocity picture plot v and omega beside the run without movers.
    const sim::EpisodeResult alone =
        s.world.movers.empty() ? sim::EpisodeResult{} : report::run_without_movers(s);
    const std::string trace = report::trace_json(s, r, alone.trace.empty() ? nullptr : &alone);
    if (!a.trace.empty()) {
      write_file_atomic(a.trace, trace + "\n");
    }
    if (!a.picture.empty()) report::render_trace(trace, a.picture);
    if (!a.html.empty()) report::write_replay(trace, a.html);
  }
  if (a.json) {
    fmt::print("{}\n", report::summary_json(r));
  } else {
    const char* outcome = r.success     ? "reached the goal"
                          : r.collision ? "COLLIDED"
                          : r.no_path   ? "found no path"
                                        : "timed out";
    fmt::print(
        "{}: {} after {:.1f} s, {:.2f} m driven, least clearance {:.3f} m, {:.1f} s closer "
        "than {} m, {} replans, control cycle {:.0f} us mean / {:.0f} p50 / {:.0f} p95 / {:.0f} p99 / {:.0f} "
        "max\n",
        s.name, outcome, r.time_s, r.path_length, r.min_clearance, r.time_below_safe, spec.d_safe, r.replans,
        r.mean_cycle_us, r.p50_cycle_us, r.p95_cycle_us, r.p99_cycle_us, r.max_cycle_us);
  }
  return r.success ? kExitOk : kExitNoAnswer;
}

}  // namespace

void add_simulate_command(CLI::App& root, Action& run) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* sub = root.add_subcommand("simulate", "Run one navigation episode of a scenario");
  sub->add_option("scenario", args->scenario, "Scenario YAML file")->required();
  sub->add_option("--trace", args->trace,
                  "Write the episode's trace as JSON to this file (with each plan's expanded nodes and "
                  "each cycle's rollouts)");
  sub->add_flag("--json", args->json, "Print one JSON object");
  sub->add_option("--png", args->picture, "Draw the episode into this picture (.png or .svg)");
  sub->add_option("--html", args->html,
                  "Write a replay page (one self-contained HTML file) of the episode to this file");
  sub->callback([args, &run] { run = [args] { return run_simulate(*args); }; });
}

}  // namespace gridnav::app
