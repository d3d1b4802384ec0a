#pragma once
// What every suite shares: the DWA evaluations it compares (the classic and improved ones and the
// ablations), the navigator of one evaluation, and the worlds run on a pool of threads.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "gridnav/sim/navigator.hpp"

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

}  // namespace gridnav::experiments
