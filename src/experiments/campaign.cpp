#include "gridnav/experiments/campaign.hpp"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <type_traits>

#include "gridnav/control/dwa.hpp"
#include "gridnav/io/error.hpp"
#include "gridnav/io/file.hpp"

namespace gridnav::experiments {

namespace {

using nlohmann::json;

/// A JSONL file of records is read whole: at most 4 GiB.
constexpr uint64_t kMaxRecordsBytes = uint64_t(4) << 30;

size_t whole_number(const std::string& text, const std::string& what) {
  if (text.empty() || text.size() > 6 || text.find_first_not_of("0123456789") != std::string::npos)
    throw std::invalid_argument("--shard: " + what + " must be a whole number 1..100000, got '" + text + "'");
  return size_t(std::stoul(text));
}

template <class P>
void add_table(std::string& out, const std::vector<Param<P>>& table, const P& p, const char* prefix) {
  P& q = const_cast<P&>(p);  // the accessors are shared by reading and writing
  for (const Param<P>& f : table) {
    char value[40];
    if (f.kind == ParamKind::Number) {
      std::snprintf(value, sizeof value, "%.17g", f.number(q));
      out += std::string(prefix) + f.name + "=" + value + "\n";
    } else {
      out += std::string(prefix) + f.name + "=" + f.value_text(p) + "\n";
    }
  }
}

uint64_t fnv1a(const std::string& s) {
  uint64_t h = 14695981039346656037ULL;
  for (const unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

json outcome_json(const report::EpisodeOutcome& o) {
  return {{"success", o.success},
          {"collision", o.collision},
          {"collisions_moving", o.collisions_moving},
          {"collisions_hit", o.collisions_hit},
          {"time_s", o.time_s},
          {"min_clearance", o.min_clearance},
          {"time_below_safe_s", o.time_below_safe},
          {"cycles", o.cycles},
          {"cycle_mean_us", o.cycle_mean_us},
          {"cycle_p99_us", o.cycle_p99_us},
          {"cycle_max_us", o.cycle_max_us}};
}

json query_json(const QueryOutcome& q) {
  return {{"status", q.status},     {"line", q.line},         {"length", q.length},  {"optimal", q.optimal},
          {"expanded", q.expanded}, {"fallback", q.fallback}, {"time_us", q.time_us}};
}

json smooth_json(const SmoothOutcome& o) {
  json j = {{"no_path", o.no_path},     {"fallback", o.fallback},         {"repaired", o.repaired},
            {"violation", o.violation}, {"radius_cells", o.radius_cells}, {"margin_cells", o.margin_cells},
            {"increase", o.increase}};
  if (o.curvature) j["curvature"] = *o.curvature;
  return j;
}

/// A field of its JSON type: a whole number within T's range for an integer T (nlohmann would
/// convert 1e300 or -1 without a word), a number, a boolean or a string as T asks.
template <class T>
T field(const json& j, const char* key) {
  if (!j.is_object() || !j.contains(key)) throw std::invalid_argument(std::string("no '") + key + "'");
  const json& v = j.at(key);
  const auto wrong = [&] { return std::invalid_argument(std::string("'") + key + "' is of the wrong type"); };
  if constexpr (std::is_same_v<T, bool>) {
    if (!v.is_boolean()) throw wrong();
  } else if constexpr (std::is_integral_v<T>) {
    if (!v.is_number_integer()) throw wrong();
    const bool fits = v.is_number_unsigned()
                          ? v.get<uint64_t>() <= uint64_t(std::numeric_limits<T>::max())
                          : std::is_signed_v<T> && v.get<int64_t>() >= int64_t(std::numeric_limits<T>::min());
    if (!fits) throw std::invalid_argument(std::string("'") + key + "' is out of range");
  } else if constexpr (std::is_floating_point_v<T>) {
    if (!v.is_number()) throw wrong();
  } else {
    if (!v.is_string()) throw wrong();
  }
  return v.get<T>();
}

report::EpisodeOutcome outcome_from_json(const json& j) {
  report::EpisodeOutcome o;
  o.success = field<bool>(j, "success");
  o.collision = field<bool>(j, "collision");
  o.collisions_moving = field<int>(j, "collisions_moving");
  o.collisions_hit = field<int>(j, "collisions_hit");
  o.time_s = field<double>(j, "time_s");
  o.min_clearance = field<double>(j, "min_clearance");
  o.time_below_safe = field<double>(j, "time_below_safe_s");
  o.cycles = field<size_t>(j, "cycles");
  o.cycle_mean_us = field<double>(j, "cycle_mean_us");
  o.cycle_p99_us = field<double>(j, "cycle_p99_us");
  o.cycle_max_us = field<double>(j, "cycle_max_us");
  return o;
}

QueryOutcome query_from_json(const json& j) {
  QueryOutcome q;
  q.status = field<std::string>(j, "status");
  const char* const known[] = {"optimal", "suboptimal", "failed", "invalid", "optimum_wrong"};
  if (std::find(std::begin(known), std::end(known), q.status) == std::end(known))
    throw std::invalid_argument("'status' must be optimal, suboptimal, failed, invalid or optimum_wrong");
  q.line = field<int64_t>(j, "line");
  q.length = field<double>(j, "length");
  q.optimal = field<double>(j, "optimal");
  q.expanded = field<double>(j, "expanded");
  q.fallback = field<bool>(j, "fallback");
  q.time_us = field<double>(j, "time_us");
  return q;
}

SmoothOutcome smooth_from_json(const json& j) {
  SmoothOutcome o;
  o.no_path = field<bool>(j, "no_path");
  o.fallback = field<bool>(j, "fallback");
  o.repaired = field<bool>(j, "repaired");
  o.violation = field<bool>(j, "violation");
  o.radius_cells = field<double>(j, "radius_cells");
  o.margin_cells = field<double>(j, "margin_cells");
  o.increase = field<double>(j, "increase");
  if (j.contains("curvature")) o.curvature = field<double>(j, "curvature");
  return o;
}

/// The key of a group: the record's key without its index.
std::string group_text(const RecordKey& k) {
  RecordKey g = k;
  g.index = 0;
  return g.text();
}

using Groups = std::map<std::string, std::map<size_t, const Record*>>;

/// McNemar of each summary against the first evaluation of its suite, group and seed, on the
/// indices both have.
void pair_with_first(std::vector<CampaignSummary>& out, const std::vector<std::string>& order,
                     const Groups& groups) {
  std::map<std::string, size_t> first;  // suite/group/seed -> its first summary
  for (size_t i = 0; i < out.size(); ++i) {
    if (out[i].tally || out[i].paths) continue;  // queries and paths: not paired
    const RecordKey& k = out[i].key;
    const auto [it, fresh] = first.try_emplace(k.suite + "/" + k.group + "/" + std::to_string(k.seed), i);
    if (fresh) continue;
    const auto& a = groups.at(order[it->second]);
    std::vector<bool> ra, rb;
    for (const auto& [index, r] : groups.at(order[i])) {
      const auto other = a.find(index);
      if (other == a.end()) continue;
      ra.push_back(other->second->outcome.success);
      rb.push_back(r->outcome.success);
    }
    out[i].paired = report::mcnemar(ra, rb);
    out[i].paired_with = out[it->second].key.evaluation;
  }
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const size_t slash = text.find('/');
  if (slash == std::string::npos)
    throw std::invalid_argument("--shard must be I/N (e.g. 1/4), got '" + text + "'");
  Shard s;
  s.index = whole_number(text.substr(0, slash), "I");
  s.count = whole_number(text.substr(slash + 1), "N");
  if (s.count < 1 || s.count > 100000 || s.index < 1 || s.index > s.count)
    throw std::invalid_argument("--shard I/N needs 1 <= I <= N <= 100000, got '" + text + "'");
  return s;
}

std::string RecordKey::text() const {
  return suite + "/" + group + "/" + evaluation + "/" + std::to_string(seed) + "/" + params + "/" +
         std::to_string(index);
}

std::string params_digest(const sim::NavigatorParams& p) {
  std::string all = "planner=" + p.planner + "\n";
  add_table(all, control::robot_param_table(), p.dwa.robot, "robot.");
  for (const Point2D& v : p.dwa.robot.footprint) {
    char point[80];
    std::snprintf(point, sizeof point, "robot.footprint=%.17g,%.17g\n", v.x, v.y);
    all += point;
  }
  add_table(all, control::dwa_param_table(), p.dwa, "");
  add_table(all, sim::navigator_param_table(), p, "navigator.");
  add_table(all, sim::tracker_param_table(), p.tracker, "tracker.");
  return hex_digest(all);
}

std::string hex_digest(const std::string& text) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016" PRIx64, fnv1a(text));
  return hex;
}

std::string record_json(const Record& r) {
  json j = {{"suite", r.key.suite}, {"group", r.key.group}, {"evaluation", r.key.evaluation},
            {"index", r.key.index}, {"seed", r.key.seed},   {"params", r.key.params},
            {"split", r.split},     {"miss", r.miss}};
  if (r.query) {
    j["query"] = query_json(*r.query);
  } else if (r.smooth) {
    j["smooth"] = smooth_json(*r.smooth);
  } else {
    j["outcome"] = outcome_json(r.outcome);
  }
  if (r.score) j["score"] = *r.score;
  return j.dump();
}

Record record_from_json(const std::string& line) {
  json j;
  try {
    j = json::parse(line);
  } catch (const json::exception& e) {
    throw std::invalid_argument(std::string("not JSON: ") + e.what());
  }
  if (!j.is_object()) throw std::invalid_argument("a record is a JSON object");
  Record r;
  r.key.suite = field<std::string>(j, "suite");
  r.key.group = field<std::string>(j, "group");
  r.key.evaluation = field<std::string>(j, "evaluation");
  r.key.index = field<size_t>(j, "index");
  r.key.seed = field<uint64_t>(j, "seed");
  r.key.params = field<std::string>(j, "params");
  r.split = field<std::string>(j, "split");
  r.miss = field<std::string>(j, "miss");
  if (j.contains("score")) r.score = field<double>(j, "score");
  if (j.contains("query")) {
    if (!j.at("query").is_object()) throw std::invalid_argument("'query' is of the wrong type");
    r.query = query_from_json(j.at("query"));
  } else if (j.contains("smooth")) {
    if (!j.at("smooth").is_object()) throw std::invalid_argument("'smooth' is of the wrong type");
    r.smooth = smooth_from_json(j.at("smooth"));
  } else {
    const json& o = j.contains("outcome") ? j.at("outcome") : json();
    if (!o.is_object()) throw std::invalid_argument("no 'outcome' object (nor 'query')");
    r.outcome = outcome_from_json(o);
  }
  if (r.split != "" && r.split != "tuning" && r.split != "held_out")
    throw std::invalid_argument("'split' must be \"\", \"tuning\" or \"held_out\", got '" + r.split + "'");
  return r;
}

std::vector<Record> parse_records(std::string_view text, const std::string& name, size_t* torn_tail) {
  std::vector<Record> out;
  size_t at = 0;
  int64_t line = 0;
  while (at < text.size()) {
    ++line;
    const size_t end = text.find('\n', at);
    if (end == std::string::npos) {
      if (torn_tail == nullptr)
        throw io::ParseError(name, line, "the last line has no newline: a run was interrupted writing it");
      break;  // left out: the run that resumes writes it again
    }
    try {
      out.push_back(record_from_json(std::string(text.substr(at, end - at))));
      out.back().source = name + ":" + std::to_string(line);
    } catch (const std::invalid_argument& e) {
      throw io::ParseError(name, line, std::string("not a campaign record: ") + e.what());
    }
    at = end + 1;
  }
  if (torn_tail != nullptr) *torn_tail = at;
  return out;
}

std::vector<Record> read_records(const std::string& path, size_t* torn_tail) {
  return parse_records(io::read_text_file(path, kMaxRecordsBytes), path, torn_tail);
}

namespace {

enum class Kind { Episode, Query, Path };
Kind kind_of(const Record& r) { return r.query ? Kind::Query : r.smooth ? Kind::Path : Kind::Episode; }

/// The OutcomeSummary of one group's episodes (in index order), its splits, score and failures.
void summarize_episodes(const std::map<size_t, const Record*>& records, CampaignSummary& s) {
  std::vector<report::EpisodeOutcome> all, tuning, held_out;
  double score = 0.0;
  int scored = 0;
  for (const auto& [index, r] : records) {
    all.push_back(r->outcome);
    if (r->split == "tuning") tuning.push_back(r->outcome);
    if (r->split == "held_out") held_out.push_back(r->outcome);
    if (r->score) score += *r->score, ++scored;
    if (!r->miss.empty()) s.failures.emplace_back(index, r->miss);
  }
  s.summary = report::summarize(all);
  if (!tuning.empty() || !held_out.empty()) {
    s.tuning = report::summarize(tuning);
    s.held_out = report::summarize(held_out);
  }
  if (scored > 0) s.score = score / scored;
}

/// The summary of one group's records (in index order): episodes, queries or smoothed paths.
CampaignSummary summarize_group(const std::map<size_t, const Record*>& records) {
  CampaignSummary s;
  s.key = records.begin()->second->key;
  s.key.index = 0;
  const Kind kind = kind_of(*records.begin()->second);
  for (const auto& [index, r] : records) {
    if (kind_of(*r) != kind)
      throw std::invalid_argument("the records of " + group_text(r->key) + " are of more than one kind");
  }
  if (kind == Kind::Episode) {
    summarize_episodes(records, s);
  } else if (kind == Kind::Query) {
    s.tally.emplace();
    s.tally->planner = s.key.evaluation;
    for (const auto& [index, r] : records) s.tally->add(*r->query);
  } else {
    s.paths.emplace();
    s.paths->suite = s.key.group;
    for (const auto& [index, r] : records) s.paths->add(*r->smooth);
  }
  return s;
}

/// The totals the suites print after their files: bench scen's a planner over every .scen file
/// (where there is more than one), bench smooth's over the Moving AI files; each after the last
/// summary of its suite.
void add_totals(std::vector<CampaignSummary>& out) {
  std::vector<CampaignSummary> totals;
  std::vector<size_t> files, after;  // per total: its groups, and the summary it goes after
  for (size_t i = 0; i < out.size(); ++i) {
    const CampaignSummary& s = out[i];
    const bool scen = s.tally && s.key.suite == "scen";
    if (!scen && !(s.paths && s.key.suite == "smooth-movingai")) continue;
    auto it = std::find_if(totals.begin(), totals.end(), [&](const CampaignSummary& t) {
      return t.key.suite == s.key.suite && t.key.evaluation == s.key.evaluation;
    });
    if (it == totals.end()) {
      CampaignSummary t;
      t.key = {s.key.suite, scen ? "all" : "movingai (all files)", s.key.evaluation, 0, 0, ""};
      if (scen) t.tally.emplace().planner = s.key.evaluation;
      if (!scen) t.paths.emplace().suite = t.key.group;
      totals.push_back(std::move(t));
      files.push_back(0);
      after.push_back(0);
      it = totals.end() - 1;
    }
    const size_t k = size_t(it - totals.begin());
    if (scen) it->tally->add(*s.tally);
    if (!scen) it->paths->add(*s.paths), it->paths->radius_cells = s.paths->radius_cells;
    ++files[k];
  }
  for (size_t k = 0; k < totals.size(); ++k) {  // after the suite's last summary
    for (size_t i = 0; i < out.size(); ++i) {
      if (out[i].key.suite == totals[k].key.suite) after[k] = i;
    }
  }
  for (size_t k = totals.size(); k-- > 0;) {  // from the last, so that the indices stay right
    if (totals[k].tally && files[k] < 2) continue;
    out.insert(out.begin() + std::ptrdiff_t(after[k]) + 1, std::move(totals[k]));
  }
}

}  // namespace

std::vector<CampaignSummary> merge_records(const std::vector<Record>& records) {
  std::vector<std::string> order;  // groups, as they first come
  Groups groups;                   // by index
  for (const Record& r : records) {
    const std::string g = group_text(r.key);
    auto [it, fresh] = groups.try_emplace(g);
    if (fresh) order.push_back(g);
    const auto [at, added] = it->second.emplace(r.key.index, &r);
    if (!added) {
      const std::string where =
          at->second->source.empty() ? "" : " (" + at->second->source + " and " + r.source + ")";
      throw std::invalid_argument("the record " + r.key.text() + " comes twice" + where);
    }
  }
  std::vector<CampaignSummary> out;
  for (const std::string& g : order) out.push_back(summarize_group(groups.at(g)));
  pair_with_first(out, order, groups);
  add_totals(out);
  return out;
}

}  // namespace gridnav::experiments
