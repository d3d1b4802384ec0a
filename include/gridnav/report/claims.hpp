#pragma once
// The paper's claims as data: what the paper says, the rule it is judged by, the cases it is
// checked on with our measured values (and the paper's, where it gives one), the verdict, and
// the evidence in words. `gridnav paper` fills them from its measurements, writes them to
// claims.csv and puts them first in the report.
#include <cmath>
#include <string>
#include <vector>

namespace gridnav::report {

enum class Verdict {
  Confirmed,      // the claim holds on every case, each with evidence (ClaimCase::evident)
  DirectionOnly,  // it holds on every case, but not each with evidence
  InPart,         // on some cases
  NotConfirmed,   // on none
  NotJudged,      // not a claim a comparison here can confirm or refute (no case)
};
/// "confirmed", "direction only", "confirmed only in part", "not confirmed", "not judged".
const char* to_string(Verdict v);

/// One case a claim is checked on: a map, a set of maps, a suite, a condition.
struct ClaimCase {
  std::string name;           // e.g. simple, dao, barn, "no collision"
  double measured = NAN;      // ours, in the claim's unit (NaN: none)
  double paper = NAN;         // the paper's figure for this case (NaN: the paper gives none)
  bool holds = false;         // the claim's rule on this case
  double lo = NAN, hi = NAN;  // the 95% interval of `measured` (NaN: exact, e.g. expanded nodes;
                              // +-inf: unknown, e.g. a time measured once)
  /// Holds with evidence: at least half the paper's effect where the paper gives one (the same
  /// sign), and the interval excluding zero where `measured` has one.
  bool evident() const {
    if (!holds) return false;
    const bool half =
        std::isnan(paper) || (measured * paper > 0.0 && std::abs(measured) >= 0.5 * std::abs(paper));
    const bool apart = std::isnan(lo) || std::isnan(hi) || (lo > 0.0 && hi > 0.0) || (lo < 0.0 && hi < 0.0);
    return half && apart;
  }
};

/// The verdict of a claim judged case by case: every case holds and is evident -> Confirmed,
/// every case holds but not each evidently -> DirectionOnly, none -> NotConfirmed, some ->
/// InPart; no case -> NotJudged.
Verdict verdict_of(const std::vector<ClaimCase>& cases);

struct Claim {
  std::string quote;    // what the paper claims (its words, or close to them)
  std::string context;  // how it is read here, e.g. "(the paper tests only its three maps)"; may be empty
  std::string rule;     // what makes a case hold, e.g. "fewer expanded nodes than JPS on the map"
  std::vector<ClaimCase> cases;
  std::string evidence;  // the measured values in words
  std::string measure;   // what a case's `measured` (and `paper`) is, e.g. "node reduction against JPS [%]"
  /// verdict_of(cases), or NotJudged when there is no case.
  Verdict verdict() const { return verdict_of(cases); }
};

/// The claim's report line: "- *QUOTE* CONTEXT **Verdict** (RULE: n of N; with evidence: m):
/// EVIDENCE" (the evidence count only where a case has a paper figure or an interval).
std::string claim_markdown(const Claim& c);

/// The claims as CSV: claim, verdict, rule, case, measure, measured, paper, holds, lo, hi, evident
/// (one line per case; a claim without a case gets one line with the case fields empty).
std::string claims_csv(const std::vector<Claim>& claims);

}  // namespace gridnav::report
