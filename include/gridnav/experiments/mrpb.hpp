#pragma once
// The MRPB benchmark (Wen et al. 2021) as an experiment: every start and goal of its sample maps,
// the partially unknown maps with the full maps as the hidden truth, the Pioneer 3-DX it is run
// with. `gridnav bench mrpb`, `gridnav paper` and Python's mrpb_suite run it from here.
#include <string>
#include <utility>
#include <vector>

#include "gridnav/experiments/suite.hpp"
#include "gridnav/report/stats.hpp"
#include "gridnav/sim/episode.hpp"
#include "gridnav/sim/navigator.hpp"
#include "gridnav/sim/world.hpp"

namespace gridnav::experiments {

/// suite_navigator for MRPB's Pioneer 3-DX (experiments/robots/mrpb.yaml): radius 0.25 m, v in [-0.2, 0.55]
/// m/s, d_safe 0.2 m, success within 0.3 m, 8 s stalls; the improved evaluation keeps its clearance term
/// within what the path keeps (doors and aisles of a few cells).
sim::NavigatorParams mrpb_navigator(bool improved);

/// One start and goal of one scene.
struct MrpbCase {
  std::string scene;   // the directory under move_base_benchmark/map10cm
  std::string config;  // its config.txt, for the messages
  int test = 0;        // 1, 2, 3: the config's line of cases
  Pose2D start;
  Point2D goal;
  sim::World world;  // a partially unknown scene's truth is its full map
};

/// Every case of the scenes under data/move_base_benchmark/map10cm (the directories holding a
/// map.yaml and a config.txt, sorted by name; a `NAME_partially_unknown` scene's truth is NAME's
/// map), or of the `scenes` named only. Throws std::invalid_argument without that directory or
/// for a scene that is not there, io::ParseError for a bad file.
std::vector<MrpbCase> mrpb_cases(const std::string& data, const std::vector<std::string>& scenes = {});

/// The MRPB episode of a case: 300 s, d_safe 0.2 m.
sim::EpisodeSpec mrpb_episode(const MrpbCase& c);

/// One evaluation (or setting) on every case.
struct MrpbResult {
  std::string evaluation;                   // classic, improved, an ablation; NAME+ros with ROS files
  std::vector<size_t> cases;                // the positions of the cases run (all unless sharded)
  std::vector<sim::EpisodeResult> results;  // per case run, in order (traces and plans dropped)
  report::OutcomeSummary summary;           // of all cases
  report::OutcomeSummary tuning, held_out;  // test 1 (where parameters were chosen); tests 2 and 3
  int success = 0, collision = 0;
  double wall_s = 0.0;
};

/// Each named navigator (in order) on every case. Misses are named SCENE_TEST_EVALUATION (with
/// all_episodes every case is). A case the episode refuses (a start in a wall, say) throws
/// io::ParseError naming its config.txt and test.
std::vector<MrpbResult> mrpb_suite(const std::vector<MrpbCase>& cases,
                                   const std::vector<std::pair<std::string, sim::NavigatorParams>>& settings,
                                   const RunOptions& options);

}  // namespace gridnav::experiments
