#include "gridnav/report/render.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "../support/room.hpp"
#include "gridnav/report/trace.hpp"
#include "gridnav/sim/episode.hpp"

namespace gridnav::report {
namespace {

// The robot driving round the room's block.
std::string room_trace() {
  const config::Scenario s = test::room_scenario();
  const sim::EpisodeResult r = sim::run_episode(s.world, s.episode, s.navigator);
  EXPECT_TRUE(r.success);
  return trace_json(s, r);
}

struct Pixel {
  int r, g, b;
};

Pixel at(cairo_surface_t* png, double px, double py) {
  const int stride = cairo_image_surface_get_stride(png);
  const unsigned char* d = cairo_image_surface_get_data(png);
  const unsigned char* p = d + int(py) * stride + 4 * int(px);  // ARGB32, little endian: B G R A
  return {p[2], p[1], p[0]};
}

TEST(Render, PngShowsTheMapTheTrajectoryAndTheGoal) {
  const std::string path = ::testing::TempDir() + "/gridnav_render_test.png";
  RenderOptions o;
  o.width_px = 700;
  render_trace(room_trace(), path, o);
  cairo_surface_t* png = cairo_image_surface_create_from_png(path.c_str());
  ASSERT_EQ(cairo_surface_status(png), CAIRO_STATUS_SUCCESS);
  // The frame of render.cpp: 60 px left, 36 px top, 190 px legend, 20 m wide.
  const double scale = (700.0 - 60.0 - 190.0) / 20.0, map_h = 10.0 * scale;
  EXPECT_EQ(cairo_image_surface_get_width(png), 700);
  EXPECT_EQ(cairo_image_surface_get_height(png), int(std::ceil(map_h + 36 + 48)));
  auto px = [&](double x) { return 60.0 + x * scale; };
  auto py = [&](double y) { return 36.0 + map_h - y * scale; };
  const Pixel block = at(png, px(10.0), py(5.0));  // the middle of the block
  EXPECT_LT(block.r + block.g + block.b, 60);
  const Pixel start = at(png, px(2.0), py(5.0));  // the start marker, green
  EXPECT_GT(start.g, 120);
  EXPECT_LT(start.r, 60);
  const Pixel goal = at(png, px(18.0), py(5.0));  // the goal marker, blue
  EXPECT_GT(goal.b, 150);
  EXPECT_LT(goal.r, 80);
  const Pixel free = at(png, px(18.0), py(9.0));  // empty floor far from the route
  EXPECT_EQ(free.r + free.g + free.b, 3 * 255);
  cairo_surface_destroy(png);
  std::remove(path.c_str());
}

TEST(Render, SvgAndErrors) {
  const std::string trace = room_trace();
  const std::string svg = ::testing::TempDir() + "/gridnav_render_test.svg";
  render_trace(trace, svg);
  std::ifstream in(svg);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("<svg"), std::string::npos);
  std::remove(svg.c_str());
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([&] { render_trace(trace, "out.jpg"); }).find("must be .png or .svg"), std::string::npos);
  EXPECT_NE(message([&] { render_trace("{", "out.png"); }).find("not a trace"), std::string::npos);
  EXPECT_NE(message([&] { render_trace("{\"trace\": []}", "out.png"); }).find("not a gridnav trace"),
            std::string::npos);
  RenderOptions narrow;
  narrow.width_px = 10;
  EXPECT_NE(message([&] { render_trace(trace, "out.png", narrow); }).find("200..20000"), std::string::npos);
}

