// gridnav bench mrpb: every start and goal of the MRPB sample maps; the partially unknown maps
// with the full maps as the hidden truth.
#include <fmt/core.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "common.hpp"
#include "gridnav/config/ros_params.hpp"
#include "gridnav/core/occupancy.hpp"
#include "gridnav/io/error.hpp"
#include "gridnav/io/mrpb.hpp"
#include "gridnav/io/rosmap.hpp"
#include "gridnav/report/trace.hpp"
#include "gridnav/sim/episode.hpp"
#include "suites.hpp"

namespace gridnav::app {
namespace {

namespace fs = std::filesystem;

struct Case {
  std::string scene;
  int test = 0;
  Pose2D start;
  Point2D goal;
  sim::World world;
};

sim::NavigatorParams mrpb_navigator(bool improved) {
  sim::NavigatorParams p = suite_navigator(improved);
  auto& r = p.dwa.robot;  // MRPB's Pioneer 3-DX: radius 0.25 m, 0.55 m/s (params/)
  r.radius = 0.25;
  r.v_max = 0.55;
  r.v_min = -0.2;
  p.dwa.d_safe = 0.2;
  // Doors and aisles of a few cells: the clearance term asks no more than the path keeps
  // (6 -> 19 of 25 reached when it came; on BARN's clutter it cost 1% and stays off there).
  if (improved) p.dwa.clearance_to_path = true;
  p.goal_tolerance = 0.3;
  p.stall_time = 8.0;
  return p;
}

// Each evaluation's navigator, and with --ros-params the same again with the ROS parameter
// files read over it ("NAME+ros"), beside it; what the files did is printed once.
std::vector<std::pair<std::string, sim::NavigatorParams>> mrpb_settings(const MrpbArgs& a) {
  std::vector<std::pair<std::string, sim::NavigatorParams>> out;
  bool reported = false;
  for (const Evaluation& e : dwa_evaluations(a.evaluation, a.ablation)) {
    const sim::NavigatorParams ours = evaluation_navigator(e, mrpb_navigator, a.dwa_set, a.navigator_set);
    out.emplace_back(e.name, ours);
    if (a.ros_params.empty()) continue;
    sim::NavigatorParams ros = ours;
    const config::RosParamReport r = config::apply_ros_params(a.ros_params, ros);
    if (!reported && !a.json) {
      for (const std::string& l : r.applied) fmt::print(stderr, "gridnav bench mrpb: read {}\n", l);
      for (const std::string& l : r.unmatched) fmt::print(stderr, "gridnav bench mrpb: ignored {}\n", l);
      reported = true;
    }
    out.emplace_back(e.name + "+ros", std::move(ros));
  }
  return out;
}

}  // namespace

std::vector<MrpbRun> mrpb_suite(const MrpbArgs& a) {
  const fs::path root = fs::path(a.data) / "move_base_benchmark" / "map10cm";
  if (!fs::is_directory(root)) throw std::invalid_argument("no move_base_benchmark/map10cm under " + a.data);
  std::vector<Case> cases;
  std::vector<std::string> scenes;
  for (const auto& e : fs::directory_iterator(root)) {
    if (fs::exists(e.path() / "map.yaml") && fs::exists(e.path() / "config.txt")) {
      scenes.push_back(e.path().filename().string());
    }
  }
  std::sort(scenes.begin(), scenes.end());
  for (const std::string& scene : scenes) {
    const OccupancyGrid known = io::read_ros_map((root / scene / "map.yaml").string());
    sim::World w;
    const std::string suffix = "_partially_unknown";
    const bool partial = scene.size() > suffix.size() && scene.ends_with(suffix);
    // A full map's unknown cells are outside the building: blocked. A partially unknown map's
    // are what the robot has not seen yet: free to plan through until the sensor shows them.
    w.known = to_grid(known, 65, !partial);
    w.truth = w.known;
    w.resolution = known.resolution;
    w.origin = {known.origin.x, known.origin.y};
    if (partial) {
      // The hidden truth: the full map of the same scene.
      const std::string full = scene.substr(0, scene.size() - suffix.size());
      const Grid truth = to_grid(io::read_ros_map((root / full / "map.yaml").string()));
      if (truth.width() != w.known.width() || truth.height() != w.known.height()) {
        throw io::ParseError((root / full / "map.yaml").string(), 0, "differs in size from " + scene);
      }
      for (int32_t y = 0; y < truth.height(); ++y) {
        for (int32_t x = 0; x < truth.width(); ++x) {
          if (truth.blocked(x, y)) w.truth.set_blocked(x, y, true);
        }
      }
    }
    const auto tests = io::read_mrpb_config((root / scene / "config.txt").string());
    for (size_t k = 0; k < tests.size(); ++k)
      cases.push_back({scene, int(k + 1), tests[k].start, tests[k].goal, w});
  }
  if (!a.traces.empty()) fs::create_directories(a.traces);
  std::vector<MrpbRun> out;
  for (const auto& [name, params] : mrpb_settings(a)) {
    std::vector<sim::EpisodeResult> results(cases.size());
    parallel_for(cases.size(), a.jobs, name + " DWA", [&](size_t i) {
      const sim::EpisodeSpec spec{cases[i].start, cases[i].goal, 300.0, 0.2, !a.traces.empty()};
      try {
        results[i] = sim::run_episode(cases[i].world, spec, params);
      } catch (const std::invalid_argument& e) {
        throw io::ParseError((root / cases[i].scene / "config.txt").string(), 0,
                             fmt::format("test {}: {}", cases[i].test, e.what()));
      }
      if (a.traces.empty()) return;
      write_case_trace(a.traces, fmt::format("{}_{}_{}", cases[i].scene, cases[i].test, name), cases[i].world,
                       spec, params, results[i]);
      results[i].trace.clear();
      results[i].plans.clear();
    });
    MrpbRun run;
    run.dwa = name;
    std::vector<sim::EpisodeResult> tuning, held_out;
    for (size_t i = 0; i < cases.size(); ++i) (cases[i].test == 1 ? tuning : held_out).push_back(results[i]);
    run.summary = outcome_json(report::summarize(results));
    run.summary["tuning"] = outcome_json(report::summarize(tuning));
    run.summary["held_out"] = outcome_json(report::summarize(held_out));
    for (size_t i = 0; i < cases.size(); ++i) {
      const sim::EpisodeResult& r = results[i];
      run.success += r.success;
      run.collision += r.collision;
      nlohmann::json j;
      j["dwa"] = run.dwa;
      j["scene"] = cases[i].scene;
      j["test"] = cases[i].test;
      j["success"] = r.success;
      j["collision"] = r.collision;
      j["no_path"] = r.no_path;
      j["time_s"] = r.time_s;
      j["path_length"] = r.path_length;
      j["time_below_safe_s"] = r.time_below_safe;
      j["replans"] = r.replans;
      j["mean_cycle_us"] = r.mean_cycle_us;
      j["contacts"] = nlohmann::json::parse(report::summary_json(r))["contacts"];
      run.cases.push_back(std::move(j));
    }
    out.push_back(std::move(run));
  }
  return out;
}

namespace {

int run_mrpb(const MrpbArgs& a) {
  int status = kExitOk;
  for (const MrpbRun& run : mrpb_suite(a)) {
    for (const nlohmann::json& j : run.cases) {
      if (a.json) {
        fmt::print("{}\n", j.dump());
        continue;
      }
      const char* outcome = j["success"].get<bool>()     ? "reached"
                            : j["collision"].get<bool>() ? "COLLISION"
                            : j["no_path"].get<bool>()   ? "no path"
                                                         : "timeout";
      fmt::print(
          "{:<9} {:<34} {:>2}  {:<9} {:>6.1f} s {:>6.1f} m  {:>5.1f} s < 0.2 m  {:>3} replans  {:>5.0f} us\n",
          run.dwa, j["scene"].get<std::string>(), j["test"].get<int>(), outcome, j["time_s"].get<double>(),
          j["path_length"].get<double>(), j["time_below_safe_s"].get<double>(), j["replans"].get<int>(),
          j["mean_cycle_us"].get<double>());
    }
    if (!a.json) {
      fmt::print(
          "MRPB, {} DWA: {} of {} cases reached, {} collisions; {}\n  mean least clearance {:.3f} m, mean "
          "time "
          "within 0.2 m of an obstacle {:.1f} s a case\n",
          run.dwa, run.success, run.cases.size(), run.collision, outcome_text(run.summary),
          run.summary["mean_min_clearance"].get<double>(),
          run.summary["mean_time_below_safe_s"].get<double>());
      const auto& t = run.summary["tuning"];
      const auto& h = run.summary["held_out"];
      fmt::print(
          "  tuning split (test 1): {} of {} reached; held-out (tests 2, 3): {} of {} reached\n\n",
          std::lround(t["success_rate"].get<double>() * t["worlds"].get<int>()), t["worlds"].get<int>(),
          std::lround(h["success_rate"].get<double>() * h["worlds"].get<int>()), h["worlds"].get<int>());
    }
    if (run.collision > 0) status = kExitNoAnswer;
  }
  return status;
}

}  // namespace

void add_bench_mrpb_command(CLI::App& bench, Action& run) {
  auto args = std::make_shared<MrpbArgs>();
  CLI::App* sub = bench.add_subcommand("mrpb", "Every MRPB start and goal (partially unknown maps too)");
  sub->add_option("--data", args->data, "The MRPB data directory")->capture_default_str();
  add_evaluation_flags(*sub, args->evaluation, args->ablation, args->dwa_set, args->navigator_set);
  sub->add_option("--jobs", args->jobs, "Threads (0: all cores)")->capture_default_str();
  sub->add_flag("--json", args->json, "One JSON object per case");
  sub->add_option("--traces", args->traces, "Write each case's trace (JSON) into this directory");
  sub->add_option(
      "--ros-params", args->ros_params,
      "ROS parameter files (move_base DWAPlannerROS, nav2 DWB, costmap inflation): each evaluation "
      "runs again with them over the suite's settings, as NAME+ros");
  sub->callback([args, &run] { run = [args] { return run_mrpb(*args); }; });
}

}  // namespace gridnav::app
