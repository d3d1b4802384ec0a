// gridnav bench mrpb: every start and goal of the MRPB sample maps; the partially unknown maps
// with the full maps as the hidden truth (experiments/mrpb.hpp runs them; this prints them).
#include <fmt/core.h>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "common.hpp"
#include "gridnav/config/ros_params.hpp"
#include "gridnav/experiments/mrpb.hpp"
#include "gridnav/report/trace.hpp"
#include "suites.hpp"

namespace gridnav::app {
namespace {

// Each evaluation's navigator, and with --ros-params the same again with the ROS parameter
// files read over it ("NAME+ros"), beside it; what the files did is printed once.
std::vector<std::pair<std::string, sim::NavigatorParams>> mrpb_settings(const MrpbArgs& a) {
  std::vector<std::pair<std::string, sim::NavigatorParams>> out;
  bool reported = false;
  for (const Evaluation& e : dwa_evaluations(a.evaluation, a.ablation)) {
    const sim::NavigatorParams ours =
        evaluation_navigator(e, experiments::mrpb_navigator, a.dwa_set, a.navigator_set);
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

nlohmann::json case_json(const std::string& dwa, const experiments::MrpbCase& c,
                         const sim::EpisodeResult& r) {
  nlohmann::json j;
  j["dwa"] = dwa;
  j["scene"] = c.scene;
  j["test"] = c.test;
  j["success"] = r.success;
  j["collision"] = r.collision;
  j["no_path"] = r.no_path;
  j["time_s"] = r.time_s;
  j["path_length"] = r.path_length;
  j["time_below_safe_s"] = r.time_below_safe;
  j["replans"] = r.replans;
  j["mean_cycle_us"] = r.mean_cycle_us;
  j["contacts"] = nlohmann::json::parse(report::summary_json(r))["contacts"];
  return j;
}

}  // namespace

std::vector<MrpbRun> mrpb_suite(const MrpbArgs& a, std::string& note) {
  const std::vector<experiments::MrpbCase> cases = experiments::mrpb_cases(a.data, a.scenes);
  experiments::RunOptions o = run_options(a.jobs, a.traces);
  o.all_episodes = true;  // every case's trace
  const auto results = experiments::with_campaign(
      a.campaign, o, [&] { return experiments::mrpb_suite(cases, mrpb_settings(a), o); }, &note);
  std::vector<MrpbRun> out;
  for (const experiments::MrpbResult& r : results) {
    MrpbRun run;
    run.dwa = r.evaluation;
    run.success = r.success;
    run.collision = r.collision;
    run.summary = outcome_json(r.summary);
    run.summary["tuning"] = outcome_json(r.tuning);
    run.summary["held_out"] = outcome_json(r.held_out);
    for (size_t k = 0; k < r.cases.size(); ++k)
      run.cases.push_back(case_json(r.evaluation, cases[r.cases[k]], r.results[k]));
    out.push_back(std::move(run));
  }
  return out;
}

namespace {

int run_mrpb(const MrpbArgs& a) {
  int status = kExitOk;
  std::string note;  // the campaign's, printed after the figures it speaks of
  for (const MrpbRun& run : mrpb_suite(a, note)) {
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
  print_campaign_note(note);
  return status;
}

}  // namespace

void add_bench_mrpb_command(CLI::App& bench, Action& run) {
  auto args = std::make_shared<MrpbArgs>();
  CLI::App* sub = bench.add_subcommand("mrpb", "Every MRPB start and goal (partially unknown maps too)");
  sub->add_option("--data", args->data, "The MRPB data directory")->capture_default_str();
  sub->add_option("--scenes", args->scenes, "Only these scenes (comma-separated; default: every one)")
      ->delimiter(',');
  add_evaluation_flags(*sub, args->evaluation, args->ablation, args->dwa_set, args->navigator_set);
  sub->add_option("--jobs", args->jobs, "Threads (0: all cores)")->capture_default_str();
  sub->add_flag("--json", args->json, "One JSON object per case");
  sub->add_option("--traces", args->traces, "Write each case's trace (JSON) into this directory");
  args->campaign.add_to(*sub);
  sub->add_option(
      "--ros-params", args->ros_params,
      "ROS parameter files (move_base DWAPlannerROS, nav2 DWB, costmap inflation): each evaluation "
      "runs again with them over the suite's settings, as NAME+ros");
  sub->callback([args, &run] { run = [args] { return run_mrpb(*args); }; });
}

}  // namespace gridnav::app
