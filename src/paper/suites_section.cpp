// The random mover phases and the suites (paper/sections.hpp: phases_section, suites_section).
#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "format.hpp"
#include "gridnav/paper/sections.hpp"

namespace gridnav::paper {

using namespace detail;
namespace fs = std::filesystem;

namespace {

// "improved better on 12, classic on 3 (McNemar p = 0.035)", or empty for the first evaluation.
template <class Result>
std::string paired_text(const Result& r) {
  return r.paired ? r.paired->text(r.paired_with, r.evaluation) : std::string();
}

}  // namespace

// ---- the paper's dynamic scenarios with random mover phases ------------------------------

report::Claim phases_claim(const std::vector<experiments::PhasesResult>& results, int phases) {
  int reached = 0, runs = 0, collisions = 0, moving = 0;
  std::vector<std::string> paired;
  for (const experiments::PhasesResult& r : results) {
    if (r.evaluation != "improved") continue;
    reached += r.summary.success.k;
    collisions += r.summary.collision.k;
    moving += r.summary.collisions_moving;
    runs += r.summary.success.n;
    paired.push_back(fmt::format("{}: {}", r.scenario, paired_text(r)));
  }
  const double share = runs > 0 ? 100.0 * reached / runs : 0.0;
  const report::Rate reached_rate = report::wilson(reached, runs);
  return {
      "The hybrid navigator is safe among moving obstacles",
      fmt::format("(tested here with {} random mover phases per dynamic scenario).", phases),
      "the target: >= 98% of the runs reached, no collision",
      {{"reached >= 98%", share, NAN, runs > 0 && reached >= int(std::ceil(0.98 * runs))},
       {"no collision", double(collisions), NAN, collisions == 0}},
      fmt::format("the improved navigator reaches the goal in {} of {} runs ({}) with {} collisions ({} of "
                  "them driving into the mover); against the classic evaluation on the same draws: {}.",
                  reached, runs, reached_rate.text(), collisions, moving, joined(paired)),
      "runs reached [%]; collisions"};
}

void phases_section(const std::vector<experiments::PhasesResult>& results, int phases, const std::string& out,
                    Report& rep) {
  Csv csv((fs::path(out) / "phases.csv").string(),
          {"scenario", "dwa", "phases", "success_rate", "success_lo", "success_hi", "collision_rate",
           "collisions_moving", "collisions_hit", "timeout_rate", "cycle_mean_us", "cycle_p99_us",
           "cycle_max_us", "paired"});
  std::vector<std::vector<std::string>> table;
  for (const experiments::PhasesResult& r : results) {
    const report::OutcomeSummary& s = r.summary;
    const std::string pair = paired_text(r);
    csv.row({r.scenario, r.evaluation, std::to_string(r.phases), fmt::format("{:.4f}", s.success.value),
             fmt::format("{:.4f}", s.success.lo), fmt::format("{:.4f}", s.success.hi),
             fmt::format("{:.4f}", s.collision.value), std::to_string(s.collisions_moving),
             std::to_string(s.collisions_hit), fmt::format("{:.4f}", s.timeout.value),
             fmt::format("{:.0f}", s.cycle.mean), fmt::format("{:.0f}", s.cycle.p99),
             fmt::format("{:.0f}", s.cycle.max), pair});
    table.push_back({r.scenario, r.evaluation, s.success.text(), s.collision.text(),
                     fmt::format("{} / {}", s.collisions_moving, s.collisions_hit),
                     fmt::format("{:.0f} / {:.0f}", s.cycle.mean, s.cycle.p99), pair});
  }
  std::string& b = rep.body;
  b += fmt::format("## The dynamic scenarios with {} random mover phases\n\n", phases);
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
      phases);
  b += md_table(
      {"scenario", "DWA", "reached", "collisions", "driving / hit", "cycle [us]", "against classic"}, table);
  rep.claims.push_back(phases_claim(results, phases));
  csv.save();
}

// ---- the suites ---------------------------------------------------------------------------

