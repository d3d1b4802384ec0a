// Table 2 on the Moving AI sets and the sine weight's scale k (paper/sections.hpp:
// movingai_section, weight_scale_section).
#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "format.hpp"
#include "gridnav/paper/sections.hpp"
#include "gridnav/plan/planner.hpp"
#include "gridnav/report/render.hpp"

namespace gridnav::paper {
namespace {

using namespace detail;
using experiments::SetTable;
using experiments::Tally;
namespace fs = std::filesystem;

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

// The ablation's variants on all sets against JPS.
void ablation_on_all_sets(const SetTable& all, std::string& b) {
  std::vector<std::vector<std::string>> rows;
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
}

// The claim on larger maps: fewer nodes and less time than JPS on each set.
void larger_maps_claim(const std::vector<SetTable>& sets, Report& rep) {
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
  const Tally& imp = sets.back().tally("jps-improved");
  rep.claims.push_back(
      {"On larger maps the improved JPS keeps its advantage", "(the paper tests only its three maps).",
       "fewer nodes and less time than JPS on the Moving AI set", cases,
       fmt::format(
           "fewer nodes on {} of {} sets ({}), less time on {} of {} ({}); its paths are {:.2f}% longer "
           "than optimal on average, {:.1f}% at worst (the weighted heuristic is inadmissible).",
           nodes_hold, n, joined(fewer), time_hold, n, joined(faster), 100.0 * (imp.mean_ratio() - 1.0),
           100.0 * (imp.max_ratio - 1.0)),
       "expanded-node reduction against JPS [%]"});
}

}  // namespace

void movingai_section(const std::vector<SetTable>& sets, int64_t every, const std::string& dir,
                      const std::string& out_dir, Report& rep) {
  const fs::path out(out_dir);
  std::string& b = rep.body;
  b += fmt::format(
      "## Table 2 on the Moving AI sets\n\nEvery {}th query of every `.scen` file under `{}` (maps of 512 x "
      "512 cells and more, where search times mean something), each query once; lengths against the files' "
      "optimal lengths. Means over the queries.\n\n",
      every, dir);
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
  ablation_on_all_sets(sets.back(), b);
  larger_maps_claim(sets, rep);
  pruning_fallback_claim(sets, rep);
  csv.save();
}

namespace {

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

}  // namespace

void weight_scale_section(const experiments::WeightScaleSweep& sweep, int64_t every,
                          const std::string& out_dir, Report& rep) {
  const fs::path out(out_dir);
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
      every, kScaleRatioLimit, chosen,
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

}  // namespace gridnav::paper
