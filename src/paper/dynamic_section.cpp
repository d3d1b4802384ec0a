// The dynamic runs, Figures 8-10 and section 5.2's claims (paper/sections.hpp: dynamic_section).
#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "format.hpp"
#include "gridnav/paper/sections.hpp"
#include "gridnav/report/render.hpp"
#include "gridnav/report/replay.hpp"

namespace gridnav::paper {
namespace {

using namespace detail;
using experiments::DynamicRun;
namespace fs = std::filesystem;

// The paper's dynamic runs (section 5.2): trajectory points, path length, seconds per run.
struct PaperDynamic {
  const char* scenario;
  int points;
  double length_m, run_s, step_s;
};
constexpr PaperDynamic kPaperDynamic[] = {{"standard_dynamic", 160, 73.1, 350.0, 2.19},
                                          {"complex_dynamic", 137, 64.6, 420.0, 3.07}};

// ---- the dynamic runs ---------------------------------------------------------------------

const char* outcome_of(const sim::EpisodeResult& r) {
  return r.success ? "reached" : r.collision ? "collision" : r.no_path ? "no path" : "timeout";
}

// The dynamic runs' table beside the paper's figures (dynamic_runs.csv).
void dynamic_runs_table(int runs_timed, const std::vector<DynamicPair>& pairs, const fs::path& out,
                        std::string& b) {
  b += "## The dynamic runs (Figures 8-10)\n\n";
  b += fmt::format(
      "The scenarios `experiments/scenarios/<map>_dynamic.yaml`: unknown static cells (gray) revealed by a 5 "
      "m line-of-sight sensor, two horizontal and two vertical movers (red); the navigator of Algorithm 1 "
      "with the paper's DWA (v <= 0.3 m/s, omega <= 0.3 rad/s) and, for comparison, the classic DWA with the "
      "same robot. The improved runs are run {} times (the classic once): the simulation is deterministic, "
      "so the trajectory is the same each time and the runs measure compute time. *Points* are the first "
      "plan's B-spline samples (0.5 m apart), the paper's \"trajectory points\"; *per point* is the "
      "navigator's compute time of a whole run divided by them, and *simulated per point* the simulated "
      "time of the run divided by them: the paper's \"time per step\" (350 s / 160 points = 2.19 s) read "
      "both ways (as simulated time it fits a robot at 73.1 m / 350 s = 0.21 m/s, the speed of its Figure "
      "10); its rows give the 350 s and the 2.19 s under both readings, marked ?, as it does not say "
      "which.\n\n",
      runs_timed);
  std::vector<std::vector<std::string>> rows;
  Csv csv(out / "dynamic_runs.csv",
          {"scenario", "dwa", "success", "collision", "steps", "points", "plan_length_m", "driven_m",
           "time_s", "cycle_us", "run_ms", "per_point_ms", "sim_per_point_s", "min_clearance_m", "replans"});
  for (const DynamicPair& pair : pairs) {
    for (const DynamicRun* run : {&pair.improved, &pair.classic}) {
      const DynamicRun& d = *run;
      const sim::EpisodeResult& r = d.result;
      const double points = double(d.reference_points);
      const double per_point = points > 0 ? d.run_ms / points : 0.0,
                   sim_per_point = points > 0 ? r.time_s / points : 0.0;
      rows.push_back({d.scenario, d.dwa, outcome_of(r), std::to_string(r.steps),
                      std::to_string(d.reference_points), f1(d.reference_length), f1(r.path_length),
                      f1(r.time_s), f1(d.cycle_us), f1(d.run_ms), fmt::format("{:.3f} ms", per_point),
                      fmt::format("{:.2f} s", sim_per_point), f3(r.min_clearance),
                      std::to_string(r.replans)});
      csv.row({d.scenario, d.dwa, r.success ? "1" : "0", r.collision ? "1" : "0", std::to_string(r.steps),
               std::to_string(d.reference_points), f3(d.reference_length), f3(r.path_length), f2(r.time_s),
               f2(d.cycle_us), f3(d.run_ms), fmt::format("{:.5f}", per_point),
               fmt::format("{:.4f}", sim_per_point), f3(r.min_clearance), std::to_string(r.replans)});
    }
  }
  for (const PaperDynamic& p : kPaperDynamic) {
    rows.push_back({fmt::format("*paper: {}*", p.scenario), "improved", "reached", "-",
                    std::to_string(p.points), f1(p.length_m), "-", fmt::format("{:.0f}?", p.run_s), "-",
                    fmt::format("{:.0f} s?", p.run_s), fmt::format("{:.2f} s?", p.step_s),
                    fmt::format("{:.2f} s?", p.step_s), "-", "-"});
  }
  b += md_table({"scenario", "DWA", "outcome", "control cycles", "points", "plan [m]", "driven [m]",
                 "time [s]", "cycle [us]", "compute per run [ms]", "per point", "simulated per point",
                 "least clearance [m]", "replans"},
                rows);
  csv.save();
}

// Figures 8 and 9 (and the simple map's run), and every run's replay page.
void figures_8_9(const std::vector<DynamicPair>& pairs, const fs::path& out, std::string& b) {
  const std::map<std::string, int> figure_of{{"standard_dynamic", 8}, {"complex_dynamic", 9}};
  for (const DynamicPair& pair : pairs) {
    for (const DynamicRun* run : {&pair.improved, &pair.classic}) {
      const std::string stem = fmt::format("{}_{}", run->scenario, run->dwa);
      report::write_replay(run->trace_json, (out / ("replay_" + stem + ".html")).string());
    }
    const DynamicRun& d = pair.improved;
    const std::string stem = fmt::format("{}_{}", d.scenario, d.dwa);
    report::RenderOptions o;
    const auto fig = figure_of.find(d.scenario);
    const std::string label =
        fig == figure_of.end() ? "The dynamic run" : fmt::format("Figure {}", fig->second);
    o.title =
        fmt::format("{}: {} ({}, {:.1f} m in {:.1f} s)", label, d.scenario,
                    d.result.success ? "reached" : "not reached", d.result.path_length, d.result.time_s);
    both_formats(out, "traj_" + stem,
                 [&](const std::string& path) { report::render_trace(d.trace_json, path, o); });
    b += fmt::format(
        "### {}\n\nUnknown obstacles gray, movers red with their tracks dashed (drawn where they are at the "
        "end), the first plan blue with its jump points, replans cyan, the trajectory green, replan points "
        "magenta. Replay: [replay_{}.html](replay_{}.html) (the classic DWA's: "
        "[replay_{}_classic.html](replay_{}_classic.html)).\n\n![{}](traj_{}.png)\n\n",
        o.title, stem, stem, d.scenario, d.scenario, o.title, stem);
  }
}

// Figure 10: the improved runs' velocities with the mover encounters (encounters.csv).
void figure_10(const std::vector<DynamicPair>& pairs, const fs::path& out, std::string& b) {
  b +=
      "### Figure 10: velocities and the movers\n\n"
      "Linear (blue) and angular (purple) velocity of the improved runs, the same scenario without movers "
      "dashed; shaded where a mover is within 2 m of the robot (surface to surface). An encounter is "
      "attributed to the mover only where the run without movers differs, step by step at the nearest place "
      "it passed: *slows* when v falls below 80% of that run's speed there, *steers* when omega differs from "
      "its omega there by more than 0.05 rad/s.\n\n";
  std::vector<std::vector<std::string>> rows;
  Csv enc(out / "encounters.csv",
          {"scenario", "mover", "t_begin_s", "t_end_s", "min_distance_m", "v_before", "v_min", "omega_peak",
           "slowed", "steered", "v_alone", "omega_difference"});
  std::vector<std::string> chatter;
  for (const DynamicPair& pair : pairs) {
    const DynamicRun& d = pair.improved;
    const std::string stem = fmt::format("fig10_{}", d.scenario);
    report::RenderOptions o;
    o.title = d.scenario;
    both_formats(out, stem, [&](const std::string& path) { report::render_velocity(d.trace_json, path, o); });
    b += fmt::format("![velocities of {}]({}.png)\n\n", d.scenario, stem);
    chatter.push_back(
        fmt::format("{} {:.2f} /s ({:.2f} without movers)", d.scenario, d.chatter, d.chatter_alone));
    for (const report::Encounter& e : d.encounters) {
      rows.push_back({d.scenario, std::to_string(e.mover + 1),
                      fmt::format("{:.1f} - {:.1f}", e.t_begin, e.t_end), f2(e.min_distance),
                      fmt::format("{:.2f} -> {:.2f}", e.v_before, e.v_min), f2(e.v_alone), f2(e.omega_peak),
                      f2(e.omega_difference),
                      e.slowed && e.steered ? "slows, steers"
                      : e.slowed            ? "slows"
                      : e.steered           ? "steers"
                                            : "-"});
      enc.row({d.scenario, std::to_string(e.mover + 1), f2(e.t_begin), f2(e.t_end), f3(e.min_distance),
               f3(e.v_before), f3(e.v_min), f3(e.omega_peak), e.slowed ? "1" : "0", e.steered ? "1" : "0",
               f3(e.v_alone), f3(e.omega_difference)});
    }
  }
  b += md_table(
      {"scenario", "mover", "t [s]", "least distance [m]", "v on entry -> least [m/s]",
       "without movers there [m/s]", "peak abs(omega) [rad/s]", "omega differing by [rad/s]", "reaction"},
      rows);
  b += "Chatter, the angular acceleration's sign changes per second: " + joined(chatter) + ".\n\n";
  b += "The paper: for the mover (18,40) -> (10,40) the robot slows from 0.27 to 0.16 m/s at about t = 48 s; "
       "for (20,11) -> (20,29) it turns, the peak angular velocity rising from 0.14 to 0.20 rad/s, at about "
       "t = 123 s. Movers 1 and 2 of `standard_dynamic` are those two.\n\n";
  enc.save();
}

// Figure 10's claim on standard_dynamic: slowing for mover 1, steering round mover 2.
report::Claim figure_10_claim(const DynamicRun& standard) {
  bool slowed = false, steered = false;
  double least_v = NAN, peak_omega = NAN;
  std::vector<std::string> seen;
  for (const report::Encounter& e : standard.encounters) {
    if (e.mover == 0 && e.slowed) slowed = true;
    if (e.mover == 1 && e.steered) steered = true;
    if (e.mover == 0) least_v = std::isnan(least_v) ? e.v_min : std::min(least_v, e.v_min);
    if (e.mover == 1) peak_omega = std::isnan(peak_omega) ? e.omega_peak : std::max(peak_omega, e.omega_peak);
    if (e.mover <= 1) {
      seen.push_back(fmt::format(
          "mover {} at t = {:.0f}-{:.0f} s: v {:.2f} -> {:.2f} m/s ({:.2f} without movers there), peak omega "
          "{:.2f} rad/s (differing from the run without movers by {:.2f})",
          e.mover + 1, e.t_begin, e.t_end, e.v_before, e.v_min, e.v_alone, e.omega_peak, e.omega_difference));
    }
  }
  return {"The robot slows for the horizontal mover and steers round the vertical one (Figure 10).",
          "",
          "on standard_dynamic, near mover 1 below 80% of the speed the run without movers had there; near "
          "mover 2 omega differing from that run's by more than 0.05 rad/s",
          {{"slows for mover 1", least_v, NAN, slowed}, {"steers round mover 2", peak_omega, NAN, steered}},
          seen.empty() ? std::string("no encounter with movers 1 and 2.") : joined(seen) + ".",
          "least speed near mover 1 [m/s]; peak |omega| near mover 2 [rad/s]"};
}

// The compute time per control cycle on standard_dynamic, beside the paper's seconds per step.
report::Claim realtime_claim(const DynamicRun& standard) {
  return {
      "Real-time use",
      "(the paper: 2.19 s and 3.07 s per step in MATLAB).",
      "",
      {},
      fmt::format("our navigator takes {:.0f} us per 0.1 s control cycle on the standard map ({:.3f} ms per "
                  "trajectory point), in C++ on this machine.",
                  standard.cycle_us,
                  standard.reference_points > 0 ? standard.run_ms / double(standard.reference_points) : 0.0),
      "control cycle [us]"};
}

}  // namespace

std::vector<report::Claim> dynamic_claims(const std::vector<DynamicPair>& pairs) {
  const DynamicRun* standard = nullptr;
  int reached = 0, collisions = 0;
  std::vector<std::string> classic_outcomes;
  std::vector<report::ClaimCase> safe_cases, better_cases;
  for (const DynamicPair& p : pairs) {
    if (p.improved.scenario == "standard_dynamic") standard = &p.improved;
    const sim::EpisodeResult& r = p.improved.result;
    const sim::EpisodeResult& classic = p.classic.result;
    reached += r.success;
    collisions += r.collision;
    safe_cases.push_back({p.improved.scenario, r.min_clearance, NAN, r.success && !r.collision});
    better_cases.push_back({p.improved.scenario, r.min_clearance - classic.min_clearance, NAN,
                            (r.success && !classic.success) ||
                                (r.success == classic.success && r.min_clearance >= classic.min_clearance)});
    classic_outcomes.push_back(fmt::format("{} {}", p.classic.scenario, outcome_of(classic)));
  }
  std::vector<report::Claim> claims;
  claims.push_back(
      {"The hybrid navigator reaches the goal among unknown and moving obstacles without collision.", "",
       "reached without a collision", safe_cases,
       fmt::format("{} of {} dynamic scenarios reached, {} collisions.", reached, pairs.size(), collisions),
       "least clearance [m]"});
  if (standard != nullptr) claims.push_back(figure_10_claim(*standard));
  claims.push_back(
      {"The improved DWA is safer than the classic one on the paper's maps",
       "(the scenarios as published: one setting each).",
       "reached where the classic is not, or as often with at least its clearance", better_cases,
       fmt::format(
           "the classic: {}. Both head for the sub-goal (Algorithm 1); the random phases below are the fair "
           "test.",
           joined(classic_outcomes)),
       "least clearance, improved less classic [m]"});
  if (standard != nullptr) claims.push_back(realtime_claim(*standard));
  return claims;
}

void dynamic_section(const std::vector<DynamicPair>& pairs, int runs, const std::string& out_dir,
                     Report& rep) {
  const fs::path out(out_dir);
  dynamic_runs_table(runs, pairs, out, rep.body);
  figures_8_9(pairs, out, rep.body);
  figure_10(pairs, out, rep.body);
  for (report::Claim& c : dynamic_claims(pairs)) rep.claims.push_back(std::move(c));
}

}  // namespace gridnav::paper
