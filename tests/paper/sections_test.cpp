// The paper report's sections on measurements made up here: the claims' verdicts from typed
// results (which evaluation counts, how the improved and classic runs are paired), the tables
// they write, and refusals.
#include "gridnav/paper/sections.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "gridnav/paper/paper.hpp"

namespace gridnav::paper {
namespace {

namespace fs = std::filesystem;

experiments::PhasesResult phases_row(const std::string& scenario, const std::string& evaluation, int reached,
                                     int collisions, int moving, int n = 100) {
  experiments::PhasesResult r;
  r.scenario = scenario;
  r.evaluation = evaluation;
  r.phases = n;
  r.summary.success = report::wilson(reached, n);
  r.summary.collision = report::wilson(collisions, n);
  r.summary.timeout = report::wilson(n - reached - collisions, n);
  r.summary.collisions_moving = moving;
  r.summary.collisions_hit = collisions - moving;
  return r;
}

std::string read(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(PaperSections, TheSafetyClaimCountsTheImprovedDrawsOnly) {
  // 99 of 100 draws on each of two scenarios, no collision: >= 98% reached, confirmed; the classic
  // evaluation's collisions do not count.
  std::vector<experiments::PhasesResult> rows{phases_row("simple_dynamic", "classic", 60, 30, 10),
                                              phases_row("simple_dynamic", "improved", 99, 0, 0),
                                              phases_row("standard_dynamic", "classic", 70, 20, 5),
                                              phases_row("standard_dynamic", "improved", 99, 0, 0)};
  report::Claim c = phases_claim(rows, 100);
  ASSERT_EQ(c.cases.size(), 2u);
  EXPECT_DOUBLE_EQ(c.cases[0].measured, 99.0);
  EXPECT_EQ(c.cases[1].measured, 0.0);
  EXPECT_EQ(c.verdict(), report::Verdict::Confirmed);
  EXPECT_NE(c.evidence.find("198 of 200 runs"), std::string::npos) << c.evidence;
  // One collision (driving into the mover) among the improved draws: the claim holds only in part.
  rows[3] = phases_row("standard_dynamic", "improved", 98, 1, 1);
  c = phases_claim(rows, 100);
  EXPECT_FALSE(c.cases[1].holds);
  EXPECT_TRUE(c.cases[0].holds);  // 197 of 200 = 98.5%
  EXPECT_EQ(c.verdict(), report::Verdict::InPart);
  EXPECT_NE(c.evidence.find("1 collisions (1 of them driving into the mover)"), std::string::npos)
      << c.evidence;
  // 97% reached and a collision: neither holds.
  rows[1] = phases_row("simple_dynamic", "improved", 96, 0, 0);
  EXPECT_EQ(phases_claim(rows, 100).verdict(), report::Verdict::NotConfirmed);
}

TEST(PaperSections, ThePhasesTableHasARowPerScenarioAndEvaluation) {
  const fs::path dir = fs::path(testing::TempDir()) / "paper_phases";
  fs::create_directories(dir);
  Report rep;
  phases_section({phases_row("simple_dynamic", "classic", 60, 30, 10),
                  phases_row("simple_dynamic", "improved", 100, 0, 0)},
                 100, dir.string(), rep);
  const std::string csv = read(dir / "phases.csv");
  EXPECT_EQ(csv.rfind("scenario,dwa,phases,success_rate", 0), 0u) << csv;
  EXPECT_NE(csv.find("simple_dynamic,classic,100,0.6000"), std::string::npos) << csv;
  EXPECT_NE(csv.find("simple_dynamic,improved,100,1.0000"), std::string::npos) << csv;
  EXPECT_NE(rep.body.find("| simple_dynamic | improved | 100.0% [96.3, 100.0] |"), std::string::npos)
      << rep.body;
  ASSERT_EQ(rep.claims.size(), 1u);
  EXPECT_EQ(rep.claims[0].verdict(), report::Verdict::Confirmed);
}

std::map<std::string, report::Rate> suite_rates(int improved_hard, int classic_hard) {
  std::map<std::string, report::Rate> s;
  for (const std::string suite : {"barn", "mrpb", "dynamic-easy", "dynamic-medium"}) {
    s[suite + ":improved"] = report::wilson(100, 100);
    s[suite + ":classic"] = report::wilson(100, 100);
  }
  s["dynamic-hard:improved"] = report::wilson(improved_hard, 100);
  s["dynamic-hard:classic"] = report::wilson(classic_hard, 100);
  return s;
}

TEST(PaperSections, TheSuitesClaimAsksForEvidenceOfBetter) {
  // Equal rates hold ("as good") but are no evidence; only a difference apart from zero is.
  report::Claim c = suites_claim(suite_rates(95, 50));
  ASSERT_EQ(c.cases.size(), 5u);
  EXPECT_EQ(c.verdict(), report::Verdict::DirectionOnly);
  EXPECT_TRUE(c.cases[4].evident());
  EXPECT_DOUBLE_EQ(c.cases[4].measured, 45.0);
  EXPECT_FALSE(c.cases[0].evident());
  // Worse on one suite: in part.
  EXPECT_EQ(suites_claim(suite_rates(40, 50)).verdict(), report::Verdict::InPart);
  // A suite missing is an error, not a case left out.
  std::map<std::string, report::Rate> missing = suite_rates(95, 50);
  missing.erase("mrpb:classic");
  EXPECT_THROW(suites_claim(missing), std::out_of_range);
}

DynamicPair dynamic_pair(const std::string& scenario, bool improved_reached, double improved_gap,
                         bool classic_reached, double classic_gap) {
  DynamicPair p;
  p.improved.scenario = p.classic.scenario = scenario;
  p.improved.dwa = "improved";
  p.classic.dwa = "classic";
  p.improved.result.success = improved_reached;
  p.improved.result.collision = !improved_reached;
  p.improved.result.min_clearance = improved_gap;
  p.classic.result.success = classic_reached;
  p.classic.result.timeout = !classic_reached;
  p.classic.result.min_clearance = classic_gap;
  p.improved.cycle_us = 120.0;
  p.improved.run_ms = 300.0;
  p.improved.reference_points = 150;
  return p;
}

TEST(PaperSections, TheDynamicClaimsPairEachScenariosRuns) {
  const std::vector<DynamicPair> pairs{dynamic_pair("simple_dynamic", true, 0.4, true, 0.3),
                                       dynamic_pair("standard_dynamic", true, 0.1, false, 0.5),
                                       dynamic_pair("complex_dynamic", false, 0.0, true, 0.2)};
  const std::vector<report::Claim> claims = dynamic_claims(pairs);
  ASSERT_EQ(claims.size(), 4u);  // reached safely, Figure 10, safer than classic, real-time use
  const report::Claim& safe = claims[0];
  ASSERT_EQ(safe.cases.size(), 3u);
  EXPECT_TRUE(safe.cases[0].holds);
  EXPECT_FALSE(safe.cases[2].holds);
  EXPECT_NE(safe.evidence.find("2 of 3 dynamic scenarios reached, 1 collisions"), std::string::npos)
      << safe.evidence;
  // Figure 10 without an encounter: neither slowing nor steering is seen.
  EXPECT_EQ(claims[1].verdict(), report::Verdict::NotConfirmed);
  // Safer: simple (both reached, more clearance) and standard (reached where the classic is not)
  // hold; complex (not reached where the classic is) does not.
  const report::Claim& safer = claims[2];
  ASSERT_EQ(safer.cases.size(), 3u);
  EXPECT_TRUE(safer.cases[0].holds);
  EXPECT_NEAR(safer.cases[0].measured, 0.1, 1e-12);
  EXPECT_TRUE(safer.cases[1].holds);
  EXPECT_FALSE(safer.cases[2].holds);
  EXPECT_NE(safer.evidence.find("standard_dynamic timeout"), std::string::npos) << safer.evidence;
  EXPECT_NE(claims[3].evidence.find("120 us per 0.1 s control cycle"), std::string::npos)
      << claims[3].evidence;
  EXPECT_NE(claims[3].evidence.find("2.000 ms per trajectory point"), std::string::npos)
      << claims[3].evidence;
}

TEST(PaperSections, MapsSectionWantsOneTablePerPaperMap) {
  Report rep;
  EXPECT_THROW(maps_section({}, 1, testing::TempDir(), rep), std::invalid_argument);
  EXPECT_TRUE(rep.body.empty());
}

TEST(PaperOptions, RefusesWhatCannotRun) {
  PaperOptions o;
  o.experiments = GRIDNAV_EXPERIMENTS;
  EXPECT_NO_THROW(o.validate());
  auto refused = [&](auto change, const std::string& message) {
    PaperOptions bad = o;
    change(bad);
    try {
      bad.validate();
      ADD_FAILURE() << "accepted: " << message;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  refused([](PaperOptions& p) { p.runs = 0; }, "--runs must be 1..1000");
  refused([](PaperOptions& p) { p.phases = 100001; }, "--phases must be 1..100000");
  refused([](PaperOptions& p) { p.worlds = 0; }, "--worlds must be 1..100000");
  refused([](PaperOptions& p) { p.every = 0; }, "--every must be >= 1");
  refused([](PaperOptions& p) { p.experiments = "/nonexistent"; }, "/nonexistent: no scenarios/ in it");
}

}  // namespace
}  // namespace gridnav::paper
