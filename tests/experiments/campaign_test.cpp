// Campaigns: shards that partition a suite, records that read back exactly, resumed runs that
// leave out what is recorded, and merged records that give the unsharded run's summaries.
#include "gridnav/experiments/campaign.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>
#include <utility>

#include <unistd.h>

#include "gridnav/experiments/barn.hpp"
#include "gridnav/experiments/campaign_file.hpp"
#include "gridnav/experiments/dynamic.hpp"
#include "gridnav/experiments/movingai.hpp"
#include "gridnav/io/error.hpp"

namespace gridnav::experiments {
namespace {

namespace fs = std::filesystem;

TEST(Shard, ParsesIOfNAndRefusesTheRest) {
  const Shard s = parse_shard("2/3");
  EXPECT_EQ(s.index, 2u);
  EXPECT_EQ(s.count, 3u);
  EXPECT_EQ(parse_shard("1/1").count, 1u);
  for (const char* bad : {"", "1", "0/2", "3/2", "1/0", "a/2", "1/2/3", "-1/2", "1/1000000", " 1/2"}) {
    EXPECT_THROW(parse_shard(bad), std::invalid_argument) << bad;
  }
  try {
    parse_shard("3/2");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--shard"), std::string::npos);
  }
}

TEST(Shard, EveryEpisodeIsInExactlyOneShard) {
  for (size_t n = 1; n <= 7; ++n) {
    for (size_t k = 0; k < 50; ++k) {
      int owners = 0;
      for (size_t i = 1; i <= n; ++i) owners += Shard{i, n}.has(k);
      EXPECT_EQ(owners, 1) << k << " of " << n;
    }
  }
}

TEST(ParamsDigest, TellsNavigatorsApartByEveryParameter) {
  const sim::NavigatorParams a = dynamic_navigator(true);
  sim::NavigatorParams b = a;
  EXPECT_EQ(params_digest(a), params_digest(b));
  EXPECT_EQ(params_digest(a).size(), 16u);
  b.dwa.robot.v_max += 1e-12;  // exact, not as printed
  EXPECT_NE(params_digest(a), params_digest(b));
  b = a;
  b.tracker.lifetime += 0.5;
  EXPECT_NE(params_digest(a), params_digest(b));
  b = a;
  b.planner = "astar";
  EXPECT_NE(params_digest(a), params_digest(b));
  EXPECT_NE(params_digest(dynamic_navigator(false)), params_digest(a));
}

Record some_record() {
  Record r;
  r.key = {"barn", "unknown", "improved", 17, 0, "0123456789abcdef"};
  r.split = "held_out";
  r.score = 0.1 + 0.2;
  r.miss = "collision";
  r.outcome.collision = true;
  r.outcome.collisions_hit = 1;
  r.outcome.time_s = 12.300000000000001;
  r.outcome.min_clearance = 1.0 / 3.0;
  r.outcome.time_below_safe = 0.7;
  r.outcome.cycles = 123;
  r.outcome.cycle_mean_us = 51.25;
  r.outcome.cycle_p99_us = 300.5;
  r.outcome.cycle_max_us = 999.0;
  return r;
}

TEST(Records, ReadBackExactly) {
  const Record r = some_record();
  const Record back = record_from_json(record_json(r));
  EXPECT_EQ(back.key, r.key);
  EXPECT_EQ(back.split, r.split);
  EXPECT_EQ(back.score, r.score);
  EXPECT_EQ(back.miss, r.miss);
  EXPECT_EQ(back.outcome.time_s, r.outcome.time_s);
  EXPECT_EQ(back.outcome.min_clearance, r.outcome.min_clearance);
  EXPECT_EQ(back.outcome.cycles, r.outcome.cycles);
  EXPECT_EQ(back.outcome.collisions_hit, 1);
  EXPECT_EQ(record_json(back), record_json(r));
  EXPECT_THROW(record_from_json("{"), std::invalid_argument);
  EXPECT_THROW(record_from_json("[1]"), std::invalid_argument);
  std::string no_outcome = record_json(r);
  no_outcome.replace(no_outcome.find("\"outcome\""), 9, "\"outcomes\"");
  EXPECT_THROW(record_from_json(no_outcome), std::invalid_argument);
  for (const auto& [key, value] : std::vector<std::pair<std::string, std::string>>{
           {"\"index\":17", "\"index\":-1"},
           {"\"index\":17", "\"index\":1e300"},
           {"\"collisions_hit\":1", "\"collisions_hit\":1e300"},
           {"\"collisions_hit\":1", "\"collisions_hit\":4294967296"},
           {"\"collisions_hit\":1", "\"collisions_hit\":true"},
           {"\"cycles\":123", "\"cycles\":-5"},
           {"\"collision\":true", "\"collision\":1"}}) {
    std::string text = record_json(r);
    ASSERT_NE(text.find(key), std::string::npos) << key;
    text.replace(text.find(key), key.size(), value);
    EXPECT_THROW(record_from_json(text), std::invalid_argument) << value;  // not converted silently
  }
  std::string bad_split = record_json(r);
  bad_split.replace(bad_split.find("held_out"), 8, "training");
  EXPECT_THROW(record_from_json(bad_split), std::invalid_argument);
}

TEST(Records, ATornLastLineIsLeftOutOnlyWhenAsked) {
  const fs::path path =
      fs::temp_directory_path() / ("gridnav_records_" + std::to_string(::getpid()) + ".jsonl");
  const std::string line = record_json(some_record()) + "\n";
  {
    std::ofstream out(path, std::ios::binary);
    out << line << line.substr(0, 40);
  }
  EXPECT_THROW(read_records(path.string()), io::ParseError);
  size_t kept = 0;
  const auto records = read_records(path.string(), &kept);
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(kept, line.size());
  EXPECT_EQ(records[0].source, path.string() + ":1");
  {
    std::ofstream out(path, std::ios::binary);
    out << line << "{\"not\": \"a record\"}\n";
  }
  try {
    read_records(path.string(), &kept);
    FAIL();
  } catch (const io::ParseError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.file(), path.string());
  }
  fs::remove(path);
}

TEST(Merge, RefusesARecordThatComesTwice) {
  Record a = some_record();
  a.source = "a.jsonl:3";
  Record b = a;
  b.source = "b.jsonl:1";
  try {
    merge_records({a, b});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("a.jsonl:3 and b.jsonl:1"), std::string::npos) << e.what();
  }
}

