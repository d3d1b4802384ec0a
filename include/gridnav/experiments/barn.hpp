#pragma once
// The BARN benchmark as an experiment (Perille et al. 2020): the world built round one of its
// fields, the episode, the robot and navigator it is run with, and the benchmark's score. The
// command line's `bench barn` and the Python module run the same worlds from here.
#include <string>
#include <utility>
#include <vector>

#include "gridnav/core/grid.hpp"
#include "gridnav/experiments/suite.hpp"
#include "gridnav/io/barn.hpp"
#include "gridnav/report/stats.hpp"
#include "gridnav/sim/episode.hpp"
#include "gridnav/sim/navigator.hpp"
#include "gridnav/sim/world.hpp"

namespace gridnav::experiments {

/// The navigator settings the benchmark suites (BARN, MRPB, dynamic worlds) share
/// (experiments/robots/suite.yaml, with its reasons): the classic or improved evaluation, a
/// window sampled at 0.05 m/s x 0.1 rad/s over 2 s, accelerations of 1 m/s^2 and 3 rad/s^2,
/// omega up to 1.5 rad/s, heading weight 0.1, a 6 m line-of-sight sensor, a fixed 1 m look-ahead
/// and 0.6 m deviation. Each suite's robot file builds on it.
sim::NavigatorParams suite_navigator(bool improved);

/// The BARN world in our frame: x = Gazebo y (forward), y = -Gazebo x, origin (0, 0), 0.15 m
/// cells, 94 x 30. The 30 x 30 field (io::read_barn's, y up) is columns 34..63; behind it the
/// containment U (side walls on rows 0 and 29, back wall on column 0); in front, open space to
/// the goal. Blocked cells are cylinders (CellShape::Disc). With `known` the robot knows the
/// field from the start; otherwise only the containment. Throws std::invalid_argument for a field
/// that is not io::kBarnSide x io::kBarnSide.
sim::World barn_world(const Grid& field, bool known);

/// The BARN episode: from (3, 2.25) facing +x to (13, 2.25), 100 s, d_safe 0.1 m.
sim::EpisodeSpec barn_episode();

/// suite_navigator for the Jackal (experiments/robots/barn.yaml): radius 0.225 m (with the 0.075 m
/// cylinders, the data's 2-cell c-space), v in [-0.3, 1] m/s, a 5 x 5 square inflation, success
/// within 1 m, 6 s stalls.
sim::NavigatorParams barn_navigator(bool improved);

/// The benchmark's score of one run: optimal_time / clamp(time, 2 optimal_time, 8 optimal_time)
/// when it succeeded, else 0, where optimal_time = path_len_m / 2 m/s (the data's path length).
double barn_score(bool success, double time_s, double path_len_m);

struct BarnSuiteOptions : RunOptions {
  bool known = false;            // the field's obstacles known from the start
  bool evaluation_only = false;  // the 50 evaluation worlds 0, 6, ..., 294 instead of all
};

/// One evaluation on the BARN worlds.
struct BarnResult {
  std::string evaluation;
  bool known = false;
  std::vector<size_t> worlds;               // the world indices run, in order
  report::OutcomeSummary summary;           // of all of them
  report::OutcomeSummary tuning, held_out;  // the even worlds (where parameters were chosen), the odd
  double score = 0.0;                       // the mean of barn_score over the worlds
  std::vector<std::pair<int, std::string>> failures;  // (world, "collision" or "timeout")
  double wall_s = 0.0;
  unsigned threads = 0;
};

/// Every evaluation (in order) on the worlds of `data` (all, or the evaluation worlds);
/// navigator(e) gives an evaluation's navigator (evaluation_navigator over barn_navigator, say).
/// Misses are named WORLD_EVALUATION. Throws what the episodes or the callbacks throw.
std::vector<BarnResult> barn_suite(const io::BarnData& data, const std::vector<Evaluation>& evaluations,
                                   const std::function<sim::NavigatorParams(const Evaluation&)>& navigator,
                                   const BarnSuiteOptions& options);

}  // namespace gridnav::experiments