// A long, narrow robot (1.2 x 0.4 m) round the room: the trace keeps its footprint, the picture
// draws it (filled at the start, outlined along the way), and a
// trace with a footprint that is no polygon is refused by name.
TEST(Render, PolygonRobotIsDrawnAsItsFootprint) {
  config::Scenario s = test::room_scenario();
  s.navigator.dwa.robot.footprint = {{0.6, 0.2}, {-0.6, 0.2}, {-0.6, -0.2}, {0.6, -0.2}};
  const sim::EpisodeResult r = sim::run_episode(s.world, s.episode, s.navigator);
  nlohmann::json t = nlohmann::json::parse(trace_json(s, r));
  ASSERT_TRUE(t.contains("robot_footprint"));
  EXPECT_EQ(t["robot_footprint"].size(), 4u);
  EXPECT_DOUBLE_EQ(t["robot_footprint"][0][0].get<double>(), 0.6);
  EXPECT_FALSE(nlohmann::json::parse(room_trace()).contains("robot_footprint"));  // a disc: none
  const std::string path = ::testing::TempDir() + "/gridnav_render_polygon.png";
  RenderOptions o;
  o.width_px = 700;
  render_trace(t.dump(), path, o);
  cairo_surface_t* png = cairo_image_surface_create_from_png(path.c_str());
  ASSERT_EQ(cairo_surface_status(png), CAIRO_STATUS_SUCCESS);
  const double scale = (700.0 - 60.0 - 190.0) / 20.0, map_h = 10.0 * scale;
  const double x0 = s.episode.start.x, y0 = s.episode.start.y, yaw = s.episode.start.yaw;
  // 0.5 m ahead and 0.15 m to the left: inside the polygon, off the trajectory's line, outside the
  // 0.2 m disc the start of a disc robot would be.
  const double fx = 0.5, fy = 0.15;
  const double wx = x0 + fx * std::cos(yaw) - fy * std::sin(yaw),
               wy = y0 + fx * std::sin(yaw) + fy * std::cos(yaw);
  const Pixel corner = at(png, 60.0 + wx * scale, 36.0 + map_h - wy * scale);
  EXPECT_GT(corner.g, 120);
  EXPECT_LT(corner.r, 60);
  cairo_surface_destroy(png);
  std::remove(path.c_str());
  auto message = [&](const nlohmann::json& footprint) {
    nlohmann::json bad = t;
    bad["robot_footprint"] = footprint;
    try {
      render_trace(bad.dump(), path, o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({{0.0, 0.0}, {1.0, 0.0}}).find("robot_footprint"), std::string::npos);  // 2 vertices
  EXPECT_NE(message(3).find("robot_footprint: a list of [x, y]"), std::string::npos);
  EXPECT_NE(message({{0.0, "a"}, {1.0, 0.0}, {0.0, 1.0}}).find("each vertex is [x, y]"), std::string::npos);
  EXPECT_FALSE(std::ifstream(path).good());  // a refused trace leaves no picture
}

// A hand-made trace: the robot drives along y = 5 at 0.5 m/s, t = 0.1 .. 10 s; a disc mover of
// radius 0.5 m stands at (3, 6) (1 m from the line: within 2 m of the robot's surface while the
// robot is near x = 3); there the robot slows to 0.2 m/s and turns at 0.4 rad/s.
std::string encounter_trace() {
  nlohmann::json t;
  t["format"] = "gridnav-trace-1";
  t["scenario"] = "encounter";
  t["world"] = {{"width", 20},
                {"height", 10},
                {"resolution", 0.5},
                {"origin", {0.0, 0.0}},
                {"known_cells", nlohmann::json::array()},
                {"unknown_cells", nlohmann::json::array()},
                {"movers",
                 {{{"shape", "disc"},
                   {"radius", 0.5},
                   {"half_extent", {0.5, 0.5}},
                   {"speed", 0.0},
                   {"loop", false},
                   {"phase", 0.0},
                   {"waypoints", {{3.0, 6.0}, {3.0, 6.0}}}}}}};
  t["start"] = {0.0, 5.0, 0.0};
  t["goal"] = {9.0, 5.0};
  t["robot_radius"] = 0.3;
  t["plans"] = nlohmann::json::array();
  nlohmann::json steps = nlohmann::json::array();
  double x = 0.0;
  for (int i = 1; i <= 100; ++i) {
    const double near = std::abs(x - 3.0) < 1.5 ? 1.0 : 0.0;
    const double v = near > 0 ? 0.2 : 0.5;
    x += v * 0.1;
    steps.push_back({{"t", 0.1 * i},
                     {"x", x},
                     {"y", 5.0},
                     {"yaw", 0.0},
                     {"v", v},
                     {"omega", 0.4 * near},
                     {"movers", {{3.0, 6.0}}}});
  }
  t["trace"] = steps;
  return t.dump();
}

TEST(Encounters, FindWhenAMoverIsNearAndHowTheRobotReacted) {
  const std::vector<Encounter> e = mover_encounters(encounter_trace());
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].mover, 0);
  // Surface distance: hypot(x - 3, 1) - 0.3 - 0.5 < 2 for |x - 3| < sqrt(2.8^2 - 1) = 2.615.
  EXPECT_NEAR(e[0].min_distance, 1.0 - 0.8, 0.03);
  EXPECT_NEAR(e[0].v_before, 0.5, 1e-12);
  EXPECT_NEAR(e[0].v_min, 0.2, 1e-12);
  EXPECT_NEAR(e[0].omega_peak, 0.4, 1e-12);
  EXPECT_TRUE(e[0].slowed);
  EXPECT_TRUE(e[0].steered);
  EXPECT_LT(e[0].t_begin, e[0].t_end);
  // A tighter distance finds a shorter stretch; none within 0.1 m.
  const std::vector<Encounter> tight = mover_encounters(encounter_trace(), 0.5);
  ASSERT_EQ(tight.size(), 1u);
  EXPECT_GT(tight[0].t_begin, e[0].t_begin);
  EXPECT_TRUE(mover_encounters(encounter_trace(), 0.1).empty());
  EXPECT_THROW(mover_encounters(encounter_trace(), -1.0), std::invalid_argument);
  EXPECT_THROW(mover_encounters("{\"world\": {}}"), std::invalid_argument);
}