/// The dynamic suite's records, run in `shards` shards (all collected in shard order).
std::vector<Record> dynamic_records(size_t shards, std::vector<DynamicLevelResult>* whole = nullptr) {
  std::vector<Record> out;
  auto navigator = [](const Evaluation& e) { return evaluation_navigator(e, dynamic_navigator); };
  for (size_t i = 1; i <= shards; ++i) {
    DynamicSuiteOptions o;
    o.count = 5;
    o.seed = 3;
    o.jobs = 2;
    o.shard = {i, shards};
    std::vector<Record> mine;
    o.on_record = [&](const Record& r) { mine.push_back(r); };
    const auto results = dynamic_suite(evaluations("both"), navigator, o);
    if (whole != nullptr) *whole = results;
    out.insert(out.end(), mine.begin(), mine.end());
  }
  return out;
}

TEST(Merge, ShardsGiveTheUnshardedRunsSummaries) {
  std::vector<DynamicLevelResult> run;
  const std::vector<Record> one = dynamic_records(1, &run);
  ASSERT_EQ(one.size(), 2u * 3u * 5u);
  const auto merged = merge_records(one);
  ASSERT_EQ(merged.size(), run.size());
  for (size_t i = 0; i < run.size(); ++i) {  // the run's own summaries, in its order
    EXPECT_EQ(merged[i].key.evaluation, run[i].evaluation);
    EXPECT_EQ(merged[i].key.group, run[i].level.name);
    EXPECT_EQ(merged[i].summary.success.k, run[i].summary.success.k);
    EXPECT_EQ(merged[i].summary.reached, run[i].summary.reached);
    EXPECT_EQ(merged[i].summary.collisions_hit, run[i].summary.collisions_hit);
    EXPECT_EQ(merged[i].summary.mean_time_s, run[i].summary.mean_time_s);
    EXPECT_EQ(merged[i].summary.mean_min_clearance, run[i].summary.mean_min_clearance);
    EXPECT_EQ(merged[i].summary.cycle.max, run[i].summary.cycle.max);
    ASSERT_EQ(merged[i].paired.has_value(), run[i].paired.has_value());
    if (run[i].paired) {
      EXPECT_EQ(merged[i].paired->p, run[i].paired->p);
    }
  }
  for (const size_t shards : {2u, 3u}) {
    const auto parts = dynamic_records(shards);
    ASSERT_EQ(parts.size(), one.size());
    const auto again = merge_records(parts);
    ASSERT_EQ(again.size(), merged.size());
    for (size_t i = 0; i < merged.size(); ++i) {
      EXPECT_EQ(again[i].key, merged[i].key);
      EXPECT_EQ(again[i].summary.reached, merged[i].summary.reached);
      EXPECT_EQ(again[i].summary.mean_time_s, merged[i].summary.mean_time_s);
      EXPECT_EQ(again[i].summary.mean_time_below_safe, merged[i].summary.mean_time_below_safe);
      EXPECT_EQ(again[i].failures, merged[i].failures);
    }
  }
}

TEST(Resume, WhatIsRecordedIsNotRunAgain) {
  auto navigator = [](const Evaluation& e) { return evaluation_navigator(e, dynamic_navigator); };
  DynamicSuiteOptions o;
  o.count = 4;
  o.jobs = 2;
  std::set<std::string> done;
  std::vector<Record> first;
  o.on_record = [&](const Record& r) { first.push_back(r); };
  dynamic_suite(evaluations("improved"), navigator, o);
  for (size_t i = 0; i < first.size(); i += 2) done.insert(first[i].key.text());
  o.recorded = [&](const RecordKey& k) { return done.count(k.text()) > 0; };
  std::vector<Record> second;
  o.on_record = [&](const Record& r) { second.push_back(r); };
  const auto results = dynamic_suite(evaluations("improved"), navigator, o);
  EXPECT_EQ(second.size(), first.size() - done.size());
  for (const Record& r : second) EXPECT_EQ(done.count(r.key.text()), 0u);
  size_t run = 0;
  for (const auto& r : results) run += r.worlds.size();
  EXPECT_EQ(run, second.size());
}

