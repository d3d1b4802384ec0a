// gridnav bench barn: the BARN protocol (SPEC 6) on the 300 reconstructed worlds.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "common.hpp"
#include "gridnav/io/barn.hpp"
#include "gridnav/io/error.hpp"
#include "gridnav/io/npy.hpp"
#include "gridnav/sim/episode.hpp"
#include "suites.hpp"

namespace gridnav::app {
namespace {

namespace fs = std::filesystem;

// The BARN world in our frame: x = Gazebo y (forward), y = -Gazebo x, origin (0, 0), 0.15 m
// cells. The 30 x 30 field is columns 34..63; behind it the containment U (side walls on rows 0
// and 29, back wall at Gazebo y = 0.075); in front, open space to the goal.
sim::World barn_world(const Grid& field, bool known) {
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

sim::NavigatorParams barn_navigator(bool improved) {
  sim::NavigatorParams p = suite_navigator(improved);
  auto& r = p.dwa.robot;
  r.radius = 0.225;  // with the 0.075 m cylinders: the data's 2-cell (0.30 m) c-space
  r.v_max = 1.0;
  r.v_min = -0.3;  // the Jackal reverses: the way out of a dead end the sensor showed late
  p.dwa.d_safe = 0.1;
  p.inflation = 0.3;
  p.square_inflation = true;  // the data's c-space: a 5 x 5 window
  p.goal_tolerance = 1.0;     // BARN: success within 1 m
  p.stall_time = 6.0;
  return p;
}

struct Row {
  int world = 0;
  sim::EpisodeResult result;
  double optimal_time = 0.0;
  double score = 0.0;
};

}  // namespace

std::vector<nlohmann::json> barn_suite(const BarnArgs& a) {
  if (a.worlds != "all" && a.worlds != "eval") throw std::invalid_argument("--worlds must be all or eval");
  const io::BarnData barn = io::read_barn((fs::path(a.data) / "all_300_grids.npy").string(),
                                          (fs::path(a.data) / "metadata.json").string());
  const std::vector<Grid>& grids = barn.fields;
  std::vector<int> worlds;
  for (int w = 0; w < int(grids.size()); w += a.worlds == "eval" ? 6 : 1) worlds.push_back(w);
  std::vector<nlohmann::json> out;
  for (const Evaluation& e : dwa_evaluations(a.evaluation, a.ablation)) {
    const sim::NavigatorParams params = evaluation_navigator(e, barn_navigator, a.dwa_set);
    std::vector<Row> rows(worlds.size());
    const auto t0 = std::chrono::steady_clock::now();
    parallel_for(worlds.size(), a.jobs, e.name + " DWA", [&](size_t i) {
      Row& row = rows[i];
      row.world = worlds[i];
      const sim::World world = barn_world(grids[size_t(row.world)], a.known);
      const sim::EpisodeSpec spec{{3.0, 2.25, 0.0}, {13.0, 2.25}, 100.0, 0.1, false};
      row.result = sim::run_episode(world, spec, params);
      row.optimal_time = barn.meta[size_t(row.world)].path_len_m / 2.0;
      const double t = std::clamp(row.result.time_s, 2.0 * row.optimal_time, 8.0 * row.optimal_time);
      row.score = row.result.success ? row.optimal_time / t : 0.0;
    });
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    double score = 0.0;
    nlohmann::json failures = nlohmann::json::array();
    std::vector<sim::EpisodeResult> all, tuning, held_out;
    for (Row& r : rows) {
      score += r.score;
      if (!r.result.success) failures.push_back({r.world, r.result.collision ? "collision" : "timeout"});
      (r.world % 2 == 0 ? tuning : held_out).push_back(r.result);
      all.push_back(std::move(r.result));
    }
    nlohmann::json j = outcome_json(report::summarize(all));
    j["dwa"] = e.name;
    j["known"] = a.known;
    j["score"] = rows.empty() ? 0.0 : score / double(rows.size());
    j["tuning"] = outcome_json(report::summarize(tuning));
    j["held_out"] = outcome_json(report::summarize(held_out));
    j["wall_s"] = wall;
    j["threads"] = thread_count(a.jobs);
    j["failures"] = std::move(failures);
    out.push_back(std::move(j));
  }
  return out;
}

namespace {

int run_barn(const BarnArgs& a) {
  int status = kExitOk;
  for (const nlohmann::json& j : barn_suite(a)) {
    if (a.json) {
      fmt::print("{}\n", j.dump());
    } else {
      fmt::print(
          "BARN, {} DWA, {} worlds ({} field): {}, score {:.4f}, mean time {:.1f} s, wall {:.1f} s on {} "
          "threads\n",
          j["dwa"].get<std::string>(), j["worlds"].get<int>(), a.known ? "known" : "unknown", outcome_text(j),
          j["score"].get<double>(), j["mean_time_s"].get<double>(), j["wall_s"].get<double>(),
          j["threads"].get<unsigned>());
      const auto& t = j["tuning"];
      const auto& h = j["held_out"];
      fmt::print(
          "  tuning split (even worlds): success {:.1f}% of {}; held-out (odd worlds): success {:.1f}% of "
          "{}\n",
          100 * t["success_rate"].get<double>(), t["worlds"].get<int>(),
          100 * h["success_rate"].get<double>(), h["worlds"].get<int>());
      std::string failures;
      for (const auto& f : j["failures"]) {
        failures += fmt::format(" {}({})", f[0].get<int>(), f[1].get<std::string>()[0]);
      }
      if (!failures.empty()) fmt::print("  not reached (c = collision, t = timeout):{}\n", failures);
    }
    if (j["collision_rate"].get<double>() > 0.0) status = kExitNoAnswer;
  }
  if (!a.json) {
    fmt::print(
        "(published move_base DWA baseline in Gazebo: about 85% success, 5.6% collisions; "
        "this simulator is kinematic)\n");
  }
  return status;
}

}  // namespace

void add_bench_barn_command(CLI::App& bench, Action& run) {
  auto args = std::make_shared<BarnArgs>();
  CLI::App* sub = bench.add_subcommand("barn", "The BARN protocol on the 300 reconstructed worlds");
  sub->add_option("--data", args->data, "The BARN data directory")->capture_default_str();
  sub->add_option("--worlds", args->worlds, "all, or eval (the 50 evaluation worlds)")->capture_default_str();
  add_evaluation_flags(*sub, args->evaluation, args->ablation, args->dwa_set);
  sub->add_flag("--known", args->known, "The field's obstacles are known from the start");
  sub->add_option("--jobs", args->jobs, "Threads (0: all cores)")->capture_default_str();
  sub->add_flag("--json", args->json, "One JSON object per evaluation");
  sub->callback([args, &run] { run = [args] { return run_barn(*args); }; });
}

}  // namespace gridnav::app
