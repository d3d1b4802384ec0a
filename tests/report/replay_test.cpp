#include "gridnav/report/replay.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "../support/room.hpp"
#include "gridnav/report/trace.hpp"
#include "gridnav/sim/episode.hpp"

namespace gridnav::report {
namespace {

// The room's run with the search recorded.
std::string recorded_trace(const std::string& name) {
  config::Scenario s = test::room_scenario(name);
  s.episode.record_search = true;
  const sim::EpisodeResult r = sim::run_episode(s.world, s.episode, s.navigator);
  EXPECT_TRUE(r.success);
  return trace_json(s, r);
}

TEST(Replay, TraceRecordsTheSearchAndTheRollouts) {
  const nlohmann::json t = nlohmann::json::parse(recorded_trace("room"));
  ASSERT_FALSE(t["plans"].empty());
  EXPECT_FALSE(t["plans"][0]["expanded"].empty());
  size_t with_rollouts = 0, chosen = 0;
  for (const auto& s : t["trace"]) {
    if (!s.contains("rollouts")) continue;
    ++with_rollouts;
    EXPECT_LE(s["rollouts"].size(), sim::kRolloutsKept + 1);
    for (const auto& r : s["rollouts"]) chosen += r[3].get<int>();
  }
  EXPECT_EQ(with_rollouts, t["trace"].size());
  EXPECT_EQ(chosen, t["trace"].size());  // each cycle keeps its chosen command
  EXPECT_GT(t["navigator"]["sensor_range"].get<double>(), 0.0);
}

TEST(Replay, PageEmbedsTheTraceSafely) {
  // A scenario name that would end the script element if it were pasted in as it is.
  const std::string trace = recorded_trace("</script><b>room");
  const std::string page = replay_html(trace);
  EXPECT_EQ(page.find("/*GRIDNAV_TRACE*/"), std::string::npos);
  EXPECT_EQ(page.find("</script><b>"), std::string::npos);
  EXPECT_NE(page.find("\\u003c/script>\\u003cb>room"), std::string::npos);
  EXPECT_NE(page.find("id=\"play\""), std::string::npos);
  EXPECT_NE(page.find("\"format\":\"gridnav-trace-1\""), std::string::npos);
  // Nothing outside the file: no external scripts, styles or fonts.
  EXPECT_EQ(page.find("src=\"http"), std::string::npos);
  EXPECT_EQ(page.find("href=\"http"), std::string::npos);
  // The embedded JSON reads back as the trace, numbers rounded to 1e-4.
  const size_t a = page.find("application/json\">") + 18, b = page.find("</script>", a);
  std::string json = page.substr(a, b - a);
  const nlohmann::json back = nlohmann::json::parse(json), orig = nlohmann::json::parse(trace);
  EXPECT_EQ(back["scenario"], orig["scenario"]);
  ASSERT_EQ(back["trace"].size(), orig["trace"].size());
  EXPECT_NEAR(back["trace"][10]["x"].get<double>(), orig["trace"][10]["x"].get<double>(), 5e-5);
  // The first view [cells] is the occupied area by the rule `--crop` draws with: the room is all
  // free, so all of it (as Render.CroppedTraceKeepsTheRobotsWay finds).
  const nlohmann::json& w = orig["world"];
  EXPECT_EQ(back["view"], nlohmann::json({0, 0, w["width"].get<int>(), w["height"].get<int>()}));
}

TEST(Replay, RejectsWhatIsNotATrace) {
  EXPECT_THROW(replay_html("{"), std::invalid_argument);
  EXPECT_THROW(replay_html("[1, 2]"), std::invalid_argument);
  // Found by the trace fuzzer's hour (2026-12-22): a "format" that is an object escaped as the
  // JSON library's type_error.
  EXPECT_THROW(replay_html("{\"format\": {\"o\": 0.0}}"), std::invalid_argument);
  EXPECT_THROW(replay_html("{\"format\": 1}"), std::invalid_argument);
  EXPECT_THROW(replay_html("{\"format\": \"gridnav-trace-1\", \"world\": {}}"), std::invalid_argument);
  EXPECT_THROW(write_replay(recorded_trace("room"), "/nonexistent-dir/x.html"), std::runtime_error);
}

}  // namespace
}  // namespace gridnav::report
