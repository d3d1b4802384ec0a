// gridnav paper as a library (paper/paper.hpp): each experiment measured, then its section
// composed (paper/sections.hpp), the claims put first.
#include "gridnav/paper/paper.hpp"

#include <fmt/core.h>

#include <chrono>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "gridnav/config/scenario.hpp"
#include "gridnav/core/atomic_file.hpp"
#include "gridnav/io/barn.hpp"
#include "gridnav/paper/sections.hpp"

namespace gridnav::paper {
namespace {

namespace fs = std::filesystem;
using experiments::Evaluation;

void say(const PaperOptions& o, const std::string& line) {
  if (o.log) o.log(line);
}

// The suites' threads and progress line.
experiments::RunOptions run_options(const PaperOptions& o) {
  experiments::RunOptions r;
  r.jobs = o.jobs;
  r.progress = o.progress;
  return r;
}

// The paper's evaluations ("both"), with the ablations or not.
std::vector<Evaluation> evaluations(bool ablation) {
  return experiments::evaluations("both", ablation, "--dwa");
}

std::vector<experiments::MapTable> measure_maps(const PaperOptions& o) {
  std::vector<experiments::MapTable> tables;
  for (const PaperMap& pm : kPaperMaps) {
    say(o, fmt::format("paper: Table 2 on the {} map ({} runs)", pm.name, o.runs));
    tables.push_back(experiments::map_table(o.experiments, pm.name, o.runs));
  }
  return tables;
}

// The Moving AI sets read and searched once, with Table 2's planners and the sine weight's k.
std::vector<experiments::SetTable> measure_movingai(const PaperOptions& o) {
  say(o, fmt::format("paper: Table 2 and the sine weight's k on the Moving AI sets (every {}th query)",
                     o.every));
  std::vector<experiments::PlannerEntry> entries = experiments::table2_entries();
  for (experiments::PlannerEntry& e : experiments::weight_scale_entries(experiments::sweep_scales()))
    entries.push_back(std::move(e));
  return experiments::movingai_tables((fs::path(o.data) / "movingai").string(), o.every, entries);
}

std::vector<DynamicPair> measure_dynamic(const PaperOptions& o) {
  std::vector<DynamicPair> pairs;
  for (const char* name : {"simple_dynamic", "standard_dynamic", "complex_dynamic"}) {
    say(o, fmt::format("paper: {} with the improved DWA ({} runs)", name, o.runs));
    DynamicPair p;
    p.improved = experiments::dynamic_run(o.experiments, name, true, o.runs);
    // The classic evaluation once: it is there for its outcome, and it runs to the time limit.
    say(o, fmt::format("paper: {} with the classic DWA (1 runs)", name));
    p.classic = experiments::dynamic_run(o.experiments, name, false, 1);
    pairs.push_back(std::move(p));
  }
  return pairs;
}

std::vector<experiments::PhasesResult> measure_phases(const PaperOptions& o) {
  say(o, fmt::format("paper: the dynamic scenarios with {} random mover phases, every evaluation", o.phases));
  std::vector<config::Scenario> scenarios;
  for (const char* m : {"simple", "standard", "complex"})
    scenarios.push_back(config::read_scenario(o.experiments + "/scenarios/" + m + "_dynamic.yaml"));
  experiments::PhasesOptions p;
  static_cast<experiments::RunOptions&>(p) = run_options(o);
  p.phases = o.phases;
  auto navigator = [](const config::Scenario& s, const Evaluation& e) {
    return experiments::evaluation_navigator(
        e, [&](bool improved) { return experiments::scenario_navigator(s, improved); });
  };
  return experiments::phases_suite(scenarios, evaluations(true), navigator, p);
}

// BARN, MRPB and the dynamic worlds (seed 1, and seed 2 held out) as `gridnav bench` runs them.
SuiteResults measure_suites(const PaperOptions& o) {
  SuiteResults s;
  say(o, "paper: BARN, 300 worlds, both evaluations");
  const fs::path barn = fs::path(o.data) / "barn";
  const io::BarnData data =
      io::read_barn((barn / "all_300_grids.npy").string(), (barn / "metadata.json").string());
  experiments::BarnSuiteOptions b;
  static_cast<experiments::RunOptions&>(b) = run_options(o);
  auto with = [](sim::NavigatorParams (*make)(bool)) {
    return [make](const Evaluation& e) { return experiments::evaluation_navigator(e, make); };
  };
  s.barn = experiments::barn_suite(data, evaluations(o.ablation), with(experiments::barn_navigator), b);
  say(o, "paper: MRPB, every case, both evaluations");
  std::vector<std::pair<std::string, sim::NavigatorParams>> settings;
  for (const Evaluation& e : evaluations(o.ablation))
    settings.emplace_back(e.name, experiments::evaluation_navigator(e, experiments::mrpb_navigator));
  s.mrpb = experiments::mrpb_suite(experiments::mrpb_cases((fs::path(o.data) / "mrpb").string()), settings,
                                   run_options(o));
  say(o, fmt::format("paper: randomized dynamic worlds, {} a level", o.worlds));
  experiments::DynamicSuiteOptions d;
  static_cast<experiments::RunOptions&>(d) = run_options(o);
  d.count = o.worlds;
  s.dynamic = experiments::dynamic_suite(evaluations(true), with(experiments::dynamic_navigator), d);
  // The dynamic suite's settings were chosen on seed 1's worlds: other worlds, held out.
  say(o, fmt::format("paper: randomized dynamic worlds, held out (seed {})", s.held_out_seed));
  d.seed = s.held_out_seed;
  s.held_out = experiments::dynamic_suite(evaluations(false), with(experiments::dynamic_navigator), d);
  return s;
}

// --out names the report's directory, replaced whole by each run: refuse one that holds
// something else (a home directory given by mistake).
void refuse_foreign_directory(const std::string& dir) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return;
  if (!fs::is_directory(dir, ec)) throw std::invalid_argument("--out " + dir + ": not a directory");
  if (fs::is_empty(dir, ec) || fs::exists(fs::path(dir) / "report.md", ec)) return;
  throw std::invalid_argument("--out " + dir +
                              ": holds no report.md; not replacing it (name a new or empty directory, or an "
                              "earlier report's)");
}

// report.md: the title, how it was made, the claims, then the sections.
std::string report_markdown(const PaperOptions& o, const Report& rep, double wall, unsigned threads) {
  std::ostringstream md;
  md << "# The paper reproduced: hybrid improved JPS and DWA\n\n"
     << "*Path Planning for Mobile Robots Based on a Hybrid-Improved JPS and DWA Algorithm* (Electronics "
        "2025, 14(16), 3221), reproduced by `gridnav paper`"
     << fmt::format(" (--runs {}, Moving AI every {}th query{}) in {:.0f} s on {} threads. ", o.runs, o.every,
                    o.suites ? "" : ", suites skipped", wall, threads)
     << "The paper's maps are not published: ours are designed to its description (`experiments/maps/`), so "
        "our numbers are ours, set beside the paper's. Tables are also written as CSV beside this file, "
        "pictures as PNG and SVG.\n\n"
     << "## The paper's claims\n\n"
     << "Each claim with the rule a case is judged by and how many cases hold (every one: confirmed; some: "
        "confirmed only in part; none: not confirmed). Where the paper gives a figure or ours has a 95% "
        "interval (search times: the runs' spread), a case is evidence only with at least half the paper's "
        "effect and an interval apart from zero: every case holding, not each with evidence, is "
        "*direction only*. The cases and their values are in claims.csv.\n\n";
  for (const report::Claim& c : rep.claims) md << report::claim_markdown(c);
  md << "\n" << rep.body;
  return md.str();
}

}  // namespace

