#pragma once
// The sections of the paper's report (paper/paper.hpp), each composed from typed measurements:
// its Markdown into Report::body, its claims into Report::claims, its CSV tables and pictures
// into the directory `out`. write_paper measures and calls them in order; tests call them on
// measurements of their own.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "gridnav/experiments/barn.hpp"
#include "gridnav/experiments/dynamic.hpp"
#include "gridnav/experiments/mrpb.hpp"
#include "gridnav/experiments/paper.hpp"
#include "gridnav/experiments/phases.hpp"
#include "gridnav/experiments/weight_scale.hpp"
#include "gridnav/report/claims.hpp"
#include "gridnav/report/stats.hpp"

namespace gridnav::paper {

/// The report under way: the claims (first in report.md) and the sections after them.
struct Report {
  std::vector<report::Claim> claims;
  std::string body;
};

/// The paper's Table 2 figures for original and improved JPS on its maps (section 5.1).
struct PaperMap {
  const char* name;
  double jps_s, improved_s;
  int jps_nodes, improved_nodes;
};
inline constexpr PaperMap kPaperMaps[] = {
    {"simple", 0.42, 0.26, 12, 8}, {"standard", 0.84, 0.53, 78, 19}, {"complex", 0.88, 0.57, 57, 15}};

/// Table 2 on the paper's three maps (`tables` in kPaperMaps' order, each timed over `runs`
/// runs): the tables (table2.csv), the reductions beside the paper's (table2_reductions.csv),
/// section 5.1's claims, the B-spline on every planner's path, the Euclidean baseline, the
/// ablation and Figures 5-7. Throws std::invalid_argument unless there is one table per map.
void maps_section(const std::vector<experiments::MapTable>& tables, int runs, const std::string& out,
                  Report& rep);

/// Table 2 on the Moving AI sets (movingai_tables' of `movingai`, every `every`-th query; the
/// last set is "all"): movingai.csv, the ablation, and the claims on larger maps and on the
/// pruning's fallback.
void movingai_section(const std::vector<experiments::SetTable>& sets, int64_t every,
                      const std::string& movingai, const std::string& out, Report& rep);

/// The rule a default k is chosen by: the largest k whose Moving AI mean length ratio stays below.
inline constexpr double kScaleRatioLimit = 1.01;

/// The sine weight's scale k swept (weight_scale.csv and its picture), and the k the rule picks.
void weight_scale_section(const experiments::WeightScaleSweep& sweep, int64_t every, const std::string& out,
                          Report& rep);

/// One dynamic scenario driven with both evaluations.
struct DynamicPair {
  experiments::DynamicRun improved, classic;
};

/// The dynamic runs (dynamic_runs.csv), Figures 8-10 (encounters.csv), every run's replay page,
/// and section 5.2's claims; the improved runs were timed over `runs` runs.
void dynamic_section(const std::vector<DynamicPair>& pairs, int runs, const std::string& out, Report& rep);
/// Section 5.2's claims alone: reached without collision, slowing and steering for the movers of
/// standard_dynamic (Figure 10), safer than the classic, real-time use.
std::vector<report::Claim> dynamic_claims(const std::vector<DynamicPair>& pairs);

/// The dynamic scenarios with `phases` random mover phases, every evaluation (phases.csv), and
/// the safety claim judged on the improved evaluation's draws.
void phases_section(const std::vector<experiments::PhasesResult>& results, int phases, const std::string& out,
                    Report& rep);
/// The safety claim alone: >= 98% of the improved evaluation's draws reached, none colliding.
report::Claim phases_claim(const std::vector<experiments::PhasesResult>& results, int phases);

/// What the suites measured: BARN, MRPB, the dynamic worlds (tuning seed) and the dynamic
/// worlds held out (another seed).
struct SuiteResults {
  std::vector<experiments::BarnResult> barn;
  std::vector<experiments::MrpbResult> mrpb;
  std::vector<experiments::DynamicLevelResult> dynamic;
  std::vector<experiments::DynamicLevelResult> held_out;
  uint64_t held_out_seed = 2;
};

/// The suites' table (suites.csv) and the claim that the improved DWA adapts better.
void suites_section(const SuiteResults& suites, const std::string& out, Report& rep);
/// The claim alone, from each evaluation's success rate keyed "SUITE:EVALUATION" (barn, mrpb,
/// dynamic-easy, dynamic-medium, dynamic-hard; classic and improved). Throws std::out_of_range
/// when one is missing.
report::Claim suites_claim(const std::map<std::string, report::Rate>& success);

}  // namespace gridnav::paper
