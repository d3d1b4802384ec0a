// Table 2 on the paper's three maps (paper/sections.hpp: maps_section).
#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "format.hpp"
#include "gridnav/paper/sections.hpp"
#include "gridnav/report/render.hpp"

namespace gridnav::paper {
namespace {

using namespace detail;
using experiments::MapTable;
using experiments::PlannerRun;
namespace fs = std::filesystem;

// ---- Table 2 on the paper's maps ---------------------------------------------------------

// Table 2 on each map: every planner's length, expanded nodes and times (table2.csv).
void table2_tables(int runs, const std::vector<MapTable>& tables, const fs::path& out, Report& rep) {
  std::string& b = rep.body;
  b += "## Table 2: the paper's three maps\n\n";
  b += fmt::format(
      "Each planner on the map of the static scenario (`experiments/scenarios/<map>_static.yaml`; one cell = "
      "1 m, a point robot on the grid: no inflation), from the scenario's start cell to its goal cell. Time: "
      "the mean of {} runs, each run the mean of enough searches for 2 ms (one search on a 50 x 50 map takes "
      "microseconds); the paper's times are MATLAB seconds on an i5-10210U, so compare ratios, not values. "
      "Expanded: nodes popped from the open list (for the JPS family, jump points). Length against the "
      "optimum of Dijkstra's search.\n\n",
      runs);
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

}  // namespace

void maps_section(const std::vector<MapTable>& tables, int runs, const std::string& out, Report& rep) {
  if (tables.size() != std::size(kPaperMaps)) {
    throw std::invalid_argument("maps_section: one table for each of the paper's " +
                                std::to_string(std::size(kPaperMaps)) + " maps");
  }
  const fs::path dir(out);
  table2_tables(runs, tables, dir, rep);
  reductions_table(tables, dir, rep.body);
  table2_claims(tables, rep);
  spline_section(tables, rep);
  euclidean_baseline(tables, rep);
  ablation_table(tables, rep);  // the body's next table, and the claim after section 5.1's
  figures_5_to_7(tables, dir, rep.body);
}

}  // namespace gridnav::paper
