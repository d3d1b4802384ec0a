#include "gridnav/experiments/suite.hpp"

#include <atomic>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <system_error>
#include <thread>

#include "gridnav/config/dwa_params.hpp"
#include "gridnav/config/scenario.hpp"
#include "gridnav/experiments/campaign.hpp"
#include "gridnav/io/error.hpp"

namespace gridnav::experiments {

std::vector<Evaluation> evaluations(const std::string& which, bool ablation, const std::string& flag) {
  std::vector<Evaluation> out;
  if (which == "classic" || which == "both") out.push_back({"classic", false, {}});
  if (which == "improved" || which == "both") out.push_back({"improved", true, {}});
  if (out.empty()) throw std::invalid_argument(flag + " must be classic, improved or both");
  if (!ablation) return out;
  using N = sim::NavigatorParams;
  out.push_back({"classic-goal", false, [](N& p) { p.dwa.subgoal_heading = false; }});
  // The space-time sub-goal is the navigator's, not the DWA's: what it gives the classic DWA.
  out.push_back({"classic-spacetime", false, [](N& p) { p.spacetime = true; }});
  out.push_back({"improved-no-subgoal", true, [](N& p) { p.dwa.subgoal_heading = false; }});
  out.push_back({"improved-no-penalty", true, [](N& p) { p.dwa.safety_penalty = false; }});
  out.push_back(
      {"improved-no-normalization", true, [](N& p) { p.dwa.normalization = control::Normalization::None; }});
  out.push_back({"improved-no-lambda", true, [](N& p) { p.dwa.dynamic_velocity_weight = false; }});
  out.push_back({"improved-no-safe-stop", true, [](N& p) { p.dwa.safe_stop = false; }});
  out.push_back({"improved-no-ttc", true, [](N& p) { p.dwa.mover_time_critic = false; }});
  out.push_back({"improved-no-evasion", true, [](N& p) { p.dwa.evasion = false; }});
  out.push_back({"improved-no-mover-braking", true, [](N& p) { p.dwa.mover_braking = false; }});
  out.push_back({"improved-no-manoeuvres", true, [](N& p) { p.dwa.evasion_manoeuvres = false; }});
  out.push_back({"improved-no-off-course", true, [](N& p) { p.dwa.evasion_off_course = false; }});
  out.push_back({"improved-no-contingency", true, [](N& p) { p.dwa.contingency = false; }});
  out.push_back({"improved-no-evasion-way-out", true, [](N& p) {
                   p.dwa.evasion_way_out = false;
                   p.dwa.contingency_longest = false;
                 }});
  out.push_back({"improved-no-sidestep", true, [](N& p) { p.dwa.evasion_sidestep = false; }});
  out.push_back({"improved-no-arrival", true, [](N& p) { p.dwa.goal_arrival = false; }});
  out.push_back({"improved-no-spacetime", true, [](N& p) { p.spacetime = false; }});
  out.push_back({"improved-lane-gate", true, [](N& p) { p.lane_gate = true; }});  // a switch, off by default
  return out;
}

sim::NavigatorParams evaluation_navigator(const Evaluation& e,
                                          const std::function<sim::NavigatorParams(bool)>& make,
                                          const std::string& dwa_set, const std::string& navigator_set) {
  sim::NavigatorParams p = make(e.improved);
  if (e.ablate) e.ablate(p);
  if (!dwa_set.empty()) p.dwa = config::override_dwa_params(p.dwa, dwa_set, "--dwa-set");
  if (!navigator_set.empty()) p = config::override_navigator_params(p, navigator_set, "--navigator-set");
  return p;
}

unsigned thread_count(int jobs) {
  if (jobs < 0 || jobs > 1024)
    throw std::invalid_argument("--jobs must be 0 (all cores) .. 1024, got " + std::to_string(jobs));
  return jobs > 0 ? unsigned(jobs) : std::max(1u, std::thread::hardware_concurrency());
}

void parallel_for(size_t n, int jobs, const std::function<void(size_t)>& task, const Progress& progress) {
  const unsigned threads = thread_count(jobs);
  std::atomic<size_t> next{0};
  size_t done = 0;
  std::mutex lock;
  std::exception_ptr failure;
  auto fail = [&](const std::exception_ptr& e) {
    const std::lock_guard<std::mutex> guard(lock);
    if (!failure) failure = e;
    next = n;  // no new task starts
  };
  auto worker = [&] {
    for (size_t i; (i = next++) < n;) {
      try {
        task(i);
        const std::lock_guard<std::mutex> guard(lock);
        ++done;
        if (progress) progress(done, n);  // may throw too (a caller's interrupt)
      } catch (...) {
        fail(std::current_exception());
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  try {
    for (unsigned k = 0; k < threads; ++k) pool.emplace_back(worker);
  } catch (const std::system_error& e) {
    fail(std::make_exception_ptr(std::runtime_error("cannot start " + std::to_string(threads) + " threads (" +
                                                    e.what() + "); try fewer --jobs")));
  }
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

const char* miss_reason(const sim::EpisodeResult& r) { return r.collision ? "collision" : "timeout"; }

namespace {

/// The set's indices this run makes: the shard's, less those recorded.
std::vector<size_t> campaign_slice(const EpisodeSet& set, const RecordKey& key, const RunOptions& o) {
  std::vector<size_t> out;
  for (size_t k = 0; k < set.indices.size(); ++k) {
    if (!o.shard.has(k)) continue;
    RecordKey episode = key;
    episode.index = set.indices[k];
    if (o.recorded && o.recorded(episode)) continue;
    out.push_back(set.indices[k]);
  }
  return out;
}

}  // namespace

Episodes run_episodes(const EpisodeSet& set, const sim::NavigatorParams& navigator, const RunOptions& o) {
  RecordKey key = set.key;
  key.params = params_digest(navigator);
  Episodes out;
  out.indices = campaign_slice(set, key, o);
  out.results.resize(out.indices.size());
  std::mutex record_lock;
  parallel_for(
      out.indices.size(), o.jobs,
      [&](size_t k) {
        const size_t index = out.indices[k];
        WorldCase c = set.world_of(index);
        c.spec.record_trace = o.record_traces;
        sim::EpisodeResult& result = out.results[k];
        try {
          result = sim::run_episode(c.world, c.spec, navigator);
        } catch (const std::invalid_argument& e) {
          if (c.source.empty()) throw;
          throw io::ParseError(c.source, 0, c.part.empty() ? e.what() : c.part + ": " + e.what());
        }
        if (o.on_miss && (o.all_episodes || !result.success))
          o.on_miss({set.name_of(index), &c.world, &c.spec, &navigator, &result});
        result.trace.clear();
        result.plans.clear();
        if (!o.on_record) return;
        Record r;
        r.key = key;
        r.key.index = index;
        r.split = set.split_of ? set.split_of(index) : "";
        r.miss = result.success ? "" : miss_reason(result);
        r.outcome = report::outcome_of(result);
        if (set.score_of) r.score = set.score_of(index, result);
        const std::lock_guard<std::mutex> hold(record_lock);
        o.on_record(r);
      },
      [&](size_t done, size_t all) {
        if (o.progress) o.progress(set.label, done, all);
      });
  return out;
}

}  // namespace gridnav::experiments
