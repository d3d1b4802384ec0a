#include "gridnav/io/path_formats.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "gridnav/core/path_poses.hpp"

namespace gridnav {
namespace {

namespace fs = std::filesystem;

TEST(PathPoses, CellCentresHeadingToTheNext) {
  // origin (1, 2), 0.5 m cells: cell (0, 0) is centred at (1.25, 2.25).
  const std::vector<Pose2D> p = cell_path_poses({{0, 0}, {1, 0}, {2, 1}, {2, 2}}, {1.0, 2.0}, 0.5);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_DOUBLE_EQ(p[0].x, 1.25);
  EXPECT_DOUBLE_EQ(p[0].y, 2.25);
  EXPECT_DOUBLE_EQ(p[0].yaw, 0.0);
  EXPECT_DOUBLE_EQ(p[1].yaw, M_PI / 4);
  EXPECT_DOUBLE_EQ(p[2].yaw, M_PI / 2);
  EXPECT_DOUBLE_EQ(p[3].yaw, M_PI / 2);  // the last keeps the heading before it
  EXPECT_DOUBLE_EQ(p[3].x, 2.25);
  EXPECT_DOUBLE_EQ(p[3].y, 3.25);
  EXPECT_EQ(cell_path_poses({{3, 4}}, {0, 0}, 1.0).front().yaw, 0.0);
  EXPECT_TRUE(cell_path_poses({}, {0, 0}, 1.0).empty());
}

TEST(PathFormats, NavPathIsAPoseStampedListWithQuaternions) {
  const std::vector<Pose2D> poses{{1.0, 2.0, 0.0}, {1.5, 2.5, M_PI / 2}};
  const nlohmann::json j = nlohmann::json::parse(io::nav_path_json(poses, "odom"));
  EXPECT_EQ(j["header"]["frame_id"], "odom");
  ASSERT_EQ(j["poses"].size(), 2u);
  const nlohmann::json& second = j["poses"][1];
  EXPECT_EQ(second["header"]["frame_id"], "odom");
  EXPECT_DOUBLE_EQ(second["pose"]["position"]["x"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(second["pose"]["position"]["z"].get<double>(), 0.0);
  const double z = second["pose"]["orientation"]["z"], w = second["pose"]["orientation"]["w"];
  EXPECT_NEAR(2.0 * std::atan2(z, w), M_PI / 2, 1e-15);
  EXPECT_EQ(nlohmann::json::parse(io::nav_path_json({}))["poses"].size(), 0u);
}

TEST(PathFormats, CsvReadsBackExactly) {
  const std::vector<Pose2D> poses{{0.1, 1.0 / 3.0, -2.9}, {1e-300, -7.25, M_PI}};
  const std::string text = io::poses_csv(poses);
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "x,y,yaw");
  for (const Pose2D& p : poses) {
    ASSERT_TRUE(std::getline(in, line));
    char* end = nullptr;
    const double x = std::strtod(line.c_str(), &end), y = std::strtod(end + 1, &end),
                 yaw = std::strtod(end + 1, &end);
    EXPECT_EQ(x, p.x);
    EXPECT_EQ(y, p.y);
    EXPECT_EQ(yaw, p.yaw);
  }
  EXPECT_FALSE(std::getline(in, line));
}

TEST(PathFormats, RefusesAPoseThatIsNotFinite) {
  const std::vector<Pose2D> bad{{0, 0, 0}, {std::numeric_limits<double>::quiet_NaN(), 0, 0}};
  EXPECT_THROW((void)io::poses_csv(bad), std::invalid_argument);
  EXPECT_THROW((void)io::nav_path_json(bad), std::invalid_argument);
  try {
    (void)io::poses_csv(bad);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pose 1"), std::string::npos) << e.what();
  }
}

TEST(PathFormats, AFailedCsvWriteKeepsTheOldFile) {
  const fs::path dir = fs::temp_directory_path() / ("gridnav_poses_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "path.csv";
  io::write_poses_csv(file.string(), {{1, 2, 3}});
  const std::vector<Pose2D> bad{{std::numeric_limits<double>::infinity(), 0, 0}};
  EXPECT_THROW(io::write_poses_csv(file.string(), bad), std::invalid_argument);
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), "x,y,yaw\n1,2,3\n");
  EXPECT_ANY_THROW(io::write_poses_csv((dir / "missing" / "path.csv").string(), {{1, 2, 3}}));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gridnav
