#pragma once
// What every suite shares: the DWA evaluations it compares (the classic and improved ones and the
// ablations), the navigator of one evaluation, and the worlds run on a pool of threads.
#include <chrono>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "gridnav/experiments/record.hpp"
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
struct RunOptions : CampaignHooks {               // and shard, recorded, on_record (record.hpp)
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

/// A suite's set of worlds as run_episodes runs it: each episode by its index (a world, draw,
/// BARN world or MRPB case), and how its campaign record is made.
struct EpisodeSet {
  std::string label;            // for progress: "improved DWA, hard"
  RecordKey key;                // suite, group, evaluation, seed (run_episodes sets index and params)
  std::vector<size_t> indices;  // every episode of the set, in order
  std::function<WorldCase(size_t)> world_of;                          // by index
  std::function<std::string(size_t)> name_of;                         // for on_miss: LEVEL_INDEX_EVALUATION
  std::function<std::string(size_t)> split_of;                        // "tuning" | "held_out"; empty: ""
  std::function<double(size_t, const sim::EpisodeResult&)> score_of;  // empty: none
};

/// The episodes a run made: their indices (the set's, less other shards' and those recorded)
/// and results, in the set's order.
struct Episodes {
  std::vector<size_t> indices;
  std::vector<sim::EpisodeResult> results;
};

/// The set's episodes with one navigator on the pool, less those options.shard leaves to other
/// runs and those options.recorded has; each one's record to options.on_record. Traces and plans
/// are dropped from the results. An episode that refuses its case (a start in a wall:
/// std::invalid_argument) throws io::ParseError naming the case's source and part when it has a
/// source, and the episode's own error when not.
Episodes run_episodes(const EpisodeSet& set, const sim::NavigatorParams& navigator,
                      const RunOptions& options);

}  // namespace gridnav::experiments
