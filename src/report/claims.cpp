#include "gridnav/report/claims.hpp"

#include <cstdio>

#include "gridnav/report/tables.hpp"

namespace gridnav::report {
namespace {

std::string number(double v) {
  if (std::isnan(v)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::Confirmed:
      return "confirmed";
    case Verdict::DirectionOnly:
      return "direction only";
    case Verdict::InPart:
      return "confirmed only in part";
    case Verdict::NotConfirmed:
      return "not confirmed";
    case Verdict::NotJudged:
      break;
  }
  return "not judged";
}

Verdict verdict_of(const std::vector<ClaimCase>& cases) {
  if (cases.empty()) return Verdict::NotJudged;
  size_t holds = 0, evident = 0;
  for (const ClaimCase& c : cases) {
    holds += c.holds;
    evident += c.evident();
  }
  if (holds == 0) return Verdict::NotConfirmed;
  if (holds < cases.size()) return Verdict::InPart;
  return evident == cases.size() ? Verdict::Confirmed : Verdict::DirectionOnly;
}

std::string claim_markdown(const Claim& c) {
  std::string s = "- *" + c.quote + "*";
  if (!c.context.empty()) s += " " + c.context;
  const Verdict v = c.verdict();
  if (v == Verdict::NotJudged)
    return s + " Not a claim we can confirm or refute by comparison: " + c.evidence + "\n";
  std::string name = to_string(v);
  name[0] = char(name[0] - 'a' + 'A');
  size_t holds = 0, evident = 0;
  bool paper = false, interval = false;  // a case with the paper's figure, or an interval, to weigh it by
  for (const ClaimCase& k : c.cases) {
    holds += k.holds;
    evident += k.evident();
    paper = paper || !std::isnan(k.paper);
    interval = interval || !std::isnan(k.lo);
  }
  s +=
      " **" + name + "** (" + c.rule + ": " + std::to_string(holds) + " of " + std::to_string(c.cases.size());
  if (paper || interval) {
    const std::string half = "at least half the paper's effect", apart = "the 95% interval apart from zero";
    s += "; with " +
         (paper && interval ? half + " and " + apart
          : paper           ? half
                            : apart) +
         ": " + std::to_string(evident);
  }
  s += ")";
  return s + ": " + c.evidence + "\n";
}

std::string claims_csv(const std::vector<Claim>& claims) {
  std::string out = csv_line(
      {"claim", "verdict", "rule", "case", "measure", "measured", "paper", "holds", "lo", "hi", "evident"});
  for (const Claim& c : claims) {
    const std::string verdict = to_string(c.verdict());
    if (c.cases.empty()) out += csv_line({c.quote, verdict, c.rule, "", c.measure, "", "", "", "", "", ""});
    for (const ClaimCase& k : c.cases) {
      out += csv_line({c.quote, verdict, c.rule, k.name, c.measure, number(k.measured), number(k.paper),
                       k.holds ? "yes" : "no", number(k.lo), number(k.hi), k.evident() ? "yes" : "no"});
    }
  }
  return out;
}

}  // namespace gridnav::report
