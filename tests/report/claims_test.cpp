// The paper's claims as data: the verdict logic, the report line and the CSV; the tables'
// writers.
#include "gridnav/report/claims.hpp"

#include <gtest/gtest.h>

#include "gridnav/report/tables.hpp"

namespace gridnav::report {
namespace {

TEST(Claims, TheVerdictCountsTheCasesThatHold) {
  EXPECT_EQ(verdict_of({}), Verdict::NotJudged);
  EXPECT_EQ(verdict_of({{"a", 1, NAN, true}}), Verdict::Confirmed);
  EXPECT_EQ(verdict_of({{"a", 1, NAN, true}, {"b", -1, NAN, false}}), Verdict::InPart);
  EXPECT_EQ(verdict_of({{"a", -1, NAN, false}, {"b", -1, NAN, false}}), Verdict::NotConfirmed);
  EXPECT_EQ(verdict_of({{"a", 1, NAN, true}, {"b", 1, NAN, true}, {"c", 1, NAN, true}}), Verdict::Confirmed);
  EXPECT_STREQ(to_string(Verdict::Confirmed), "confirmed");
  EXPECT_STREQ(to_string(Verdict::DirectionOnly), "direction only");
  EXPECT_STREQ(to_string(Verdict::InPart), "confirmed only in part");
  EXPECT_STREQ(to_string(Verdict::NotConfirmed), "not confirmed");
  EXPECT_STREQ(to_string(Verdict::NotJudged), "not judged");
}

TEST(Claims, ConfirmedAsksForHalfThePapersEffectAndAnIntervalApartFromZero) {
  // The paper's effect: at least half of it, the same sign.
  EXPECT_TRUE((ClaimCase{"a", 20.0, 38.0, true}.evident()));
  EXPECT_FALSE((ClaimCase{"a", 18.0, 38.0, true}.evident()));
  EXPECT_FALSE((ClaimCase{"a", -30.0, -38.0, false}.evident()));  // not holding: never evident
  EXPECT_TRUE((ClaimCase{"a", -30.0, -38.0, true}.evident()));    // a claimed increase, as large
  EXPECT_FALSE((ClaimCase{"a", 30.0, -38.0, true}.evident()));    // the other way
  // The interval: apart from zero on either side; unknown (one run) is not apart.
  EXPECT_TRUE((ClaimCase{"a", 20.0, NAN, true, 5.0, 35.0}.evident()));
  EXPECT_TRUE((ClaimCase{"a", -20.0, NAN, true, -35.0, -5.0}.evident()));
  EXPECT_FALSE((ClaimCase{"a", 20.0, NAN, true, -1.0, 41.0}.evident()));
  EXPECT_FALSE((ClaimCase{"a", 20.0, 38.0, true, -INFINITY, INFINITY}.evident()));
  EXPECT_TRUE((ClaimCase{"a", 20.0, NAN, true}.evident()));  // exact, and no paper figure
  // The verdict: every case evident -> confirmed; every case holding, not each evident -> direction only.
  EXPECT_EQ(verdict_of({{"a", 20.0, 38.0, true, 5.0, 35.0}, {"b", 30, 38.0, true}}), Verdict::Confirmed);
  EXPECT_EQ(verdict_of({{"a", 10.0, 38.0, true}, {"b", 30, 38.0, true}}), Verdict::DirectionOnly);
  EXPECT_EQ(verdict_of({{"a", 20.0, 38.0, true, -2.0, 40.0}}), Verdict::DirectionOnly);
  EXPECT_EQ(verdict_of({{"a", 10.0, 38.0, true}, {"b", -3, 38.0, false}}), Verdict::InPart);
}

TEST(Claims, TheReportLineGivesTheRuleAndTheCount) {
  Claim c{"It searches faster.",
          "(on our maps)",
          "less time than JPS on the map",
          {{"simple", 12.5, 38.1, true}, {"standard", -3.0, 36.9, false}},
          "see the table.",
          "time reduction [%]"};
  EXPECT_EQ(c.verdict(), Verdict::InPart);
  EXPECT_EQ(
      claim_markdown(c),
      "- *It searches faster.* (on our maps) **Confirmed only in part** (less time than JPS on the map: 1 of "
      "2; with at least half the paper's effect: 0): see the table.\n");
  c.cases[1].holds = true;
  c.context.clear();
  EXPECT_EQ(
      claim_markdown(c),
      "- *It searches faster.* **Direction only** (less time than JPS on the map: 2 of 2; with at least "
      "half the paper's effect: 0): see the table.\n");
  c.cases[0].measured = c.cases[1].measured = 30.0;
  EXPECT_EQ(
      claim_markdown(c),
      "- *It searches faster.* **Confirmed** (less time than JPS on the map: 2 of 2; with at least half "
      "the paper's effect: 2): see the table.\n");
  const Claim exact{"Fewer nodes.", "", "fewer on the map", {{"simple", 5.0, NAN, true}}, "ok.", "nodes"};
  EXPECT_EQ(claim_markdown(exact), "- *Fewer nodes.* **Confirmed** (fewer on the map: 1 of 1): ok.\n");
  const Claim timed{"Faster.", "", "less time", {{"simple", 30.0, 38.0, true, -2.0, 50.0}}, "ok.", "[%]"};
  EXPECT_EQ(
      claim_markdown(timed),
      "- *Faster.* **Direction only** (less time: 1 of 1; with at least half the paper's effect and the "
      "95% interval apart from zero: 0): ok.\n");
  const Claim judged_not{"Real-time use", "(2.19 s a step)", "", {}, "200 us a cycle.", "cycle [us]"};
  EXPECT_EQ(claim_markdown(judged_not),
            "- *Real-time use* (2.19 s a step) Not a claim we can confirm or refute by comparison: 200 us a "
            "cycle.\n");
}

TEST(Claims, TheCsvHasALinePerCase) {
  const std::vector<Claim> claims{{"Fewer nodes, \"much\" fewer.",
                                   "",
                                   "fewer, on the map",
                                   {{"simple", 33.25, 33.3, true, 20.0, 40.0}, {"standard", -1, NAN, false}},
                                   "",
                                   "reduction [%]"},
                                  {"Real-time use", "", "", {}, "fast", "cycle [us]"}};
  const std::string quote =
      "\"Fewer nodes, \"\"much\"\" fewer.\",confirmed only in part,\"fewer, on the map\",";
  EXPECT_EQ(claims_csv(claims), "claim,verdict,rule,case,measure,measured,paper,holds,lo,hi,evident\n" +
                                    quote + "simple,reduction [%],33.25,33.3,yes,20,40,yes\n" + quote +
                                    "standard,reduction [%],-1,,no,,,no\n"
                                    "Real-time use,not judged,,,cycle [us],,,,,,\n");
}

TEST(Tables, CsvQuotingAndMarkdown) {
  EXPECT_EQ(csv_line({"a", "b,c", "say \"hi\"", "two\nlines", ""}),
            "a,\"b,c\",\"say \"\"hi\"\"\",\"two\nlines\",\n");
  EXPECT_EQ(csv_line({}), "\n");
  CsvTable t("/nonexistent-dir-for-gridnav/x.csv", {"x", "y"});
  t.row({"1", "2"});
  EXPECT_EQ(t.text(), "x,y\n1,2\n");
  EXPECT_THROW(t.save(), std::exception);  // the directory is not there: an error, not a silent loss
  EXPECT_EQ(markdown_table({"a", "b"}, {{"1", "2"}}), "| a | b |\n| --- | --- |\n| 1 | 2 |\n\n");
}

}  // namespace
}  // namespace gridnav::report
