#include "gridnav/experiments/mrpb.hpp"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "gridnav/core/occupancy.hpp"
#include "gridnav/experiments/barn.hpp"
#include "gridnav/experiments/robots.hpp"
#include "gridnav/io/error.hpp"
#include "gridnav/io/mrpb.hpp"
#include "gridnav/io/rosmap.hpp"

namespace gridnav::experiments {
namespace {

namespace fs = std::filesystem;

const std::string kPartial = "_partially_unknown";

bool partially_unknown(const std::string& scene) {
  return scene.size() > kPartial.size() && scene.ends_with(kPartial);
}

// The world of one scene. A full map's unknown cells are outside the building: blocked. A
// partially unknown map's are what the robot has not seen yet: free to plan through until the
// sensor shows them; its truth is the full map of the same scene.
sim::World scene_world(const fs::path& root, const std::string& scene) {
  const OccupancyGrid known = io::read_ros_map((root / scene / "map.yaml").string());
  const bool partial = partially_unknown(scene);
  sim::World w;
  w.known = to_grid(known, 65, !partial);
  w.truth = w.known;
  w.resolution = known.resolution;
  w.origin = {known.origin.x, known.origin.y};
  if (!partial) return w;
  const std::string full = scene.substr(0, scene.size() - kPartial.size());
  const Grid truth = to_grid(io::read_ros_map((root / full / "map.yaml").string()));
  if (truth.width() != w.known.width() || truth.height() != w.known.height()) {
    throw io::ParseError((root / full / "map.yaml").string(), 0, "differs in size from " + scene);
  }
  for (int32_t y = 0; y < truth.height(); ++y) {
    for (int32_t x = 0; x < truth.width(); ++x) {
      if (truth.blocked(x, y)) w.truth.set_blocked(x, y, true);
    }
  }
  return w;
}

// The campaign group of a set of cases: their scenes in order ("maze,office01,...").
std::string case_group(const std::vector<MrpbCase>& cases) {
  std::string scenes;
  const std::string* last = nullptr;  // the cases of a scene come together
  for (const MrpbCase& c : cases) {
    if (last != nullptr && *last == c.scene) continue;
    scenes += (last == nullptr ? "" : ",") + c.scene;
    last = &c.scene;
  }
  return scenes;
}

// One setting on every case, on the pool.
MrpbResult run_setting(const std::vector<MrpbCase>& cases, const std::string& name,
                       const sim::NavigatorParams& params, const RunOptions& o) {
  const WallClock clock;
  MrpbResult run;
  run.evaluation = name;
  EpisodeSet set;
  set.label = name + " DWA";
  set.key = {"mrpb", case_group(cases), name, 0, 0, ""};
  for (size_t i = 0; i < cases.size(); ++i) set.indices.push_back(i);
  set.world_of = [&](size_t i) {
    const MrpbCase& c = cases[i];
    return WorldCase{c.world, mrpb_episode(c), c.config, "test " + std::to_string(c.test)};
  };
  set.name_of = [&](size_t i) { return cases[i].scene + "_" + std::to_string(cases[i].test) + "_" + name; };
  set.split_of = [&](size_t i) { return cases[i].test == 1 ? "tuning" : "held_out"; };
  Episodes ran = run_episodes(set, params, o);
  run.cases = std::move(ran.indices);
  run.results = std::move(ran.results);
  std::vector<sim::EpisodeResult> tuning, held_out;
  for (size_t k = 0; k < run.results.size(); ++k) {
    (cases[run.cases[k]].test == 1 ? tuning : held_out).push_back(run.results[k]);
    run.success += run.results[k].success;
    run.collision += run.results[k].collision;
  }
  run.summary = report::summarize(run.results);
  run.tuning = report::summarize(tuning);
  run.held_out = report::summarize(held_out);
  run.wall_s = clock.seconds();
  return run;
}

}  // namespace

sim::NavigatorParams mrpb_navigator(bool improved) { return robot_preset("mrpb", improved); }

std::vector<MrpbCase> mrpb_cases(const std::string& data, const std::vector<std::string>& scenes) {
  const fs::path root = fs::path(data) / "move_base_benchmark" / "map10cm";
  if (!fs::is_directory(root)) throw std::invalid_argument("no move_base_benchmark/map10cm under " + data);
  std::vector<std::string> found;  // the scene directories there are
  for (const auto& e : fs::directory_iterator(root)) {
    if (fs::exists(e.path() / "map.yaml") && fs::exists(e.path() / "config.txt")) {
      found.push_back(e.path().filename().string());
    }
  }
  std::sort(found.begin(), found.end());
  for (const std::string& name : scenes) {
    if (std::find(found.begin(), found.end(), name) != found.end()) continue;
    std::string message = "no MRPB scene '" + name + "' under ";
    message += root.string();
    message += " (there are ";
    for (size_t i = 0; i < found.size(); ++i) {
      if (i > 0) message += ", ";
      message += found[i];
    }
    message += ")";
    throw std::invalid_argument(message);
  }
  if (!scenes.empty()) {
    std::erase_if(found, [&](const std::string& s) {
      return std::find(scenes.begin(), scenes.end(), s) == scenes.end();
    });
  }
  std::vector<MrpbCase> cases;
  for (const std::string& scene : found) {
    const sim::World w = scene_world(root, scene);
    const std::string config = (root / scene / "config.txt").string();
    const auto tests = io::read_mrpb_config(config);
    for (size_t k = 0; k < tests.size(); ++k)
      cases.push_back({scene, config, int(k + 1), tests[k].start, tests[k].goal, w});
  }
  return cases;
}

sim::EpisodeSpec mrpb_episode(const MrpbCase& c) { return {c.start, c.goal, 300.0, 0.2, false}; }

std::vector<MrpbResult> mrpb_suite(const std::vector<MrpbCase>& cases,
                                   const std::vector<std::pair<std::string, sim::NavigatorParams>>& settings,
                                   const RunOptions& options) {
  std::vector<MrpbResult> out;
  out.reserve(settings.size());
  for (const auto& [name, params] : settings) out.push_back(run_setting(cases, name, params, options));
  return out;
}

}  // namespace gridnav::experiments