void PaperOptions::validate() const {
  if (runs < 1 || runs > 1000) throw std::invalid_argument("--runs must be 1..1000");
  if (phases < 1 || phases > 100000) throw std::invalid_argument("--phases must be 1..100000");
  if (worlds < 1 || worlds > 100000) throw std::invalid_argument("--worlds must be 1..100000");
  if (every < 1) throw std::invalid_argument("--every must be >= 1");
  if (!fs::is_directory(fs::path(experiments) / "scenarios")) {
    throw std::invalid_argument(
        experiments + ": no scenarios/ in it (run from the repository root, or pass --experiments DIR)");
  }
}

PaperSummary write_paper(const PaperOptions& o) {
  o.validate();
  const auto t0 = std::chrono::steady_clock::now();
  refuse_foreign_directory(o.out);
  // Written into a staging directory and swapped in at the end: a failed or interrupted run
  // leaves the last report whole, never half of each.
  AtomicDirectory staged(o.out);
  const std::string out = staged.staging();
  Report rep;
  const std::vector<experiments::MapTable> maps = measure_maps(o);
  maps_section(maps, o.runs, out, rep);
  const std::vector<experiments::SetTable> sets = measure_movingai(o);
  movingai_section(sets, o.every, (fs::path(o.data) / "movingai").string(), out, rep);
  say(o, "paper: the sine weight's scale k, 0 to 1, on the three maps");
  weight_scale_section(experiments::weight_scale_sweep(maps, sets, o.runs, experiments::sweep_scales()),
                       o.every, out, rep);
  dynamic_section(measure_dynamic(o), o.runs, out, rep);
  phases_section(measure_phases(o), o.phases, out, rep);
  if (o.suites) suites_section(measure_suites(o), out, rep);
  PaperSummary summary;
  summary.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  summary.threads = experiments::thread_count(o.jobs);
  write_file_atomic((fs::path(out) / "claims.csv").string(), report::claims_csv(rep.claims));
  write_file_atomic((fs::path(out) / "report.md").string(),
                    report_markdown(o, rep, summary.wall_s, summary.threads));
  staged.publish();
  summary.report = (fs::path(o.out) / "report.md").string();
  summary.claims = std::move(rep.claims);
  return summary;
}

}  // namespace gridnav::paper
