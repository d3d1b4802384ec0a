// gridnav paper: the paper's experiments end to end -> report.md, CSV tables, pictures, replays.
#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "common.hpp"
#include "gridnav/core/atomic_file.hpp"
#include "gridnav/experiments/paper.hpp"
#include "gridnav/experiments/weight_scale.hpp"
#include "gridnav/report/claims.hpp"
#include "gridnav/report/render.hpp"
#include "gridnav/report/replay.hpp"
#include "gridnav/report/stats.hpp"
#include "gridnav/report/tables.hpp"
#include "suites.hpp"

namespace gridnav::app {
namespace {

using experiments::DynamicRun;
using experiments::MapTable;
using experiments::PlannerRun;
using experiments::SetTable;
using experiments::Tally;

namespace fs = std::filesystem;

struct PaperArgs {
  std::string out = "out/paper";
  int runs = 10;
  std::string experiments = "experiments";
  std::string data = "../shared/data";
  int64_t every = 40;
  bool suites = true;
  int jobs = 0;
  int phases = 100;       // random mover phases per dynamic scenario
  int worlds = 100;       // randomized dynamic worlds per level (bench dynamic --count)
  bool ablation = false;  // the ablations on BARN and MRPB too (always on the dynamic ones)
};

// The paper's Table 2 figures for original and improved JPS (section 5.1).
struct PaperMap {
  const char* name;
  double jps_s, improved_s;
  int jps_nodes, improved_nodes;
};
constexpr PaperMap kPaperMaps[] = {
    {"simple", 0.42, 0.26, 12, 8}, {"standard", 0.84, 0.53, 78, 19}, {"complex", 0.88, 0.57, 57, 15}};

// The paper's dynamic runs (section 5.2): trajectory points, path length, seconds per run.
struct PaperDynamic {
  const char* scenario;
  int points;
  double length_m, run_s, step_s;
};
constexpr PaperDynamic kPaperDynamic[] = {{"standard_dynamic", 160, 73.1, 350.0, 2.19},
                                          {"complex_dynamic", 137, 64.6, 420.0, 3.07}};

double reduction(double before, double after) { return before > 0.0 ? 100.0 * (1.0 - after / before) : 0.0; }

using Csv = report::CsvTable;

std::string md_table(const std::vector<std::string>& header,
                     const std::vector<std::vector<std::string>>& rows) {
  return report::markdown_table(header, rows);
}

std::string f1(double v) { return fmt::format("{:.1f}", v); }
std::string f2(double v) { return fmt::format("{:.2f}", v); }
std::string f3(double v) { return fmt::format("{:.3f}", v); }
std::string pct(double v) { return fmt::format("{:.1f}%", v); }
std::string signed_pct(double v) { return fmt::format("{:+.2f}%", v); }

// "a, b, c" from the parts.
std::string joined(const std::vector<std::string>& parts) {
  std::string s;
  for (size_t i = 0; i < parts.size(); ++i) s += (i > 0 ? ", " : "") + parts[i];
  return s;
}

// Both a PNG (for the report) and an SVG of each picture.
template <class Draw>
void both_formats(const fs::path& dir, const std::string& stem, Draw&& draw) {
  draw((dir / (stem + ".png")).string());
  draw((dir / (stem + ".svg")).string());
}

struct Report {
  std::vector<report::Claim> claims;  // the verdicts, first in the report
  std::string body;
};

// ---- Table 2 on the paper's maps ---------------------------------------------------------

// Table 2 on each map: every planner's length, expanded nodes and times (table2.csv).
void table2_tables(const PaperArgs& a, const std::vector<MapTable>& tables, const fs::path& out,
                   Report& rep) {
  std::string& b = rep.body;
  b += "## Table 2: the paper's three maps\n\n";
  b += fmt::format(
      "Each planner on the map of the static scenario (`experiments/scenarios/<map>_static.yaml`; one cell = "
      "1 m, a point robot on the grid: no inflation), from the scenario's start cell to its goal cell. Time: "
      "the mean of {} runs, each run the mean of enough searches for 2 ms (one search on a 50 x 50 map takes "
      "microseconds); the paper's times are MATLAB seconds on an i5-10210U, so compare ratios, not values. "
      "Expanded: nodes popped from the open list (for the JPS family, jump points). Length against the "
      "optimum of Dijkstra's search.\n\n",
      a.runs);
  Csv csv(out / "table2.csv", {"map", "planner", "length_m", "length_ratio", "expanded", "generated",
                               "time_us", "fastest_run_us", "repeats", "fallback"});
  for (const MapTable& t : tables) {
    const sim::World& w = t.scenario.world;
    b +=
        fmt::format("### {} map ({} x {}), start ({},{}), goal ({},{}), optimum {:.2f} m\n\n", t.name,
                    w.truth.width(), w.truth.height(), t.start.x, t.start.y, t.goal.x, t.goal.y, t.optimal_m);
    std::vector<std::vector<std::string>> rows;
    for (const PlannerRun& p : t.planners) {
      if (p.label.starts_with("jps-imp:")) continue;  // the ablation has its own table
      const plan::PlanStats& st = p.result.stats;
      const std::string shown = p.label == "bijps" ? "bijps (Wang et al.)"
                                : p.label == experiments::kLiteralLabel
                                    ? "jps-improved, k = 1 (the literal reading)"
                                    : p.label;
      rows.push_back({shown, f2(p.length_m), fmt::format("{:.4f}", p.ratio), std::to_string(st.expanded),
                      f2(p.time_us), f2(p.time_min_us)});
    }
    rows.push_back({"jps-improved + B-spline", f2(t.curve.length),
                    fmt::format("{:.4f}", t.curve.length / t.optimal_m), "-", "-", "-"});
    b += md_table({"planner", "length [m]", "vs optimum", "expanded", "time [us]", "fastest run [us]"}, rows);
    b += fmt::format(
        "B-spline: {:+.2f}% length against its jump-point polyline, {} samples at 0.5 m, max curvature "
        "{:.3f} 1/m, least clearance {:.3f} m (it must keep {:.3f} m: never inside a blocked cell){}.\n\n",
        100.0 * t.curve.length_increase, t.curve.samples.size(), t.curve.max_curvature, t.curve.min_clearance,
        t.curve_radius_m, t.curve.fallback ? ", FELL BACK to the polyline" : "");
    for (const PlannerRun& p : t.planners) {
      csv.row({t.name, p.label, f3(p.length_m), fmt::format("{:.6f}", p.ratio),
               std::to_string(p.result.stats.expanded), std::to_string(p.result.stats.generated),
               f3(p.time_us), f3(p.time_min_us), std::to_string(p.repeats),
               p.result.stats.fallback ? "yes" : "no"});
    }
  }
  csv.save();
}

// The improved JPS against one baseline on one map: reductions [%] and the length change [%].
struct AgainstBaseline {
  double nodes, time, length;
  report::MeanInterval time_interval;
};

AgainstBaseline against(const MapTable& t, const std::string& baseline) {
  const PlannerRun& base = t.run(baseline);
  const PlannerRun& imp = t.run("jps-improved");
  return {reduction(double(base.result.stats.expanded), double(imp.result.stats.expanded)),
          reduction(base.time_us, imp.time_us), 100.0 * (imp.length_m / base.length_m - 1.0),
          report::reduction_interval(report::mean_interval(base.run_us), report::mean_interval(imp.run_us))};
}

// The improved JPS against original JPS on one map, beside the paper's figures.
struct MapReduction : AgainstBaseline {
  double paper_nodes, paper_time;  // the paper's reductions [%]
  double bijps_longer;             // bijps's length against the improved JPS's [%]
  bool bijps_worse;                // bijps both longer and slower
};

MapReduction map_reduction(const MapTable& t, const PaperMap& pm) {
  const PlannerRun& imp = t.run("jps-improved");
  const PlannerRun& bi = t.run("bijps");
  return {against(t, "jps"), reduction(pm.jps_nodes, pm.improved_nodes), reduction(pm.jps_s, pm.improved_s),
          100.0 * (bi.length_m / imp.length_m - 1.0),
          bi.length_m > imp.length_m + 1e-9 && bi.time_us > imp.time_us};
}

// The reductions table beside the paper's (table2_reductions.csv).
void reductions_table(const std::vector<MapTable>& tables, const fs::path& out, std::string& b) {
  b += "### Improved JPS against original JPS, beside the paper\n\n";
  std::vector<std::vector<std::string>> rows;
  Csv red(out / "table2_reductions.csv",
          {"map", "jps_expanded", "improved_expanded", "nodes_reduction_pct", "paper_nodes_reduction_pct",
           "jps_time_us", "improved_time_us", "time_reduction_pct", "time_reduction_lo", "time_reduction_hi",
           "paper_time_reduction_pct", "length_change_pct"});
  for (size_t i = 0; i < tables.size(); ++i) {
    const MapTable& t = tables[i];
    const PaperMap& pm = kPaperMaps[i];
    const PlannerRun& jps = t.run("jps");
    const PlannerRun& imp = t.run("jps-improved");
    const MapReduction r = map_reduction(t, pm);
    rows.push_back(
        {t.name, fmt::format("{} -> {}", jps.result.stats.expanded, imp.result.stats.expanded), pct(r.nodes),
         fmt::format("{} -> {}: {}", pm.jps_nodes, pm.improved_nodes, pct(r.paper_nodes)),
         fmt::format("{} -> {} us", f2(jps.time_us), f2(imp.time_us)),
         fmt::format("{} [{:.1f}, {:.1f}]", pct(r.time), r.time_interval.lo, r.time_interval.hi),
         fmt::format("{} -> {} s: {}", pm.jps_s, pm.improved_s, pct(r.paper_time)), signed_pct(r.length)});
    red.row({t.name, std::to_string(jps.result.stats.expanded), std::to_string(imp.result.stats.expanded),
             f2(r.nodes), f2(r.paper_nodes), f3(jps.time_us), f3(imp.time_us), f2(r.time),
             f2(r.time_interval.lo), f2(r.time_interval.hi), f2(r.paper_time), f3(r.length)});
  }
  b += md_table({"map", "expanded (ours)", "reduction (ours)", "paper", "time (ours)",
                 "reduction (ours) [95% interval]", "paper", "length change (ours)"},
                rows);
  b += "The time reduction's interval is conservative: the reductions at the ends of both planners' 95% t "
       "intervals over the runs (each run's mean of its repeats); with one run it is unknown.\n\n";
  red.save();
}

// ---- against a Euclidean JPS, the paper's baseline --------------------------------------

// The mean over the maps, its interval the mean of the ends (each a conservative bound).
AgainstBaseline mean_against(const std::vector<MapTable>& tables, const std::string& baseline) {
  AgainstBaseline m{0, 0, 0, {}};
  m.time_interval.lo = m.time_interval.hi = 0.0;
  for (const MapTable& t : tables) {
    const AgainstBaseline a = against(t, baseline);
    const double n = double(tables.size());
    m.nodes += a.nodes / n;
    m.time += a.time / n;
    m.length += a.length / n;
    m.time_interval.lo += a.time_interval.lo / n;
    m.time_interval.hi += a.time_interval.hi / n;
  }
  m.time_interval.mean = m.time;
  return m;
}

// The paper's baseline is a Euclidean JPS ("Traditional methods typically adopt the Euclidean
// distance"): jps-imp:none, the improved planner with the pruning and the weight off. Ours, jps,
// is octile. Both beside each other, and the abstract's means over the three maps.
void euclidean_baseline(const std::vector<MapTable>& tables, Report& rep) {
  constexpr double kPaperNodes = 60.9, kPaperTime = 36.7;  // the abstract: the means of Table 2
  std::string& b = rep.body;
  b += "### Against a Euclidean JPS, the paper's baseline\n\n"
       "The paper's original JPS uses the Euclidean heuristic (\"Traditional methods typically adopt the "
       "Euclidean distance\"); ours (`jps`) is octile. `jps-imp:none` is a Euclidean JPS (the improved "
       "planner's code with the pruning and the weight off). The improved JPS against each, and the means "
       "over the three maps beside the abstract's 60.9% fewer nodes and 36.7% less time.\n\n";
  std::vector<std::vector<std::string>> rows;
  auto row = [&](const std::string& name, const AgainstBaseline& e, const AgainstBaseline& o) {
    auto time = [](const AgainstBaseline& x) {
      return fmt::format("{} [{:.1f}, {:.1f}]", pct(x.time), x.time_interval.lo, x.time_interval.hi);
    };
    rows.push_back(
        {name, pct(e.nodes), time(e), signed_pct(e.length), pct(o.nodes), time(o), signed_pct(o.length)});
  };
  for (const MapTable& t : tables) row(t.name, against(t, "jps-imp:none"), against(t, "jps"));
  const AgainstBaseline me = mean_against(tables, "jps-imp:none"), mo = mean_against(tables, "jps");
  row("**mean**", me, mo);
  rows.push_back({"*paper*", pct(kPaperNodes), pct(kPaperTime), "similar", "", "", ""});
  b += md_table({"map", "nodes vs Euclidean JPS", "time vs Euclidean JPS", "length vs Euclidean JPS",
                 "nodes vs octile JPS", "time vs octile JPS", "length vs octile JPS"},
                rows);
  auto similar = [](double length) { return std::abs(length) <= 2.0; };
  rep.claims.push_back(
      {"On average over the three maps, 60.9% fewer expanded nodes and 36.7% less search time than the "
       "original JPS, with similar path lengths (the abstract).",
       "(the paper's baseline is a Euclidean JPS; ours is octile: judged against both).",
       "fewer nodes, less time, a mean length within 2% of the baseline's",
       {{"nodes, Euclidean JPS", me.nodes, kPaperNodes, me.nodes > 0.0},
        {"time, Euclidean JPS", me.time, kPaperTime, me.time > 0.0, me.time_interval.lo, me.time_interval.hi},
        {"length, Euclidean JPS", me.length, NAN, similar(me.length)},
        {"nodes, octile JPS", mo.nodes, kPaperNodes, mo.nodes > 0.0},
        {"time, octile JPS", mo.time, kPaperTime, mo.time > 0.0, mo.time_interval.lo, mo.time_interval.hi},
        {"length, octile JPS", mo.length, NAN, similar(mo.length)}},
       fmt::format("against the Euclidean JPS {:.1f}% fewer nodes, {:.1f}% [{:.1f}, {:.1f}] less time, paths "
                   "{:+.2f}% on average; against the octile JPS {:.1f}%, {:.1f}% [{:.1f}, {:.1f}], {:+.2f}%.",
                   me.nodes, me.time, me.time_interval.lo, me.time_interval.hi, me.length, mo.nodes, mo.time,
                   mo.time_interval.lo, mo.time_interval.hi, mo.length),
       "reduction against the baseline [%]; mean length change [%]"});
}

// The B-spline both ways on every planner's path, and the paper's "increase below 2%", which
// reads as interpolation: an approximating curve cuts the corners and is shorter.
void spline_section(const std::vector<MapTable>& tables, Report& rep) {
  std::string& b = rep.body;
  b +=
      "### The B-spline on every planner's path\n\n"
      "Each planner's jump points smoothed by the cubic B-spline both ways (`--spline`): *approximate* takes "
      "the control polygon's points (the jump points and points at most 2 cells apart between them) as its "
      "control points and cuts the corners; *interpolate* passes through them (the paper's \"cubic "
      "B-spline interpolation\"), so it is never shorter than the polyline. Length against the polyline; "
      "both kept sqrt(2)/2 cell from every blocked cell's centre, repaired where the curve came nearer.\n\n";
  std::vector<std::vector<std::string>> rows;
  std::vector<report::ClaimCase> cases;
  std::vector<std::string> notes;
  for (const MapTable& t : tables) {
    for (size_t i = 0; i + 1 < t.splines.size(); i += 2) {
      const experiments::SplineRun& a = t.splines[i];
      const experiments::SplineRun& in = t.splines[i + 1];
      auto cell = [](const experiments::SplineRun& s) {
        return signed_pct(100.0 * s.length_increase) + (s.fallback ? " (the polyline)" : "");
      };
      rows.push_back({t.name, a.planner, cell(a), cell(in)});
      if (a.planner != "jps-improved") continue;
      const double inc = 100.0 * in.length_increase;
      cases.push_back({t.name, inc, NAN, !in.fallback && inc >= -1e-9 && inc < 2.0});
      notes.push_back(
          fmt::format("{} {:+.2f}% (approximating {:+.2f}%)", t.name, inc, 100.0 * a.length_increase));
    }
  }
  b += md_table({"map", "planner", "approximate", "interpolate"}, rows);
  rep.claims.push_back({"The B-spline changes the path length by less than 2% (an increase).",
                        "(read as interpolation, on the improved JPS's path).",
                        "the interpolating curve up to 2% longer than the jump-point polyline", cases,
                        joined(notes) + " against the polyline; the approximating curve cuts the corners.",
                        "length change of the interpolating curve against the polyline [%]"});
}

// The claims of section 5.1 on the three maps, case by case.
void table2_claims(const std::vector<MapTable>& tables, Report& rep) {
  std::vector<report::ClaimCase> nodes_cases, time_cases, length_cases, bijps_cases;
  std::vector<std::string> length_notes;
  for (size_t i = 0; i < tables.size(); ++i) {
    const std::string& name = tables[i].name;
    const MapReduction r = map_reduction(tables[i], kPaperMaps[i]);
    nodes_cases.push_back({name, r.nodes, r.paper_nodes, r.nodes > 0.0});
    time_cases.push_back({name, r.time, r.paper_time, r.time > 0.0, r.time_interval.lo, r.time_interval.hi});
    length_cases.push_back({name, r.length, NAN, std::abs(r.length) < 1e-6});
    bijps_cases.push_back({name, r.bijps_longer, NAN, r.bijps_worse});
    length_notes.push_back(fmt::format("{} {:+.2f}%", name, r.length));
  }
  // The claims.
  rep.claims.push_back(
      {"The improved JPS expands fewer nodes than the original JPS (paper: 33.3%, 75.6%, 73.7% "
       "fewer on the three maps).",
       "", "fewer expanded nodes than JPS on the map", nodes_cases, "see the reductions table.",
       "expanded-node reduction against JPS [%]"});
  rep.claims.push_back({"It searches faster (paper: 38.1%, 36.9%, 35.2% less time).", "",
                        "less mean search time than JPS on the map", time_cases, "see the reductions table.",
                        "search-time reduction against JPS [%]"});
  rep.claims.push_back({"It preserves path quality, with overall shorter paths.", "",
                        "as long as JPS's path on the map", length_cases,
                        "length against original JPS (which is optimal, so nothing can be shorter): " +
                            joined(length_notes) + ".",
                        "length change against JPS [%]"});
  rep.claims.push_back(
      {"Wang et al.'s bidirectional JPS gives longer paths and longer searches than the improved JPS.", "",
       "both longer and slower on the map", bijps_cases, "see Table 2.",
       "bijps's length against the improved JPS's [% longer]"});
}

// The ablation on the three maps: each improvement alone, and its claim.
void ablation_table(const std::vector<MapTable>& tables, Report& rep) {
  std::string& b = rep.body;
  std::vector<std::vector<std::string>> rows;
  b += "### Ablation: each improvement alone\n\n"
       "`jps-imp:prune` is the quadrant pruning with the plain Euclidean heuristic, `jps-imp:weight` the "
       "sine-weighted heuristic without pruning, `jps-imp:none` neither (the improved planner's code with "
       "both off: JPS with the Euclidean heuristic), all at the default k = 0.4 (the rule's); "
       "`jps-improved k=1` the whole method at the literal reading (the sine weight's section). "
       "Reductions against original JPS.\n\n";
  std::map<std::string, int> alone_nodes, alone_time;
  for (const MapTable& t : tables) {
    const PlannerRun& jps = t.run("jps");
    for (const char* label :
         {"jps-imp:none", "jps-imp:prune", "jps-imp:weight", "jps-improved", experiments::kLiteralLabel}) {
      const PlannerRun& p = t.run(label);
      const double nodes = reduction(double(jps.result.stats.expanded), double(p.result.stats.expanded));
      const double time = reduction(jps.time_us, p.time_us);
      alone_nodes[label] += nodes > 0.0;
      alone_time[label] += time > 0.0;
      rows.push_back({t.name, label, std::to_string(p.result.stats.expanded), pct(nodes), f2(p.time_us),
                      pct(time), fmt::format("{:.4f}", p.ratio), p.result.stats.fallback ? "yes" : "no"});
    }
  }
  b += md_table({"map", "variant", "expanded", "nodes vs JPS", "time [us]", "time vs JPS",
                 "length vs optimum", "fallback search"},
                rows);
  // Judged by the expanded nodes, which repeat exactly; a few microseconds of search time on these
  // maps can go either way when the machine is busy, so the times are only reported.
  rep.claims.push_back(
      {"Each improvement helps on its own",
       "(the paper shows only both together).",
       "fewer expanded nodes than JPS on all three maps",
       {{"quadrant pruning alone", double(alone_nodes["jps-imp:prune"]), NAN,
         alone_nodes["jps-imp:prune"] == 3},
        {"sine weight alone", double(alone_nodes["jps-imp:weight"]), NAN,
         alone_nodes["jps-imp:weight"] == 3}},
       fmt::format(
           "pruning alone expands fewer nodes than JPS on {} of 3 maps (and is faster on {}); the sine "
           "weight alone on {} (faster on {}; ablation table).",
           alone_nodes["jps-imp:prune"], alone_time["jps-imp:prune"], alone_nodes["jps-imp:weight"],
           alone_time["jps-imp:weight"]),
       "maps (of 3) with fewer expanded nodes than JPS"});
}

// Figures 5-7: each map with the searches of JPS, bijps and the improved JPS (PNG and SVG).
void figures_5_to_7(const std::vector<MapTable>& tables, const fs::path& out, std::string& b) {
  b += "## Figures 5-7: the searches on the three maps\n\n"
       "Start green, goal blue, obstacles black, expanded nodes yellow, jump points purple, the raw path "
       "red over the jump points' purple line, the B-spline orange (on the improved planner's picture). SVG "
       "beside each PNG.\n\n";
  int figure = 5;
  for (const MapTable& t : tables) {
    b += fmt::format("### Figure {}: the {} map\n\n", figure, t.name);
    for (const char* label : {"jps", "bijps", "jps-improved"}) {
      const PlannerRun& p = t.run(label);
      report::PlanPicture pic;
      pic.map = &t.scenario.world.truth;
      pic.resolution = t.scenario.world.resolution;
      pic.origin = t.scenario.world.origin;
      pic.start = t.start;
      pic.goal = t.goal;
      pic.expanded = p.result.expanded_cells;
      pic.jump_points = p.result.waypoints;
      pic.path = p.result.cells;
      if (std::string(label) == "jps-improved") {
        for (const auto& s : t.curve.samples) pic.curve.push_back({s.pose.x, s.pose.y});
      }
      report::RenderOptions o;
      o.width_px = 700;
      o.title = fmt::format("Figure {}: {} map, {}: {} expanded, {:.2f} m", figure, t.name, label,
                            p.result.stats.expanded, p.length_m);
      const std::string stem = fmt::format("fig{}_{}_{}", figure, t.name, label);
      both_formats(out, stem, [&](const std::string& path) { report::render_plan(pic, path, o); });
      b += fmt::format("![{}]({}.png)\n", o.title, stem);
    }
    b += "\n";
    ++figure;
  }
}

std::vector<MapTable> paper_maps_section(const PaperArgs& a, const fs::path& out, Report& rep) {
  std::vector<MapTable> tables;
  for (const PaperMap& pm : kPaperMaps) {
    fmt::print(stderr, "paper: Table 2 on the {} map ({} runs)\n", pm.name, a.runs);
    tables.push_back(experiments::map_table(a.experiments, pm.name, a.runs));
  }
  table2_tables(a, tables, out, rep);
  reductions_table(tables, out, rep.body);
  table2_claims(tables, rep);
  spline_section(tables, rep);
  euclidean_baseline(tables, rep);
  ablation_table(tables, rep);  // the body's next table, and the claim after section 5.1's
  figures_5_to_7(tables, out, rep.body);
  return tables;
}

// ---- Table 2 on Moving AI ----------------------------------------------------------------

// How often the quadrant pruning alone finds no path: the improved JPS then searches again with
// the pruning off (its fallback), which is what keeps it complete.
void pruning_fallback_claim(const std::vector<SetTable>& sets, Report& rep) {
  std::vector<report::ClaimCase> cases;
  std::vector<std::string> rates;
  for (const SetTable& s : sets) {
    if (s.name == "all") continue;
    const Tally& t = s.tally("jps-improved");
    const double rate = t.queries > 0 ? 100.0 * double(t.fallbacks) / double(t.queries) : 0.0;
    cases.push_back({s.name, rate, NAN, t.fallbacks == 0});
    rates.push_back(fmt::format("{} {:.1f}%", s.name, rate));
  }
  const Tally& all = sets.back().tally("jps-improved");
  const report::Rate r = report::wilson(int(all.fallbacks), int(all.queries));
  rep.claims.push_back(
      {"Quadrant pruning keeps only the directions towards the goal's quadrant.",
       "(read here: the pruned search alone finds a path; where it finds none, ours searches again with "
       "the pruning off, the fallback that keeps it complete).",
       "no fallback search on the Moving AI set", cases,
       fmt::format("the pruned search needs its fallback on {} of {} queries ({}): {}.", all.fallbacks,
                   all.queries, r.text(), joined(rates)),
       "queries that needed the fallback [%]"});
}

// The Moving AI sets read and searched once, with Table 2's planners and the sine weight's k.
std::vector<SetTable> movingai_sets(const PaperArgs& a) {
  const std::string dir = (fs::path(a.data) / "movingai").string();
  fmt::print(stderr, "paper: Table 2 and the sine weight's k on the Moving AI sets (every {}th query)\n",
             a.every);
  std::vector<experiments::PlannerEntry> entries = experiments::table2_entries();
  for (experiments::PlannerEntry& e : experiments::weight_scale_entries(experiments::sweep_scales()))
    entries.push_back(std::move(e));
  return experiments::movingai_tables(dir, a.every, entries);
}

void movingai_section(const PaperArgs& a, const std::vector<SetTable>& sets, const fs::path& out,
                      Report& rep) {
  const std::string dir = (fs::path(a.data) / "movingai").string();
  std::string& b = rep.body;
  b += fmt::format(
      "## Table 2 on the Moving AI sets\n\nEvery {}th query of every `.scen` file under `{}` (maps of 512 x "
      "512 cells and more, where search times mean something), each query once; lengths against the files' "
      "optimal lengths. Means over the queries.\n\n",
      a.every, dir);
  std::vector<std::vector<std::string>> rows;
  Csv csv(out / "movingai.csv", {"set", "planner", "queries", "optimal", "suboptimal", "failed", "invalid",
                                 "mean_ratio", "max_ratio", "mean_expanded", "mean_us", "p95_us"});
  const std::vector<experiments::PlannerEntry> table2 = experiments::table2_entries();
  for (const SetTable& s : sets) {
    for (const experiments::PlannerEntry& e : table2) {  // the k sweep's are in weight_scale.csv
      const Tally& t = s.tally(e.label);
      csv.row({s.name, t.planner, std::to_string(t.queries), std::to_string(t.optimal),
               std::to_string(t.suboptimal), std::to_string(t.failed), std::to_string(t.invalid),
               fmt::format("{:.6f}", t.mean_ratio()), fmt::format("{:.6f}", t.max_ratio),
               f1(t.mean_expanded()), f2(t.mean_us()), f2(t.p95_us())});
    }
    const Tally& jps = s.tally("jps");
    const Tally& imp = s.tally("jps-improved");
    const Tally& bi = s.tally("bijps");
    const Tally& astar = s.tally("astar");
    rows.push_back({s.name == "all" ? "**all**" : s.name, std::to_string(jps.queries), f1(astar.mean_us()),
                    f1(jps.mean_us()), f1(bi.mean_us()), f1(imp.mean_us()),
                    pct(reduction(jps.mean_us(), imp.mean_us())), f1(jps.mean_expanded()),
                    f1(imp.mean_expanded()), pct(reduction(jps.mean_expanded(), imp.mean_expanded())),
                    fmt::format("{:.4f} / {:.3f}", imp.mean_ratio(), imp.max_ratio),
                    fmt::format("{:.4f} / {:.3f}", bi.mean_ratio(), bi.max_ratio)});
  }
  b += md_table(
      {"set", "queries", "A* [us]", "JPS [us]", "bijps [us]", "improved [us]", "time vs JPS", "JPS expanded",
       "improved expanded", "nodes vs JPS", "improved length ratio mean / max", "bijps ratio mean / max"},
      rows);
  const SetTable& all = sets.back();
  rows.clear();
  const Tally& jps = all.tally("jps");
  for (const char* label : {"jps", "jps-imp:none", "jps-imp:prune", "jps-imp:weight", "jps-improved",
                            experiments::kLiteralLabel}) {
    const Tally& t = all.tally(label);
    rows.push_back({label, f1(t.mean_expanded()), pct(reduction(jps.mean_expanded(), t.mean_expanded())),
                    f1(t.mean_us()), pct(reduction(jps.mean_us(), t.mean_us())),
                    fmt::format("{:.5f}", t.mean_ratio()), fmt::format("{:.3f}", t.max_ratio),
                    std::to_string(t.fallbacks)});
  }
  b += "The ablation on all sets:\n\n";
  b += md_table({"variant", "mean expanded", "vs JPS", "mean time [us]", "vs JPS", "mean length ratio",
                 "max ratio", "fallback searches"},
                rows);
  int nodes_hold = 0, time_hold = 0, n = 0;
  std::vector<std::string> fewer, faster;
  std::vector<report::ClaimCase> cases;
  for (const SetTable& s : sets) {
    if (s.name == "all") continue;
    ++n;
    const double nodes = reduction(s.tally("jps").mean_expanded(), s.tally("jps-improved").mean_expanded());
    const double time = reduction(s.tally("jps").mean_us(), s.tally("jps-improved").mean_us());
    nodes_hold += nodes > 0.0;
    time_hold += time > 0.0;
    cases.push_back({s.name, nodes, NAN, nodes > 0.0 && time > 0.0});
    fewer.push_back(fmt::format("{} {:.1f}%", s.name, nodes));
    faster.push_back(fmt::format("{} {:.1f}%", s.name, time));
  }
  const Tally& imp = all.tally("jps-improved");
  rep.claims.push_back(
      {"On larger maps the improved JPS keeps its advantage", "(the paper tests only its three maps).",
       "fewer nodes and less time than JPS on the Moving AI set", cases,
       fmt::format(
           "fewer nodes on {} of {} sets ({}), less time on {} of {} ({}); its paths are {:.2f}% longer "
           "than optimal on average, {:.1f}% at worst (the weighted heuristic is inadmissible).",
           nodes_hold, n, joined(fewer), time_hold, n, joined(faster), 100.0 * (imp.mean_ratio() - 1.0),
           100.0 * (imp.max_ratio - 1.0)),
       "expanded-node reduction against JPS [%]"});
  pruning_fallback_claim(sets, rep);
  csv.save();
}

// ---- the sine weight's scale k -----------------------------------------------------------

constexpr double kScaleRatioLimit = 1.01;  // the rule: the largest k whose Moving AI mean ratio stays below

// The trade-off: each curve's nodes and time (against its own k = 0) over its length ratio.
void weight_scale_figure(const experiments::WeightScaleSweep& sweep, const fs::path& out, std::string& b) {
  report::ChartPanel nodes{"mean path length / optimum", "expanded nodes / those at k = 0", {}};
  report::ChartPanel time{"mean path length / optimum", "search time / that at k = 0", {}};
  for (const experiments::WeightScaleCurve& c : sweep.curves) {
    report::ChartCurve n{c.movingai ? "Moving AI " + c.set : c.set + " map", {}, {}};
    report::ChartCurve t = n;
    const experiments::WeightScalePoint& zero = c.points.front();
    for (const experiments::WeightScalePoint& p : c.points) {
      n.points.push_back({p.ratio, zero.expanded > 0.0 ? p.expanded / zero.expanded : 1.0});
      t.points.push_back({p.ratio, zero.time_us > 0.0 ? p.time_us / zero.time_us : 1.0});
      // k written at 0, 0.5 and 1 along the all-sets curve, and at the last k on the others.
      const bool shown = c.set == "all" ? std::lround(p.k * 10.0) % 5 == 0 : p.k == c.points.back().k;
      n.labels.push_back(shown ? "k=" + fmt::format("{:g}", p.k) : "");
      t.labels.push_back(n.labels.back());
    }
    nodes.curves.push_back(std::move(n));
    time.curves.push_back(std::move(t));
  }
  report::RenderOptions o;
  o.width_px = 1100;
  o.title = "The sine weight's scale k from 0 to 1: nodes and time against path length";
  both_formats(out, "weight_scale", [&](const std::string& path) {
    report::render_chart({nodes, time}, path, o);
  });
  b += fmt::format("![{}](weight_scale.png)\n\n", o.title);
}

void weight_scale_section(const PaperArgs& a, const std::vector<MapTable>& maps,
                          const std::vector<SetTable>& sets, const fs::path& out, Report& rep) {
  fmt::print(stderr, "paper: the sine weight's scale k, 0 to 1, on the three maps\n");
  const experiments::WeightScaleSweep sweep =
      experiments::weight_scale_sweep(maps, sets, a.runs, experiments::sweep_scales());
  const experiments::WeightScaleCurve& all = sweep.curve("all");
  const double chosen = experiments::largest_scale_within(all, kScaleRatioLimit);
  std::string& b = rep.body;
  b += fmt::format(
      "## The sine weight's scale k\n\nThe improved JPS weighs its heuristic by w = 1 + k sin(min(alpha / "
      "beta, "
      "pi / 2)); the paper's equation lost its scale, and k = 1 is the literal reading (`--weight-scale`, "
      "scenario `planner: {{weight_scale}}`, Python `PlannerOptions.weight_scale`). Each k on the three maps "
      "(their one query, timed as Table 2) and on every {}th query of the Moving AI sets (means). The rule "
      "for a default: the largest k whose mean length ratio over all Moving AI queries stays below {:g}: "
      "**k = {:g}** here{}. It is the default (`plan::kRuleWeightScale`); Table 2 gives the literal "
      "reading, k = 1, beside it.\n\n",
      a.every, kScaleRatioLimit, chosen,
      chosen == plan::kRuleWeightScale
          ? ""
          : fmt::format(" (the default, chosen on an earlier run, is k = {:g})", plan::kRuleWeightScale));
  std::vector<std::vector<std::string>> rows;
  Csv csv(out / "weight_scale.csv", {"set", "k", "mean_ratio", "mean_expanded", "mean_us"});
  for (size_t i = 0; i < sweep.ks.size(); ++i) {
    std::vector<std::string> row{fmt::format("{:g}", sweep.ks[i])};
    for (const experiments::WeightScaleCurve& c : sweep.curves) {
      const experiments::WeightScalePoint& p = c.points[i];
      csv.row(
          {c.set, fmt::format("{:g}", p.k), fmt::format("{:.6f}", p.ratio), f1(p.expanded), f2(p.time_us)});
      if (!c.movingai || c.set == "all")
        row.push_back(fmt::format("{:.4f} / {:.0f} / {:.1f}", p.ratio, p.expanded, p.time_us));
    }
    rows.push_back(std::move(row));
  }
  std::vector<std::string> header{"k"};
  for (const experiments::WeightScaleCurve& c : sweep.curves) {
    if (!c.movingai || c.set == "all")
      header.push_back((c.movingai ? "Moving AI " + c.set : c.set) + ": ratio / nodes / us");
  }
  b += md_table(header, rows);
  b += "Each Moving AI set's curve is in weight_scale.csv.\n\n";
  weight_scale_figure(sweep, out, b);
  csv.save();
}

// ---- the dynamic runs ---------------------------------------------------------------------

const char* outcome_of(const sim::EpisodeResult& r) {
  return r.success ? "reached" : r.collision ? "collision" : r.no_path ? "no path" : "timeout";
}

// The dynamic runs' table beside the paper's figures (dynamic_runs.csv).
void dynamic_runs_table(const PaperArgs& a, const std::vector<DynamicRun>& runs, const fs::path& out,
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
      a.runs);
  std::vector<std::vector<std::string>> rows;
  Csv csv(out / "dynamic_runs.csv",
          {"scenario", "dwa", "success", "collision", "steps", "points", "plan_length_m", "driven_m",
           "time_s", "cycle_us", "run_ms", "per_point_ms", "sim_per_point_s", "min_clearance_m", "replans"});
  for (const DynamicRun& d : runs) {
    const sim::EpisodeResult& r = d.result;
    const double points = double(d.reference_points);
    const double per_point = points > 0 ? d.run_ms / points : 0.0,
                 sim_per_point = points > 0 ? r.time_s / points : 0.0;
    rows.push_back({d.scenario, d.dwa, outcome_of(r), std::to_string(r.steps),
                    std::to_string(d.reference_points), f1(d.reference_length), f1(r.path_length),
                    f1(r.time_s), f1(d.cycle_us), f1(d.run_ms), fmt::format("{:.3f} ms", per_point),
                    fmt::format("{:.2f} s", sim_per_point), f3(r.min_clearance), std::to_string(r.replans)});
    csv.row({d.scenario, d.dwa, r.success ? "1" : "0", r.collision ? "1" : "0", std::to_string(r.steps),
             std::to_string(d.reference_points), f3(d.reference_length), f3(r.path_length), f2(r.time_s),
             f2(d.cycle_us), f3(d.run_ms), fmt::format("{:.5f}", per_point),
             fmt::format("{:.4f}", sim_per_point), f3(r.min_clearance), std::to_string(r.replans)});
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
void figures_8_9(const std::vector<DynamicRun>& runs, const fs::path& out, std::string& b) {
  const std::map<std::string, int> figure_of{{"standard_dynamic", 8}, {"complex_dynamic", 9}};
  for (const DynamicRun& d : runs) {
    const std::string stem = fmt::format("{}_{}", d.scenario, d.dwa);
    report::write_replay(d.trace_json, (out / ("replay_" + stem + ".html")).string());
    if (d.dwa != "improved") continue;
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
void figure_10(const std::vector<DynamicRun>& runs, const fs::path& out, std::string& b) {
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
  for (const DynamicRun& d : runs) {
    if (d.dwa != "improved") continue;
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

// The claims of section 5.2 on the dynamic runs, case by case.
void dynamic_claims(const std::vector<DynamicRun>& runs, Report& rep) {
  const DynamicRun* standard = nullptr;
  for (const DynamicRun& d : runs) {
    if (d.dwa == "improved" && d.scenario == "standard_dynamic") standard = &d;
  }
  int reached = 0, collisions = 0, improved_runs = 0;
  std::vector<std::string> classic_outcomes;
  std::vector<report::ClaimCase> safe_cases, better_cases;
  for (size_t i = 0; i + 1 < runs.size(); ++i) {
    if (runs[i].dwa != "improved") continue;
    const sim::EpisodeResult& r = runs[i].result;
    ++improved_runs;
    reached += r.success;
    collisions += r.collision;
    safe_cases.push_back({runs[i].scenario, r.min_clearance, NAN, r.success && !r.collision});
    const sim::EpisodeResult& classic = runs[i + 1].result;  // the same scenario with the classic DWA
    better_cases.push_back({runs[i].scenario, r.min_clearance - classic.min_clearance, NAN,
                            (r.success && !classic.success) ||
                                (r.success == classic.success && r.min_clearance >= classic.min_clearance)});
    classic_outcomes.push_back(fmt::format("{} {}", runs[i + 1].scenario, outcome_of(classic)));
  }
  rep.claims.push_back(
      {"The hybrid navigator reaches the goal among unknown and moving obstacles without collision.", "",
       "reached without a collision", safe_cases,
       fmt::format("{} of {} dynamic scenarios reached, {} collisions.", reached, improved_runs, collisions),
       "least clearance [m]"});
  if (standard != nullptr) {
    bool slowed = false, steered = false;
    double least_v = NAN, peak_omega = NAN;
    std::vector<std::string> seen;
    for (const report::Encounter& e : standard->encounters) {
      if (e.mover == 0 && e.slowed) slowed = true;
      if (e.mover == 1 && e.steered) steered = true;
      if (e.mover == 0) least_v = std::isnan(least_v) ? e.v_min : std::min(least_v, e.v_min);
      if (e.mover == 1)
        peak_omega = std::isnan(peak_omega) ? e.omega_peak : std::max(peak_omega, e.omega_peak);
      if (e.mover <= 1) {
        seen.push_back(
            fmt::format("mover {} at t = {:.0f}-{:.0f} s: v {:.2f} -> {:.2f} m/s ({:.2f} without movers "
                        "there), peak omega {:.2f} rad/s (differing from the run without movers by {:.2f})",
                        e.mover + 1, e.t_begin, e.t_end, e.v_before, e.v_min, e.v_alone, e.omega_peak,
                        e.omega_difference));
      }
    }
    rep.claims.push_back(
        {"The robot slows for the horizontal mover and steers round the vertical one (Figure 10).",
         "",
         "on standard_dynamic, near mover 1 below 80% of the speed the run without movers had there; near "
         "mover 2 omega differing from that run's by more than 0.05 rad/s",
         {{"slows for mover 1", least_v, NAN, slowed}, {"steers round mover 2", peak_omega, NAN, steered}},
         seen.empty() ? std::string("no encounter with movers 1 and 2.") : joined(seen) + ".",
         "least speed near mover 1 [m/s]; peak |omega| near mover 2 [rad/s]"});
  }
  rep.claims.push_back(
      {"The improved DWA is safer than the classic one on the paper's maps",
       "(the scenarios as published: one setting each).",
       "reached where the classic is not, or as often with at least its clearance", better_cases,
       fmt::format(
           "the classic: {}. Both head for the sub-goal (Algorithm 1); the random phases below are the fair "
           "test.",
           joined(classic_outcomes)),
       "least clearance, improved less classic [m]"});
  if (standard != nullptr) {
    rep.claims.push_back(
        {"Real-time use",
         "(the paper: 2.19 s and 3.07 s per step in MATLAB).",
         "",
         {},
         fmt::format(
             "our navigator takes {:.0f} us per 0.1 s control cycle on the standard map ({:.3f} ms per "
             "trajectory point), in C++ on this machine.",
             standard->cycle_us,
             standard->reference_points > 0 ? standard->run_ms / double(standard->reference_points) : 0.0),
         "control cycle [us]"});
  }
}

void dynamic_section(const PaperArgs& a, const fs::path& out, Report& rep) {
  std::vector<DynamicRun> runs;
  for (const char* name : {"simple_dynamic", "standard_dynamic", "complex_dynamic"}) {
    for (const bool improved : {true, false}) {
      // The classic evaluation once: it is there for its outcome, and it runs to the time limit.
      const int n = improved ? a.runs : 1;
      fmt::print(stderr, "paper: {} with the {} DWA ({} runs)\n", name, improved ? "improved" : "classic", n);
      runs.push_back(experiments::dynamic_run(a.experiments, name, improved, n));
    }
  }
  dynamic_runs_table(a, runs, out, rep.body);
  figures_8_9(runs, out, rep.body);
  figure_10(runs, out, rep.body);
  dynamic_claims(runs, rep);
}

// ---- the paper's dynamic scenarios with random mover phases ------------------------------

std::string rate_cell(const nlohmann::json& j, const std::string& key) {
  return fmt::format("{:.1f}% [{:.1f}, {:.1f}]", 100 * j[key + "_rate"].get<double>(),
                     100 * j[key + "_ci"][0].get<double>(), 100 * j[key + "_ci"][1].get<double>());
}

void phases_section(const PaperArgs& a, const fs::path& out, Report& rep) {
  PhasesArgs p;
  p.experiments = a.experiments;
  p.phases = a.phases;
  p.jobs = a.jobs;
  p.ablation = true;
  fmt::print(stderr, "paper: the dynamic scenarios with {} random mover phases, every evaluation\n",
             a.phases);
  const std::vector<nlohmann::json> rows = phases_suite(p);
  Csv csv(out / "phases.csv", {"scenario", "dwa", "phases", "success_rate", "success_lo", "success_hi",
                               "collision_rate", "collisions_moving", "collisions_hit", "timeout_rate",
                               "cycle_mean_us", "cycle_p99_us", "cycle_max_us", "paired"});
  std::vector<std::vector<std::string>> table;
  int reached = 0, runs = 0, collisions = 0, moving = 0;
  std::vector<std::string> paired;
  for (const nlohmann::json& j : rows) {
    const std::string dwa = j["dwa"].get<std::string>(), scenario = j["scenario"].get<std::string>();
    const std::string pair = j.value("paired", std::string());
    csv.row({scenario, dwa, std::to_string(j["phases"].get<int>()),
             fmt::format("{:.4f}", j["success_rate"].get<double>()),
             fmt::format("{:.4f}", j["success_ci"][0].get<double>()),
             fmt::format("{:.4f}", j["success_ci"][1].get<double>()),
             fmt::format("{:.4f}", j["collision_rate"].get<double>()),
             std::to_string(j["collisions_moving"].get<int>()),
             std::to_string(j["collisions_hit"].get<int>()),
             fmt::format("{:.4f}", j["timeout_rate"].get<double>()),
             fmt::format("{:.0f}", j["cycle_mean_us"].get<double>()),
             fmt::format("{:.0f}", j["cycle_p99_us"].get<double>()),
             fmt::format("{:.0f}", j["cycle_max_us"].get<double>()), pair});
    table.push_back(
        {scenario, dwa, rate_cell(j, "success"), rate_cell(j, "collision"),
         fmt::format("{} / {}", j["collisions_moving"].get<int>(), j["collisions_hit"].get<int>()),
         fmt::format("{:.0f} / {:.0f}", j["cycle_mean_us"].get<double>(), j["cycle_p99_us"].get<double>()),
         pair});
    if (dwa == "improved") {
      const int n = j["worlds"].get<int>();
      reached += int(std::lround(j["success_rate"].get<double>() * n));
      collisions += int(std::lround(j["collision_rate"].get<double>() * n));
      moving += j["collisions_moving"].get<int>();
      runs += n;
      paired.push_back(fmt::format("{}: {}", scenario, pair));
    }
  }
  std::string& b = rep.body;
  b += fmt::format("## The dynamic scenarios with {} random mover phases\n\n", a.phases);
  b += fmt::format(
      "Each scenario of the dynamic runs with its movers started at points of their tracks drawn at random "
      "(`gridnav bench phases --phases {}`, seed 1; draw k is the same for every evaluation), classic and "
      "improved evaluation and the ablations: `classic-goal` aims the classic evaluation at the final goal; "
      "`improved-no-X` is the improved one without X (the paper's sub-goal heading, safety penalty, "
      "normalization, dynamic velocity weight lambda; our safe stop, time-to-collision critic, evasion, "
      "the evasion's manoeuvres, its order out of an oncoming mover's course (off-course), braking for "
      "movers where they are, the contingency against a mover's "
      "unseen turn); "
      "`improved-lane-gate` switches our lane gate on (off by default). Rates with Wilson 95% intervals; "
      "collisions split into the robot driving into the mover / "
      "the robot standing or moving away when hit; control cycle mean / p99 in us; the paired comparison "
      "with the classic evaluation on the same draws (McNemar's exact test). The new mechanisms' parameters "
      "were chosen while looking at other draws (50 per scenario from another seed, during development), "
      "not at these.\n\n",
      a.phases);
  b += md_table(
      {"scenario", "DWA", "reached", "collisions", "driving / hit", "cycle [us]", "against classic"}, table);
  const double share = runs > 0 ? 100.0 * reached / runs : 0.0;
  const report::Rate reached_rate = report::wilson(reached, runs);
  rep.claims.push_back(
      {"The hybrid navigator is safe among moving obstacles",
       fmt::format("(tested here with {} random mover phases per dynamic scenario).", a.phases),
       "the target: >= 98% of the runs reached, no collision",
       {{"reached >= 98%", share, NAN, runs > 0 && reached >= int(std::ceil(0.98 * runs))},
        {"no collision", double(collisions), NAN, collisions == 0}},
       fmt::format("the improved navigator reaches the goal in {} of {} runs ({}) with {} collisions ({} of "
                   "them driving into the mover); against the classic evaluation on the same draws: {}.",
                   reached, runs, reached_rate.text(), collisions, moving, joined(paired)),
       "runs reached [%]; collisions"});
  csv.save();
}

// ---- the suites ---------------------------------------------------------------------------

// The suites' rows of the report table, and each evaluation's success rate by "suite:evaluation".
struct SuiteRows {
  std::vector<std::vector<std::string>> rows;
  std::map<std::string, report::Rate> success;  // "barn:improved", ...: the success rate and its interval
};

// A summary's success rate with its Wilson interval, as the suites' JSON rows give it.
report::Rate success_of(const nlohmann::json& j) {
  report::Rate r;
  r.value = j["success_rate"].get<double>();
  r.lo = j["success_ci"][0].get<double>();
  r.hi = j["success_ci"][1].get<double>();
  return r;
}

// BARN, MRPB and the dynamic worlds (seed 1, and seed 2 held out) as `gridnav bench` runs them.
SuiteRows run_suites(const PaperArgs& a) {
  fmt::print(stderr, "paper: BARN, 300 worlds, both evaluations\n");
  BarnArgs barn;
  barn.data = (fs::path(a.data) / "barn").string();
  barn.jobs = a.jobs;
  barn.ablation = a.ablation;
  const std::vector<nlohmann::json> barn_rows = barn_suite(barn);
  fmt::print(stderr, "paper: MRPB, every case, both evaluations\n");
  MrpbArgs mrpb;
  mrpb.data = (fs::path(a.data) / "mrpb").string();
  mrpb.jobs = a.jobs;
  mrpb.ablation = a.ablation;
  const std::vector<MrpbRun> mrpb_runs = mrpb_suite(mrpb);
  fmt::print(stderr, "paper: randomized dynamic worlds, {} a level\n", a.worlds);
  DynamicArgs dyn;
  dyn.count = a.worlds;
  dyn.jobs = a.jobs;
  dyn.ablation = true;
  std::vector<nlohmann::json> dyn_rows = dynamic_suite(dyn);
  // The dynamic suite's settings were chosen on seed 1's worlds: other worlds, held out.
  fmt::print(stderr, "paper: randomized dynamic worlds, held out (seed 2)\n");
  DynamicArgs held = dyn;
  held.ablation = false;
  held.seed = 2;
  for (nlohmann::json& j : dynamic_suite(held)) {
    j["level"] = j["level"].get<std::string>() + ", held-out seed 2";
    dyn_rows.push_back(std::move(j));
  }

  SuiteRows out;
  std::vector<std::vector<std::string>>& rows = out.rows;
  std::map<std::string, report::Rate>& success = out.success;
  auto split = [](const nlohmann::json& j, const char* tuning, const char* held) {
    return fmt::format("{}: {:.1f}% of {}; {}: {:.1f}% of {}", tuning,
                       100 * j["tuning"]["success_rate"].get<double>(), j["tuning"]["worlds"].get<int>(),
                       held, 100 * j["held_out"]["success_rate"].get<double>(),
                       j["held_out"]["worlds"].get<int>());
  };
  for (const nlohmann::json& j : barn_rows) {
    const std::string dwa = j["dwa"].get<std::string>();
    success["barn:" + dwa] = success_of(j);
    rows.push_back({"BARN (300 worlds, unknown field)", dwa, std::to_string(j["worlds"].get<int>()),
                    rate_cell(j, "success"), rate_cell(j, "collision"),
                    fmt::format("score {:.3f}; tuning (even) / held-out (odd worlds): {}",
                                j["score"].get<double>(), split(j, "even", "odd"))});
  }
  for (const MrpbRun& r : mrpb_runs) {
    const nlohmann::json& j = r.summary;
    success["mrpb:" + r.dwa] = success_of(j);
    rows.push_back(
        {"MRPB (full and partially unknown maps)", r.dwa, std::to_string(r.cases.size()),
         rate_cell(j, "success"), rate_cell(j, "collision"),
         fmt::format("{} reached; {}", r.success, split(j, "tuning (test 1)", "held-out (tests 2, 3)"))});
  }
  for (const nlohmann::json& j : dyn_rows) {
    const std::string dwa = j["dwa"].get<std::string>(), level = j["level"].get<std::string>();
    success[fmt::format("dynamic-{}:{}", level, dwa)] = success_of(j);
    rows.push_back({fmt::format("dynamic, {} ({} movers)", level, j["movers"].get<int>()), dwa,
                    std::to_string(j["worlds"].get<int>()), rate_cell(j, "success"),
                    rate_cell(j, "collision"),
                    fmt::format("{} driving into it / {} hit; cycle {:.0f} / {:.0f} us; {}",
                                j["collisions_moving"].get<int>(), j["collisions_hit"].get<int>(),
                                j["cycle_mean_us"].get<double>(), j["cycle_p99_us"].get<double>(),
                                j.value("paired", std::string("")))});
  }
  return out;
}

// The claim that the improved DWA adapts better, suite by suite.
// Evidence is a difference whose interval excludes zero: an equal rate (BARN's 100% both) holds
// "as good" but is no evidence of "better".
void suites_claim(const std::map<std::string, report::Rate>& success, Report& rep) {
  std::vector<std::string> detail;
  std::vector<report::ClaimCase> cases;
  for (const std::string suite : {"barn", "mrpb", "dynamic-easy", "dynamic-medium", "dynamic-hard"}) {
    const report::Rate& imp = success.at(suite + ":improved");
    const report::Rate& cls = success.at(suite + ":classic");
    const report::MeanInterval d = report::rate_difference(imp, cls);
    cases.push_back({suite, d.mean, NAN, imp.value >= cls.value, d.lo, d.hi});
    detail.push_back(fmt::format("{} {:.0f}% vs {:.0f}% ({:+.1f} points [{:.1f}, {:.1f}])", suite,
                                 100.0 * imp.value, 100.0 * cls.value, d.mean, d.lo, d.hi));
  }
  rep.claims.push_back(
      {"The improved DWA adapts better than the classic one",
       "(tested here beyond the paper, on external suites).",
       "as good a success rate as the classic or better", cases,
       "improved vs classic success (the difference with Newcombe's 95% interval, conservative on the "
       "same worlds) " +
           joined(detail) + ".",
       "success rate, improved less classic [points]"});
}

void suites_section(const PaperArgs& a, const fs::path& out, Report& rep) {
  std::string& b = rep.body;
  b += "## The suites: classic against improved DWA in the navigator\n\n";
  const SuiteRows suites = run_suites(a);
  const std::vector<std::vector<std::string>>& rows = suites.rows;
  Csv csv(out / "suites.csv", {"suite", "dwa", "cases", "success_rate", "collision_rate", "detail"});
  for (const auto& r : rows) csv.row(r);
  b += "The navigator settings of `gridnav bench barn`, `bench mrpb` and `bench dynamic` (README), every "
       "evaluation heading for the sub-goal (Algorithm 1); `classic-goal` and `improved-no-X` are the "
       "ablations. Rates with Wilson 95% intervals. BARN's and MRPB's parameters were chosen on their tuning "
       "split (the even BARN worlds, MRPB's test 1): the held-out split is the honest figure. The dynamic "
       "worlds' paired comparison is against the classic evaluation on the same worlds (McNemar).\n\n";
  b += md_table({"suite", "DWA", "cases", "success", "collision", ""}, rows);
  suites_claim(suites.success, rep);
  csv.save();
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

int run_paper(const PaperArgs& a) {
  if (a.runs < 1 || a.runs > 1000) throw std::invalid_argument("--runs must be 1..1000");
  if (a.phases < 1 || a.phases > 100000) throw std::invalid_argument("--phases must be 1..100000");
  if (a.worlds < 1 || a.worlds > 100000) throw std::invalid_argument("--worlds must be 1..100000");
  if (a.every < 1) throw std::invalid_argument("--every must be >= 1");
  if (!fs::is_directory(fs::path(a.experiments) / "scenarios")) {
    throw std::invalid_argument(
        a.experiments + ": no scenarios/ in it (run from the repository root, or pass --experiments DIR)");
  }
  const auto t0 = std::chrono::steady_clock::now();
  refuse_foreign_directory(a.out);
  // Written into a staging directory and swapped in at the end: a failed or interrupted run
  // leaves the last report whole, never half of each.
  AtomicDirectory staged(a.out);
  const fs::path out(staged.staging());
  Report rep;
  const std::vector<MapTable> maps = paper_maps_section(a, out, rep);
  const std::vector<SetTable> sets = movingai_sets(a);
  movingai_section(a, sets, out, rep);
  weight_scale_section(a, maps, sets, out, rep);
  dynamic_section(a, out, rep);
  phases_section(a, out, rep);
  if (a.suites) suites_section(a, out, rep);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ostringstream md;
  md << "# The paper reproduced: hybrid improved JPS and DWA\n\n"
     << "*Path Planning for Mobile Robots Based on a Hybrid-Improved JPS and DWA Algorithm* (Electronics "
        "2025, 14(16), 3221), reproduced by `gridnav paper`"
     << fmt::format(" (--runs {}, Moving AI every {}th query{}) in {:.0f} s on {} threads. ", a.runs, a.every,
                    a.suites ? "" : ", suites skipped", wall, thread_count(a.jobs))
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
  write_file_atomic((out / "claims.csv").string(), report::claims_csv(rep.claims));
  write_file_atomic((out / "report.md").string(), md.str());
  staged.publish();
  fmt::print("report: {} ({:.0f} s)\n", (fs::path(a.out) / "report.md").string(), wall);
  return kExitOk;
}

}  // namespace

void add_paper_command(CLI::App& root, Action& run) {
  auto args = std::make_shared<PaperArgs>();
  CLI::App* sub = root.add_subcommand(
      "paper", "Reproduce the paper: Table 2, Figures 5-10, the dynamic runs, the suites -> DIR/report.md");
  sub->add_option(
         "--out", args->out,
         "Directory for report.md, the CSV tables, pictures and replay pages (replaced whole at the end of a "
         "run; a failed or interrupted run leaves the last one)")
      ->capture_default_str();
  sub->add_option("--runs", args->runs,
                  "Runs to average each search time and each dynamic run's compute time over")
      ->capture_default_str();
  sub->add_option("--experiments", args->experiments, "The directory of maps/ and scenarios/")
      ->capture_default_str();
  sub->add_option("--data", args->data, "The directory of movingai/, barn/ and mrpb/")->capture_default_str();
  sub->add_option("--every", args->every, "Run every Nth Moving AI query")->capture_default_str();
  sub->add_flag(
      "--no-suites", [args](int64_t) { args->suites = false; },
      "Leave out the BARN, MRPB and randomized dynamic suites (about a minute)");
  sub->add_option("--jobs", args->jobs, "Threads for the suites (0: all cores)")->capture_default_str();
  sub->add_option("--phases", args->phases, "Random mover phases per dynamic scenario")
      ->capture_default_str();
  sub->add_option("--worlds", args->worlds, "Randomized dynamic worlds per level (bench dynamic --count)")
      ->capture_default_str();
  sub->add_flag("--ablation", args->ablation,
                "Run the ablations on BARN and MRPB too (the dynamic ones always)");
  sub->callback([args, &run] { run = [args] { return run_paper(*args); }; });
}

}  // namespace gridnav::app
