#include "gridnav/report/render.hpp"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "gridnav/report/trace.hpp"
#include "gridnav/sim/episode.hpp"

namespace gridnav::report {
namespace {

// A 20 x 10 m room of 0.5 m cells with a block in its middle; the robot drives round it.
std::string room_trace() {
  io::Scenario s;
  s.name = "room";
  s.world.truth = Grid{40, 20};
  for (int32_t y = 6; y < 14; ++y) {
    for (int32_t x = 18; x < 22; ++x) s.world.truth.set_blocked(x, y, true);
  }
  s.world.known = s.world.truth;
  s.world.resolution = 0.5;
  s.episode = {{2.0, 5.0, 0.0}, {18.0, 5.0}, 120.0, 0.5, true};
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
  const Pixel start = at(png, px(2.0), py(5.0));   // the start marker, green
  EXPECT_GT(start.g, 120);
  EXPECT_LT(start.r, 60);
  const Pixel goal = at(png, px(18.0), py(5.0));   // the goal marker, blue
  EXPECT_GT(goal.b, 150);
  EXPECT_LT(goal.r, 80);
  const Pixel free = at(png, px(18.0), py(9.0));   // empty floor far from the route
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

}  // namespace
}  // namespace gridnav::report
