// A fixed sample of every .scen under the shared Moving AI data (the benchmark runs them all):
// dijkstra, astar and jps return the optimal length; jps-improved and bijps always answer with a
// valid path no shorter than the optimum.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "gridnav/io/movingai.hpp"
#include "gridnav/plan/planner.hpp"

namespace gridnav::plan {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> scen_files() {
  std::vector<std::string> out;
  const fs::path root = GRIDNAV_SHARED_DATA "/movingai";
  if (!fs::is_directory(root)) return out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.path().extension() == ".scen") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void expect_data(const std::vector<std::string>& files) {
  if (!files.empty()) return;
  if (std::getenv("CI") != nullptr) {
    FAIL() << "no .scen under " GRIDNAV_SHARED_DATA "/movingai (CI must have ../shared)";
  }
  GTEST_SKIP() << "shared data not found at " GRIDNAV_SHARED_DATA;
}

class MovingAiSample : public ::testing::TestWithParam<std::string> {};

TEST_P(MovingAiSample, OptimalAndComplete) {
  const std::string planner_name = GetParam();
  const bool optimal = planner_name == "dijkstra" || planner_name == "astar" || planner_name == "jps";
  const auto files = scen_files();
  expect_data(files);
  int64_t checked = 0;
  for (const std::string& file : files) {
    const auto queries = io::read_scen(file);
    const std::string map =
        (fs::path(file).parent_path() / fs::path(queries.front().map).filename()).string();
    const Grid grid = io::read_movingai_map(map).grid;
    auto planner = make_planner(planner_name, grid);
    // About 40 queries a file, spread over the buckets, and the longest (last) one.
    const size_t step = std::max<size_t>(1, queries.size() / 40);
    std::vector<size_t> sample;
    for (size_t i = 0; i < queries.size(); i += step) sample.push_back(i);
    if (sample.back() + 1 != queries.size()) sample.push_back(queries.size() - 1);
    for (const size_t i : sample) {
      const io::ScenQuery& q = queries[i];
      const Cell s = io::from_movingai(q.start, grid.height());
      const Cell t = io::from_movingai(q.goal, grid.height());
      const PlanResult r = planner->plan({s, t, {}, {}});
      const std::string where = file + ":" + std::to_string(q.line);
      ASSERT_TRUE(r.ok()) << where << ": " << to_string(r.status);
      std::string why;
      ASSERT_TRUE(path_is_valid(grid, r.cells, s, t, &why)) << where << ": " << why;
      const double tol = std::max(1e-4, 1e-4 * q.optimal);
      ASSERT_GE(r.stats.length, q.optimal - tol) << where;
      if (optimal) {
        ASSERT_NEAR(r.stats.length, q.optimal, tol) << where;
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 600);
}

INSTANTIATE_TEST_SUITE_P(Planners, MovingAiSample, ::testing::ValuesIn(planner_names()),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n) c = c == '-' ? '_' : c;
                           return n;
                         });

}  // namespace
}  // namespace gridnav::plan