TEST(Render, VelocityProfileDrawsBothPanels) {
  const std::string path = ::testing::TempDir() + "/gridnav_velocity_test.png";
  render_velocity(encounter_trace(), path);
  cairo_surface_t* png = cairo_image_surface_create_from_png(path.c_str());
  ASSERT_EQ(cairo_surface_status(png), CAIRO_STATUS_SUCCESS);
  // The frame of render_velocity: 70 px left, 30 right, panels of 190 px from y = 40 and 286.
  const int w = cairo_image_surface_get_width(png);
  int blue = 0, purple = 0, shaded = 0;
  for (int y = 40; y < 230; ++y) {
    for (int x = 71; x < w - 31; ++x) {
      const Pixel p = at(png, x, y);
      blue += p.b > 180 && p.r < 80 && p.g < 110;
      shaded += p.r > 240 && p.g > 200 && p.g < 235 && p.b > 200 && p.b < 235;
    }
  }
  for (int y = 286; y < 476; ++y) {
    for (int x = 71; x < w - 31; ++x) {
      const Pixel p = at(png, x, y);
      purple += p.r > 100 && p.r < 180 && p.g < 60 && p.b > 130;
    }
  }
  EXPECT_GT(blue, 300);     // the v curve
  EXPECT_GT(purple, 300);   // the omega curve
  EXPECT_GT(shaded, 1000);  // the encounter's shading
  cairo_surface_destroy(png);
  std::remove(path.c_str());
}

TEST(Render, VelocityProfileDrawsTheRunWithoutMoversDashed) {
  // The same trace with a run without movers at a constant 0.2 m/s: a grey dashed line in the v
  // panel that the trace alone does not have.
  nlohmann::json t = nlohmann::json::parse(encounter_trace());
  auto grey_in_v_panel = [](const std::string& trace) {
    const std::string path = ::testing::TempDir() + "/gridnav_velocity_alone_test.png";
    render_velocity(trace, path);
    cairo_surface_t* png = cairo_image_surface_create_from_png(path.c_str());
    const int w = cairo_image_surface_get_width(png);
    int grey = 0;
    for (int y = 41; y < 229; ++y) {
      for (int x = 72; x < w - 32; ++x) {
        const Pixel p = at(png, x, y);
        grey += std::abs(p.r - p.g) < 8 && std::abs(p.g - p.b) < 8 && p.r > 120 && p.r < 190;
      }
    }
    cairo_surface_destroy(png);
    std::remove(path.c_str());
    return grey;
  };
  const int without = grey_in_v_panel(t.dump());
  nlohmann::json alone = nlohmann::json::array();
  for (int i = 1; i <= 100; ++i) alone.push_back({0.1 * i, 0.2, 0.0});
  t["without_movers"] = alone;
  EXPECT_GE(grey_in_v_panel(t.dump()), without + 100);
}