TEST(Merge, ScenQueriesInShardsGiveTheUnshardedTallies) {
  const std::string arena = std::string(GRIDNAV_TEST_DATA) + "/movingai/arena.map.scen";
  const std::vector<PlannerEntry> planners = {{"astar", "astar", {}}, {"jps", "jps", {}}};
  const ScenFileResult whole = run_scen_file(arena, "", planners, 2, 0.0);
  std::vector<Record> records;
  for (size_t i = 1; i <= 3; ++i) {
    CampaignHooks hooks;
    hooks.shard = {i, 3};
    hooks.on_record = [&](const Record& r) { records.push_back(record_from_json(record_json(r))); };
    run_scen_file(arena, "", planners, 2, 0.0, hooks);
  }
  const auto merged = merge_records(records);
  ASSERT_EQ(merged.size(), 2u);  // one file: no total
  for (size_t p = 0; p < 2; ++p) {
    ASSERT_TRUE(merged[p].tally.has_value());
    const Tally& a = whole.tallies[p];
    const Tally& b = *merged[p].tally;
    EXPECT_EQ(merged[p].key.group, "arena.map.scen");
    EXPECT_EQ(b.planner, a.planner);
    EXPECT_EQ(b.queries, a.queries);
    EXPECT_EQ(b.optimal, a.optimal);
    EXPECT_EQ(b.failed, a.failed);
    EXPECT_EQ(b.mean_ratio(), a.mean_ratio());
    EXPECT_EQ(b.max_ratio, a.max_ratio);
    EXPECT_EQ(b.mean_expanded(), a.mean_expanded());
    EXPECT_FALSE(merged[p].paired.has_value());
  }
  records.push_back(records.front());
  records.back().key.group = "other.map.scen";  // astar on a second file: astar's total
  const auto more = merge_records(records);
  ASSERT_EQ(more.size(), 2u + 1u + 1u);
  EXPECT_EQ(more.back().key.group, "all");
  EXPECT_EQ(more.back().tally->queries, whole.tallies[0].queries + 1);
  Record episode = some_record();  // episodes and queries in one group are refused
  episode.key = records.front().key;
  episode.key.index = 100000;
  records.push_back(episode);
  EXPECT_THROW(merge_records(records), std::invalid_argument);
}

TEST(Records, BarnRecordsCarryTheScoreAndTheSplit) {
  io::BarnData data;
  data.fields = {Grid(io::kBarnSide, io::kBarnSide), Grid(io::kBarnSide, io::kBarnSide)};
  data.meta.assign(2, io::BarnMeta{26, 0, 18, 29, 10.0});
  BarnSuiteOptions o;
  o.jobs = 2;
  std::vector<Record> records;
  o.on_record = [&](const Record& r) { records.push_back(r); };
  auto navigator = [](const Evaluation& e) { return evaluation_navigator(e, barn_navigator); };
  const auto r = barn_suite(data, evaluations("improved"), navigator, o);
  ASSERT_EQ(records.size(), 2u);
  const auto merged = merge_records(records);
  ASSERT_EQ(merged.size(), 1u);
  ASSERT_TRUE(merged[0].score.has_value());
  EXPECT_DOUBLE_EQ(*merged[0].score, r[0].score);
  ASSERT_TRUE(merged[0].tuning.has_value());
  EXPECT_EQ(merged[0].tuning->success.n, 1);  // world 0
  EXPECT_EQ(merged[0].held_out->success.n, 1);
  EXPECT_EQ(merged[0].key.group, "unknown");
}

}  // namespace
}  // namespace gridnav::experiments

namespace gridnav::experiments {
namespace {

TEST(CampaignFile, AResumedFileIsWrittenAsItGoesAndByOneRunAtATime) {
  const fs::path path =
      fs::temp_directory_path() / ("gridnav_resume_" + std::to_string(::getpid()) + ".jsonl");
  fs::remove(path);
  CampaignSettings s{path.string(), "1/1", true};
  {
    CampaignFile file(s);
    EXPECT_THROW(CampaignFile second(s), OutputError);  // locked
    CampaignHooks hooks;
    file.attach(hooks);
    hooks.on_record(some_record());
    EXPECT_EQ(read_records(path.string()).size(), 1u);  // on disk before the run ends
    file.finish();
  }
  CampaignFile again(s);  // the lock went with the first
  CampaignHooks hooks;
  again.attach(hooks);
  EXPECT_TRUE(hooks.recorded(some_record().key));
  again.finish();
  EXPECT_EQ(again.resumed(), 1u);
  fs::remove(path);
  EXPECT_THROW(CampaignFile({"", "1/1", true}), std::invalid_argument);
  EXPECT_THROW(CampaignFile({"", "2/1", false}), std::invalid_argument);
}

}  // namespace
}  // namespace gridnav::experiments