namespace {

// "TUNING: 100.0% of 150; HELD: 100.0% of 150".
std::string split_text(const report::OutcomeSummary& tuning, const char* tuning_name,
                       const report::OutcomeSummary& held, const char* held_name) {
  return fmt::format("{}: {:.1f}% of {}; {}: {:.1f}% of {}", tuning_name, 100 * tuning.success.value,
                     tuning.success.n, held_name, 100 * held.success.value, held.success.n);
}

// The dynamic worlds' rows (the held-out seed's named so).
void dynamic_rows(const std::vector<experiments::DynamicLevelResult>& results, const std::string& suffix,
                  std::vector<std::vector<std::string>>& rows, std::map<std::string, report::Rate>& success) {
  for (const experiments::DynamicLevelResult& r : results) {
    const report::OutcomeSummary& s = r.summary;
    const std::string level = r.level.name + suffix;
    success[fmt::format("dynamic-{}:{}", level, r.evaluation)] = s.success;
    rows.push_back(
        {fmt::format("dynamic, {} ({} movers)", level, r.level.movers), r.evaluation,
         std::to_string(s.success.n), s.success.text(), s.collision.text(),
         fmt::format("{} driving into it / {} hit; cycle {:.0f} / {:.0f} us; {}", s.collisions_moving,
                     s.collisions_hit, s.cycle.mean, s.cycle.p99, paired_text(r))});
  }
}

}  // namespace

// Evidence is a difference whose interval excludes zero: an equal rate (BARN's 100% both) holds
// "as good" but is no evidence of "better".
report::Claim suites_claim(const std::map<std::string, report::Rate>& success) {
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
  return {"The improved DWA adapts better than the classic one",
          "(tested here beyond the paper, on external suites).",
          "as good a success rate as the classic or better",
          cases,
          "improved vs classic success (the difference with Newcombe's 95% interval, conservative on the "
          "same worlds) " +
              joined(detail) + ".",
          "success rate, improved less classic [points]"};
}

void suites_section(const SuiteResults& suites, const std::string& out, Report& rep) {
  std::vector<std::vector<std::string>> rows;
  std::map<std::string, report::Rate> success;  // "barn:improved", ...
  for (const experiments::BarnResult& r : suites.barn) {
    success["barn:" + r.evaluation] = r.summary.success;
    rows.push_back({"BARN (300 worlds, unknown field)", r.evaluation, std::to_string(r.summary.success.n),
                    r.summary.success.text(), r.summary.collision.text(),
                    fmt::format("score {:.3f}; tuning (even) / held-out (odd worlds): {}", r.score,
                                split_text(r.tuning, "even", r.held_out, "odd"))});
  }
  for (const experiments::MrpbResult& r : suites.mrpb) {
    success["mrpb:" + r.evaluation] = r.summary.success;
    rows.push_back(
        {"MRPB (full and partially unknown maps)", r.evaluation, std::to_string(r.results.size()),
         r.summary.success.text(), r.summary.collision.text(),
         fmt::format("{} reached; {}", r.success,
                     split_text(r.tuning, "tuning (test 1)", r.held_out, "held-out (tests 2, 3)"))});
  }
  dynamic_rows(suites.dynamic, "", rows, success);
  dynamic_rows(suites.held_out, fmt::format(", held-out seed {}", suites.held_out_seed), rows, success);
  std::string& b = rep.body;
  b += "## The suites: classic against improved DWA in the navigator\n\n";
  Csv csv((fs::path(out) / "suites.csv").string(),
          {"suite", "dwa", "cases", "success_rate", "collision_rate", "detail"});
  for (const auto& r : rows) csv.row(r);
  b += "The navigator settings of `gridnav bench barn`, `bench mrpb` and `bench dynamic` (README), every "
       "evaluation heading for the sub-goal (Algorithm 1); `classic-goal` and `improved-no-X` are the "
       "ablations. Rates with Wilson 95% intervals. BARN's and MRPB's parameters were chosen on their tuning "
       "split (the even BARN worlds, MRPB's test 1): the held-out split is the honest figure. The dynamic "
       "worlds' paired comparison is against the classic evaluation on the same worlds (McNemar).\n\n";
  b += md_table({"suite", "DWA", "cases", "success", "collision", ""}, rows);
  rep.claims.push_back(suites_claim(success));
  csv.save();
}

}  // namespace gridnav::paper
