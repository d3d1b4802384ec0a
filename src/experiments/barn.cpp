#include "gridnav/experiments/barn.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "gridnav/experiments/robots.hpp"
#include "gridnav/io/barn.hpp"

namespace gridnav::experiments {

sim::NavigatorParams suite_navigator(bool improved) { return robot_preset("suite", improved); }

sim::World barn_world(const Grid& field, bool known) {
  if (field.width() != io::kBarnSide || field.height() != io::kBarnSide) {
    throw std::invalid_argument("a BARN field is " + std::to_string(io::kBarnSide) + " x " +
                                std::to_string(io::kBarnSide) + " cells, got " +
                                std::to_string(field.width()) + " x " + std::to_string(field.height()));
  }
  sim::World w;
  w.truth = Grid{94, 30};
  w.resolution = 0.15;
  w.cell_shape = sim::CellShape::Disc;  // cylinders of radius 0.075 m
  for (int32_t y = 0; y < 30; ++y) {
    for (int32_t x = 0; x < 30; ++x) {
      if (field.blocked(x, y)) w.truth.set_blocked(34 + x, y, true);
    }
  }
  w.known = known ? w.truth : Grid{94, 30};
  for (int32_t x = 0; x < 34; ++x) {
    for (const int32_t y : {0, 29}) {
      w.truth.set_blocked(x, y, true);
      w.known.set_blocked(x, y, true);
    }
  }
  for (int32_t y = 0; y < 30; ++y) {
    w.truth.set_blocked(0, y, true);
    w.known.set_blocked(0, y, true);
  }
  return w;
}

sim::EpisodeSpec barn_episode() {
  sim::EpisodeSpec s;
  s.start = {3.0, 2.25, 0.0};
  s.goal = {13.0, 2.25};
  s.time_limit = 100.0;
  s.d_safe = 0.1;
  return s;
}

sim::NavigatorParams barn_navigator(bool improved) { return robot_preset("barn", improved); }

double barn_score(bool success, double time_s, double path_len_m) {
  if (!success) return 0.0;
  const double optimal_time = path_len_m / 2.0;
  return optimal_time / std::clamp(time_s, 2.0 * optimal_time, 8.0 * optimal_time);
}

std::vector<BarnResult> barn_suite(const io::BarnData& data, const std::vector<Evaluation>& evaluations,
                                   const std::function<sim::NavigatorParams(const Evaluation&)>& navigator,
                                   const BarnSuiteOptions& o) {
  std::vector<size_t> worlds;
  for (size_t w = 0; w < data.fields.size(); w += o.evaluation_only ? 6 : 1) worlds.push_back(w);
  std::vector<BarnResult> out;
  for (const Evaluation& e : evaluations) {
    const WallClock clock;
    EpisodeSet set;
    set.label = e.name + " DWA";
    set.key = {"barn", o.known ? "known" : "unknown", e.name, 0, 0, ""};
    set.indices = worlds;
    set.world_of = [&](size_t w) {
      return WorldCase{barn_world(data.fields[w], o.known), barn_episode(), "", ""};
    };
    set.name_of = [&](size_t w) { return std::to_string(w) + "_" + e.name; };
    set.split_of = [](size_t w) { return w % 2 == 0 ? "tuning" : "held_out"; };
    set.score_of = [&](size_t w, const sim::EpisodeResult& x) {
      return barn_score(x.success, x.time_s, data.meta[w].path_len_m);
    };
    const Episodes run = run_episodes(set, navigator(e), o);
    BarnResult r;
    r.evaluation = e.name;
    r.known = o.known;
    r.worlds = run.indices;
    std::vector<sim::EpisodeResult> tuning, held_out;
    double score = 0.0;
    for (size_t k = 0; k < run.results.size(); ++k) {
      const sim::EpisodeResult& x = run.results[k];
      const size_t w = run.indices[k];
      score += set.score_of(w, x);
      if (!x.success) r.failures.emplace_back(int(w), miss_reason(x));
      (set.split_of(w) == std::string("tuning") ? tuning : held_out).push_back(x);
    }
    r.summary = report::summarize(run.results);
    r.tuning = report::summarize(tuning);
    r.held_out = report::summarize(held_out);
    r.score = run.results.empty() ? 0.0 : score / double(run.results.size());
    r.wall_s = clock.seconds();
    r.threads = thread_count(o.jobs);
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace gridnav::experiments