TEST(Render, PlanShowsExpandedNodesPathAndCurve) {
  Grid g{20, 10};
  for (int32_t y = 0; y < 7; ++y) g.set_blocked(10, y, true);
  PlanPicture pic;
  pic.map = &g;
  pic.resolution = 1.0;
  pic.start = {2, 2};
  pic.goal = {17, 2};
  pic.expanded = {{2, 2}, {5, 5}, {14, 8}};
  pic.jump_points = {{2, 2}, {9, 7}, {11, 7}, {17, 2}};
  pic.curve = {{2.5, 2.5}, {9.5, 8.0}, {17.5, 2.5}};
  const std::string path = ::testing::TempDir() + "/gridnav_plan_test.png";
  RenderOptions o;
  o.width_px = 850;  // 850 - 60 - 190 = 600 px of map: 30 px a cell
  render_plan(pic, path, o);
  cairo_surface_t* png = cairo_image_surface_create_from_png(path.c_str());
  ASSERT_EQ(cairo_surface_status(png), CAIRO_STATUS_SUCCESS);
  const double scale = 30.0, map_h = 10 * scale;
  auto px = [&](double x) { return 60.0 + x * scale; };
  auto py = [&](double y) { return 36.0 + map_h - y * scale; };
  const Pixel wall = at(png, px(10.5), py(3.5));
  EXPECT_LT(wall.r + wall.g + wall.b, 60);
  const Pixel expanded = at(png, px(5.1), py(5.1));  // a corner of the expanded cell (5, 5)
  EXPECT_GT(expanded.r, 200);
  EXPECT_GT(expanded.g, 170);
  EXPECT_LT(expanded.b, 80);
  const Pixel start = at(png, px(2.5), py(2.5));
  EXPECT_GT(start.g, 120);
  EXPECT_LT(start.r, 60);
  const Pixel goal = at(png, px(17.5), py(2.5));
  EXPECT_GT(goal.b, 150);
  const Pixel free = at(png, px(15.5), py(7.5));
  EXPECT_EQ(free.r + free.g + free.b, 3 * 255);
  // The B-spline orange (not the goal's blue), and orange nowhere once there is no curve: not even
  // in the legend, which lists what is drawn.
  auto orange = [](cairo_surface_t* s) {
    int n = 0;
    for (int y = 0; y < cairo_image_surface_get_height(s); ++y) {
      for (int x = 0; x < cairo_image_surface_get_width(s); ++x) {
        const Pixel q = at(s, x, y);
        n += q.r > 200 && q.g > 80 && q.g < 150 && q.b < 60;
      }
    }
    return n;
  };
  EXPECT_GT(orange(png), 100);
  PlanPicture bare = pic;
  bare.curve.clear();
  const std::string bare_path = ::testing::TempDir() + "/gridnav_plan_bare_test.png";
  render_plan(bare, bare_path, o);
  cairo_surface_t* bare_png = cairo_image_surface_create_from_png(bare_path.c_str());
  EXPECT_EQ(orange(bare_png), 0);
  cairo_surface_destroy(bare_png);
  std::remove(bare_path.c_str());
  cairo_surface_destroy(png);
  std::remove(path.c_str());
  PlanPicture none;
  EXPECT_THROW(render_plan(none, path), std::invalid_argument);
  EXPECT_THROW(render_plan(pic, ::testing::TempDir() + "/x.gif"), std::invalid_argument);
}

TEST(Render, CropShowsOnlyTheOccupiedArea) {
  // A 10 x 6 room amid a blocked margin (a ROS map's unknown read as obstacles): 40 x 30 cells.
  Grid g{40, 30};
  for (int32_t y = 0; y < 30; ++y) {
    for (int32_t x = 0; x < 40; ++x) g.set_blocked(x, y, !(x >= 20 && x < 30 && y >= 10 && y < 16));
  }
  PlanPicture pic;
  pic.map = &g;
  pic.resolution = 0.5;
  pic.origin = {-3.0, 1.0};
  pic.start = {21, 11};
  pic.goal = {28, 14};
  pic.path = {{21, 11}, {28, 14}};
  const std::string path = ::testing::TempDir() + "/gridnav_crop_test.png";
  RenderOptions o;
  o.width_px = 850;
  o.crop = true;
  render_plan(pic, path, o);
  cairo_surface_t* png = cairo_image_surface_create_from_png(path.c_str());
  ASSERT_EQ(cairo_surface_status(png), CAIRO_STATUS_SUCCESS);
  // Cells 19..30 x 9..16 with the margin: 12 x 8 cells, 600 px / 12 = 50 px a cell.
  const double scale = 600.0 / 6.0, map_h = 4.0 * scale;
  EXPECT_EQ(cairo_image_surface_get_height(png), int(std::ceil(map_h + 36 + 48)));
  const double vx = -3.0 + 19 * 0.5, vy = 1.0 + 9 * 0.5;  // the view's corner [m]
  auto px = [&](double x) { return 60.0 + (x - vx) * scale; };
  auto py = [&](double y) { return 36.0 + map_h - (y - vy) * scale; };
  const Pixel margin = at(png, px(vx + 0.25), py(vy + 0.25));  // the blocked cell (19, 9)
  EXPECT_LT(margin.r + margin.g + margin.b, 60);
  const Pixel floor = at(png, px(-3.0 + 25.5 * 0.5), py(1.0 + 10.5 * 0.5));  // free cell (25, 10)
  EXPECT_EQ(floor.r + floor.g + floor.b, 3 * 255);
  const Pixel start = at(png, px(-3.0 + 21.5 * 0.5), py(1.0 + 11.5 * 0.5));
  EXPECT_GT(start.g, 120);
  EXPECT_LT(start.r, 60);
  cairo_surface_destroy(png);
  // Without free cells the whole grid is shown, as without --crop.
  Grid walls{8, 4};
  for (int32_t y = 0; y < 4; ++y) {
    for (int32_t x = 0; x < 8; ++x) walls.set_blocked(x, y, true);
  }
  PlanPicture closed;
  closed.map = &walls;
  render_plan(closed, path, o);
  png = cairo_image_surface_create_from_png(path.c_str());
  EXPECT_EQ(cairo_image_surface_get_height(png), int(std::ceil(4 * (600.0 / 8) + 36 + 48)));
  cairo_surface_destroy(png);
  std::remove(path.c_str());
}

