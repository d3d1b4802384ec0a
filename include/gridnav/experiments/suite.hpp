#pragma once
// What every suite shares: the DWA evaluations it compares (the classic and improved ones and the
// ablations), the navigator of one evaluation, and the worlds run on a pool of threads.
#include <chrono>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "gridnav/sim/episode.hpp"
#include "gridnav/sim/navigator.hpp"
#include "gridnav/sim/world.hpp"

namespace gridnav::experiments {

/// One DWA evaluation a suite runs: a name, the preset it starts from, and what its ablation
/// turns off.
struct Evaluation {
  std::string name;  // classic, improved, classic-goal, improved-no-<part>, improved-lane-gate
  bool improved = false;
  std::function<void(sim::NavigatorParams&)> ablate;  // empty: none
};

/// "classic", "improved" or "both"; with `ablation` also classic-goal (the classic evaluation
/// aiming at the final goal), the improved one without each of its terms (subgoal, penalty,
/// normalization, lambda) and of its mechanisms (safe-stop, ttc, evasion, mover-braking,
/// manoeuvres, contingency, arrival), and with the lane gate switched on (improved-lane-gate).
/// Throws std::invalid_argument for another `which` (the message names `flag`).
std::vector<Evaluation> evaluations(const std::string& which, bool ablation = false,
                                    const std::string& flag = "--dwa");

/// The navigator of one evaluation: make(improved), its ablation, then `dwa_set` (DWA keys as
/// YAML, e.g. "{stand_time: 2}") and `navigator_set` (a scenario's navigator: keys and planner)
/// on top. Throws config::ParseError for bad YAML, naming `--dwa-set` or `--navigator-set`.
sim::NavigatorParams evaluation_navigator(const Evaluation& e,
                                          const std::function<sim::NavigatorParams(bool)>& make,
                                          const std::string& dwa_set = "",
                                          const std::string& navigator_set = "");

/// The number of threads for `jobs` (0: all cores); throws std::invalid_argument outside 0..1024.
unsigned thread_count(int jobs);

/// Called after each task with (tasks done, tasks), from the worker that finished it (under a
/// lock: one call at a time); what it throws stops the pool as a task's exception does.
using Progress = std::function<void(size_t, size_t)>;

/// Runs task(i) for i in [0, n) on thread_count(jobs) threads. Tasks must not share mutable
/// state. The first exception of a task stops the others and is rethrown here (one escaping a
/// thread would end the process), and so is a thread that cannot be started.
void parallel_for(size_t n, int jobs, const std::function<void(size_t)>& task, const Progress& progress = {});

/// Why an episode did not reach the goal, as the suites' failure lists say it: "collision", or
/// "timeout" (no path counts as one).
const char* miss_reason(const sim::EpisodeResult& r);

/// Wall-clock time since it was made: a suite's wall_s.
class WallClock {
 public:
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// One episode that did not reach the goal, for a caller that keeps its trace.
struct SuiteMiss {
  std::string name;  // e.g. LEVEL_INDEX_EVALUATION or SCENARIO_DRAW_EVALUATION
  const sim::World* world = nullptr;
  const sim::EpisodeSpec* spec = nullptr;
  const sim::NavigatorParams* navigator = nullptr;
  const sim::EpisodeResult* result = nullptr;  // with its trace when record_traces
};

/// How a suite runs its episodes.
struct RunOptions {
  int jobs = 0;                                   // threads (0: all cores)
  bool record_traces = false;                     // the misses' results keep their traces
  std::function<void(const SuiteMiss&)> on_miss;  // each episode not reached (from a worker)
  bool all_episodes = false;                      // on_miss for the episodes reached too
  /// Progress of one evaluation on one set of worlds: (label, done, count); may throw to stop.
  std::function<void(const std::string&, size_t, size_t)> progress;
};

/// A world and its episode, and where it was read from.
struct WorldCase {
  sim::World world;
  sim::EpisodeSpec spec;
  std::string source;  // the file it comes from, or empty: an episode it cannot start names it
  std::string part;    // which case of that file, e.g. "test 2"
};

/// Episodes i in [0, n) with one navigator on the pool: world_of(i) makes world i, name_of(i)
/// names it for on_miss; the results in order, their traces and plans dropped. An episode that
/// refuses its case (a start in a wall: std::invalid_argument) throws io::ParseError naming the
/// case's source and part when it has a source, and the episode's own error when not.
std::vector<sim::EpisodeResult> run_episodes(size_t n, const std::function<WorldCase(size_t)>& world_of,
                                             const sim::NavigatorParams& navigator, const std::string& label,
                                             const std::function<std::string(size_t)>& name_of,
                                             const RunOptions& options);

}  // namespace gridnav::experiments