TEST(Render, CroppedTraceKeepsTheRobotsWay) {
  const std::string path = ::testing::TempDir() + "/gridnav_crop_trace_test.png";
  RenderOptions o;
  o.width_px = 700;
  o.crop = true;
  const std::string trace = room_trace();
  render_trace(trace, path, o);  // the room is all free: the crop is the whole room
  cairo_surface_t* png = cairo_image_surface_create_from_png(path.c_str());
  ASSERT_EQ(cairo_surface_status(png), CAIRO_STATUS_SUCCESS);
  const double scale = (700.0 - 60.0 - 190.0) / 20.0;
  EXPECT_EQ(cairo_image_surface_get_height(png), int(std::ceil(10.0 * scale + 36 + 48)));
  cairo_surface_destroy(png);
  // A trace claiming a world too large for a grid is refused before anything is allocated.
  nlohmann::json huge = nlohmann::json::parse(trace);
  huge["world"]["width"] = 1 << 20;
  huge["world"]["height"] = 1 << 20;
  EXPECT_THROW(render_trace(huge.dump(), path, o), std::invalid_argument);
  std::remove(path.c_str());
}

TEST(Render, ChartDrawsEachCurveInItsColourAndRefusesBadPoints) {
  const std::string path = ::testing::TempDir() + "/gridnav_chart_test.png";
  ChartCurve a{"first", {{1.0, 1.0}, {1.01, 0.8}, {1.02, 0.5}}, {"k=0", "", "k=1"}};
  ChartCurve b{"second", {{1.0, 1.0}, {1.05, 0.9}}, {}};
  const ChartPanel left{"length ratio", "nodes", {a, b}}, right{"length ratio", "time", {a, b}};
  RenderOptions o;
  o.width_px = 900;
  o.title = "a chart";
  render_chart({left, right}, path, o);
  cairo_surface_t* png = cairo_image_surface_create_from_png(path.c_str());
  ASSERT_EQ(cairo_surface_status(png), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(png), 900);
  // The panels: 70 px from the left, 80 px apart, the legend's 190 px on the right, from y = 40.
  const double w = (900.0 - 70 - 190 - 80) / 2;
  int red_left = 0, red_right = 0, blue = 0;
  for (int y = 40; y < 340; ++y) {
    for (int x = 71; x < 70 + 2 * w + 80; ++x) {
      const Pixel p = at(png, x, y);
      const bool red = p.r > 180 && p.g < 70 && p.b < 70;
      (x < 70 + w ? red_left : red_right) += red;
      blue += p.b > 180 && p.r < 80 && p.g < 110;
    }
  }
  EXPECT_GT(red_left, 100);  // the first curve in both panels
  EXPECT_GT(red_right, 100);
  EXPECT_GT(blue, 100);  // the second
  cairo_surface_destroy(png);
  std::remove(path.c_str());
  EXPECT_THROW(render_chart({}, path, o), std::invalid_argument);
  ChartCurve bad{"bad", {{1.0, NAN}}, {}};
  EXPECT_THROW(render_chart({{"x", "y", {bad}}}, path, o), std::invalid_argument);
  EXPECT_THROW(render_chart({{"x", "y", std::vector<ChartCurve>(13, a)}}, path, o), std::invalid_argument);
  EXPECT_THROW(render_chart({left}, ::testing::TempDir() + "/x.gif", o), std::invalid_argument);
  EXPECT_FALSE(std::ifstream(path).good());  // a refused chart writes nothing
}

}  // namespace
}  // namespace gridnav::report
