// ASCII grids, .npy arrays, PGM images, ROS map YAML, and load_map's dispatch.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "../support/test_maps.hpp"
#include "error_of.hpp"
#include "gridnav/io/ascii.hpp"
#include "gridnav/io/file.hpp"
#include "gridnav/io/mrpb.hpp"
#include "gridnav/io/npy.hpp"
#include "gridnav/io/pgm.hpp"
#include "gridnav/io/png.hpp"
#include "gridnav/io/rosmap.hpp"

namespace gridnav::io {
namespace {

namespace fs = std::filesystem;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

/// A fresh directory under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() /
            ("gridnav-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter_++));
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  void write(const std::string& name, const std::string& content) const {
    std::ofstream(file(name), std::ios::binary) << content;
  }

 private:
  static inline int counter_ = 0;
  fs::path path_;
};

// ---------------------------------------------------------------- ASCII

TEST(Ascii, RoundTripsRandomGrids) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 30; ++i) {
    const Grid g = test::random_grid(rng, 1 + i * 3, 1 + i, 0.3);
    const MapData m = parse_ascii_map(format_ascii_grid(g), "g.txt");
    EXPECT_EQ(m.grid, g);
  }
}

TEST(Ascii, MarkersCommentsAndCrlf) {
  const MapData m = parse_ascii_map("; a comment\r\n#S..\r\n..#G\r\n", "g.txt");
  ASSERT_EQ(m.grid.width(), 4);
  ASSERT_EQ(m.grid.height(), 2);
  EXPECT_TRUE(m.grid.blocked(0, 1));
  EXPECT_TRUE(m.grid.blocked(2, 0));
  ASSERT_TRUE(m.start && m.goal);
  EXPECT_EQ(*m.start, (Cell{1, 1}));
  EXPECT_EQ(*m.goal, (Cell{3, 0}));
}

TEST(Ascii, ClearErrors) {
  EXPECT_EQ(error_of([] { parse_ascii_map("", "g.txt"); }), "g.txt: no grid rows ('#' and '.') in the file");
  EXPECT_TRUE(contains(error_of([] { parse_ascii_map("...\n..\n", "g.txt"); }),
                       "g.txt:2: row has 2 cells, expected 3"));
  EXPECT_TRUE(contains(error_of([] { parse_ascii_map("..\n.x\n", "g.txt"); }),
                       "g.txt:2: unknown cell 'x' at column 2"));
  EXPECT_TRUE(
      contains(error_of([] { parse_ascii_map("S.\n.S\n", "g.txt"); }), "g.txt:2: a second 'S' marker"));
  EXPECT_TRUE(contains(error_of([] { parse_ascii_map("..\n\n..\n", "g.txt"); }),
                       "g.txt:3: expected the end of the grid"));
}

TEST(Ascii, WritesAndReadsFiles) {
  TempDir dir;
  const Grid g = test::grid_from_rows({"#..", "..#"});
  write_ascii_map(dir.file("m.txt"), g);
  EXPECT_EQ(load_map(dir.file("m.txt")).grid, g);
}

// ---------------------------------------------------------------- .npy

std::string npy(const std::string& dict, const std::string& data, int version = 1) {
  std::string header = dict;
  const size_t prefix = version == 1 ? 10 : 12;
  while ((prefix + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::string out = "\x93NUMPY";
  out += char(version);
  out += char(0);
  const size_t n = header.size();
  out += char(n & 0xff);
  out += char((n >> 8) & 0xff);
  if (version != 1) {
    out += char(0);
    out += char(0);
  }
  return out + header + data;
}

TEST(Npy, DtypesOrdersAndFlip) {
  // 2 x 3, row 0 = (1 0 0), row 1 = (0 0 7).
  const std::string u1("\x01\x00\x00\x00\x00\x07", 6);
  const Grid a =
      parse_npy_grids(npy("{'descr': '|u1', 'fortran_order': False, 'shape': (2, 3), }", u1), "a")[0];
  ASSERT_EQ(a.width(), 3);
  ASSERT_EQ(a.height(), 2);
  EXPECT_TRUE(a.blocked(0, 1));  // row 0 is the top
  EXPECT_TRUE(a.blocked(2, 0));
  EXPECT_EQ(a.count_blocked(), 2);
  std::string i8(48, '\0');
  i8[0] = 1;          // (0,0) little-endian 1
  i8[5 * 8 + 7] = 1;  // (1,2) with only the high byte set
  EXPECT_EQ(parse_npy_grids(npy("{'descr': '<i8', 'fortran_order': False, 'shape': (2, 3), }", i8), "b")[0],
            a);
  std::string be(12, '\0');
  be[1] = 1;
  be[11] = 7;
  EXPECT_EQ(parse_npy_grids(npy("{'descr': '>u2', 'fortran_order': False, 'shape': (2, 3)}", be), "c")[0], a);
  // Fortran order: column-major (0,0) (1,0) (0,1) (1,1) (0,2) (1,2).
  const std::string f("\x01\x00\x00\x00\x00\x01", 6);
  EXPECT_EQ(parse_npy_grids(npy("{'descr': '|b1', 'fortran_order': True, 'shape': (2, 3), }", f), "d")[0], a);
  EXPECT_EQ(
      parse_npy_grids(npy("{'descr': '|u1', 'fortran_order': False, 'shape': (2, 3), }", u1, 2), "e")[0], a);
}

// The bytes of doubles (little-endian, as numpy writes them on these machines) and of big-endian
// floats.
std::string f8(std::initializer_list<double> values) {
  std::string out;
  for (const double v : values) out.append(reinterpret_cast<const char*>(&v), 8);
  return out;
}

TEST(Npy, ThresholdsFloatsAndSignedValues) {
  // 2 x 3 occupancy probabilities: row 0 = (0.9 0.1 0.65), row 1 = (0 0.2 0.7).
  const std::string d = "{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), }";
  const Grid g = parse_npy_grids(npy(d, f8({0.9, 0.1, 0.65, 0.0, 0.2, 0.7})), "p.npy", 0.65)[0];
  EXPECT_TRUE(g.blocked(0, 1) && g.blocked(2, 1) && g.blocked(2, 0));  // at or above 0.65
  EXPECT_EQ(g.count_blocked(), 3);
  std::string be4(6 * 4, '\0');  // big-endian float32: 1.0 is 3f 80 00 00, at (0,0) and (1,1)
  for (const int i : {0, 4}) be4[size_t(i) * 4] = '\x3f', be4[size_t(i) * 4 + 1] = '\x80';
  const Grid b = parse_npy_grids(npy("{'descr': '>f4', 'fortran_order': False, 'shape': (2, 3), }", be4),
                                 "b.npy", 0.5)[0];
  EXPECT_TRUE(b.blocked(0, 1) && b.blocked(1, 0));
  EXPECT_EQ(b.count_blocked(), 2);
  // Signed integers with a threshold: -1 (ROS's unknown) is below 50, 100 at or above it.
  const std::string i1("\xff\x64\x32\x00\x31\x00", 6);
  const Grid s8 = parse_npy_grids(npy("{'descr': '|i1', 'fortran_order': False, 'shape': (2, 3), }", i1),
                                  "i.npy", 50.0)[0];
  EXPECT_TRUE(s8.blocked(1, 1) && s8.blocked(2, 1));
  EXPECT_EQ(s8.count_blocked(), 2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(contains(error_of([&] {
                         parse_npy_grids(npy(d, f8({0, 0, 0, 0, nan, 0})), "n.npy", 0.5);
                       }),
                       "n.npy: npy value at row 1, column 1 is NaN"));
  EXPECT_TRUE(contains(error_of([&] {
                         parse_npy_grids(npy(d, f8({0, 0, 0, 0, 0, 0})), "n.npy", nan);
                       }),
                       "threshold must be a finite number"));
}

TEST(Npy, StacksOfGrids) {
  std::string data(2 * 2 * 2, '\0');
  data[0] = 1;  // grid 0 (0,0)
  data[7] = 1;  // grid 1 (1,1)
  const auto grids =
      parse_npy_grids(npy("{'descr': '|u1', 'fortran_order': False, 'shape': (2, 2, 2), }", data), "s");
  ASSERT_EQ(grids.size(), 2u);
  EXPECT_TRUE(grids[0].blocked(0, 1));
  EXPECT_TRUE(grids[1].blocked(1, 0));
  EXPECT_EQ(grids[0].count_blocked() + grids[1].count_blocked(), 2);
}

TEST(Npy, ClearErrors) {
  const std::string d = "{'descr': '|u1', 'fortran_order': False, 'shape': (2, 3), }";
  EXPECT_TRUE(
      contains(error_of([] { parse_npy_grids("PK\x03\x04........", "x.npy"); }), "x.npy: not a .npy file"));
  EXPECT_TRUE(contains(error_of([&] { parse_npy_grids(npy(d, "\x01\x02"), "x.npy"); }),
                       "npy data holds 2 bytes, the shape needs 1 x 6"));
  EXPECT_TRUE(contains(error_of([&] { parse_npy_grids(npy(d, std::string(7, '\0')), "x.npy"); }),
                       "npy data holds 7 bytes"));
  EXPECT_TRUE(contains(error_of([] {
                         parse_npy_grids(npy("{'descr': '<f8', 'fortran_order': False, 'shape': (1, 1), }",
                                             std::string(8, '\0')),
                                         "x.npy");
                       }),
                       "x.npy: npy array of floats: give a threshold"));
  EXPECT_TRUE(contains(error_of([] {
                         parse_npy_grids(npy("{'descr': '<f2', 'fortran_order': False, 'shape': (1, 1), }",
                                             std::string(2, '\0')),
                                         "x.npy", 0.5);
                       }),
                       "npy dtype '<f2' is not supported"));
  EXPECT_TRUE(contains(
      error_of([] {
        parse_npy_grids(npy("{'descr': '|u1', 'fortran_order': False, 'shape': (4,), }", "abcd"), "x.npy");
      }),
      "npy array has 1 dimensions"));
  // A shape of 10^9 cells, or a stack of 10^12 grids, with a few bytes of data: no allocation.
  EXPECT_TRUE(contains(error_of([] {
                         parse_npy_grids(
                             npy("{'descr': '|u1', 'fortran_order': False, 'shape': (31623, 31623), }", "ab"),
                             "x.npy");
                       }),
                       "is outside 1..32768 a side"));
  EXPECT_TRUE(contains(error_of([] {
                         parse_npy_grids(
                             npy("{'descr': '|u1', 'fortran_order': False, 'shape': (1000000000000, 2, 2), }",
                                 "abcd"),
                             "x.npy");
                       }),
                       "npy data holds 4 bytes"));
  EXPECT_TRUE(contains(
      error_of([] {
        parse_npy_grids(npy("{'descr': '|b1', 'fortran_order': False, 'shape': (1, 1), }", "\x05"), "x.npy");
      }),
      "not 0 or 1"));
  std::string truncated = npy(d, "");
  truncated.resize(20);
  EXPECT_TRUE(contains(error_of([&] { parse_npy_grids(truncated, "x.npy"); }), "truncated .npy header"));
}

TEST(Npy, ReadsTheBarnFixtures) {
  const MapData m = read_npy_map(GRIDNAV_TEST_DATA "/barn/grid_0.npy");
  EXPECT_EQ(m.grid.width(), 30);
  EXPECT_EQ(m.grid.height(), 30);
  EXPECT_EQ(m.grid.count_blocked(), 113);                               // numpy: grid_0.npy.sum()
  for (int32_t x = 0; x < 30; ++x) EXPECT_TRUE(m.grid.blocked(x, 29));  // file row 0: a wall
  const Grid c = read_npy_map(GRIDNAV_TEST_DATA "/barn/cspace_0.npy").grid;
  for (int32_t y = 0; y < 30; ++y) {
    for (int32_t x = 0; x < 30; ++x) {
      if (m.grid.blocked(x, y)) {
        EXPECT_TRUE(c.blocked(x, y));  // the c-space contains the grid
      }
    }
  }
}

// ---------------------------------------------------------------- PGM

TEST(Pgm, BinaryPlainAndSixteenBit) {
  const GreyImage a = parse_pgm(
      std::string("P5\n# comment\n3 2\n255\n") + std::string("\x00\x10\xff\x01\x02\x03", 6), "a.pgm");
  ASSERT_EQ(a.width, 3);
  ASSERT_EQ(a.height, 2);
  EXPECT_EQ(a.at(1, 0), 0x10);
  EXPECT_EQ(a.at(2, 0), 255);
  const GreyImage b = parse_pgm("P2\n3 2\n255\n0 16 255\n1 2 3\n", "b.pgm");
  EXPECT_EQ(a.pixels, b.pixels);
  const GreyImage c = parse_pgm(std::string("P5 1 2 1000\n") + std::string("\x03\xe8\x00\x07", 4), "c.pgm");
  EXPECT_EQ(c.pixels, (std::vector<uint16_t>{1000, 7}));
  EXPECT_EQ(parse_pgm(format_pgm(a), "d.pgm").pixels, a.pixels);
}

TEST(Pgm, ClearErrors) {
  EXPECT_TRUE(contains(error_of([] { parse_pgm("P6\n1 1\n255\n...", "x.pgm"); }),
                       "x.pgm:1: not a PGM image (expected the magic P5 or P2, got 'P6')"));
  EXPECT_TRUE(contains(error_of([] { parse_pgm("P5\n4 4\n255\nabc", "x.pgm"); }),
                       "truncated P5 raster: 16 pixels of 1 bytes expected, 3 bytes present"));
  EXPECT_TRUE(contains(error_of([] { parse_pgm("P2\n2 1\n10\n3 11\n", "x.pgm"); }),
                       "x.pgm:4: a pixel value 11 is outside 0..10"));
  EXPECT_TRUE(contains(error_of([] { parse_pgm("P2\n2 2\n10\n3 1 2\n", "x.pgm"); }),
                       "expected a pixel value, got the end of the file"));
  EXPECT_TRUE(contains(error_of([] { parse_pgm("P5\n100000 100000\n255\n", "x.pgm"); }),
                       "the width 100000 is outside 1..32768"));
  EXPECT_TRUE(contains(error_of([] { parse_pgm("P5\n30000 30000\n255\n", "x.pgm"); }), "too large"));
  EXPECT_TRUE(
      contains(error_of([] { parse_pgm("P2\n20000 10000\n255\n1 2\n", "x.pgm"); }), "truncated P2 raster"));
}

// ---------------------------------------------------------------- ROS map YAML

const char* kYaml =
    "image: m.pgm\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\n"
    "occupied_thresh: 0.65\nfree_thresh: 0.196\n";

TEST(RosMap, TrinaryScaleRawAndNegate) {
  GreyImage img;
  img.width = 4;
  img.height = 1;
  img.pixels = {0, 254, 205, 100};
  RosMapMeta meta = parse_ros_map_yaml(kYaml, "m.yaml");
  EXPECT_EQ(meta.image, "m.pgm");
  EXPECT_DOUBLE_EQ(meta.resolution, 0.5);
  EXPECT_DOUBLE_EQ(meta.origin.x, -1.0);
  EXPECT_EQ(meta.mode, "trinary");
  OccupancyGrid o = to_occupancy(img, meta, "m.pgm");
  // p = (255 - x) / 255: 1, 0.004, 0.196 (unknown: not below free_thresh), 0.608 (between).
  EXPECT_EQ(o.data, (std::vector<int8_t>{100, 0, -1, -1}));
  meta.mode = "scale";
  o = to_occupancy(img, meta, "m.pgm");
  EXPECT_EQ(o.data[0], 100);
  EXPECT_EQ(o.data[1], 0);
  EXPECT_GT(o.data[3], 0);
  EXPECT_LT(o.data[3], 100);
  meta.mode = "raw";
  o = to_occupancy(img, meta, "m.pgm");
  EXPECT_EQ(o.data, (std::vector<int8_t>{0, -1, -1, 100}));
  meta.mode = "trinary";
  meta.negate = true;
  o = to_occupancy(img, meta, "m.pgm");
  EXPECT_EQ(o.data[0], 0);
  EXPECT_EQ(o.data[1], 100);
}

TEST(RosMap, ClearErrors) {
  auto err = [](const std::string& yaml) { return error_of([&] { parse_ros_map_yaml(yaml, "m.yaml"); }); };
  EXPECT_TRUE(contains(err("resolution: 0.5\n"), "m.yaml: missing key 'image'"));
  EXPECT_TRUE(contains(err("image: m.pgm\nresolution: .nan\norigin: [0,0,0]\nnegate: 0\n"
                           "occupied_thresh: 0.65\nfree_thresh: 0.2\n"),
                       "m.yaml:2: 'resolution' must be a finite number"));
  EXPECT_TRUE(contains(err("image: m.pgm\nresolution: -1\norigin: [0,0,0]\nnegate: 0\n"
                           "occupied_thresh: 0.65\nfree_thresh: 0.2\n"),
                       "m.yaml:2: 'resolution' must be > 0"));
  EXPECT_TRUE(contains(err("image: m.pgm\nresolution: 1\norigin: [0,0]\nnegate: 0\n"
                           "occupied_thresh: 0.65\nfree_thresh: 0.2\n"),
                       "m.yaml:3: 'origin' must be a list [x, y, yaw]"));
  EXPECT_TRUE(contains(err("image: m.pgm\nresolution: 1\norigin: [0,0,0]\nnegate: 0\n"
                           "occupied_thresh: 0.1\nfree_thresh: 0.2\n"),
                       "free_thresh < occupied_thresh"));
  EXPECT_TRUE(contains(err("image: m.pgm\nresolution: 1\norigin: [0,0,0]\nnegate: 2\n"
                           "occupied_thresh: 0.65\nfree_thresh: 0.2\n"),
                       "m.yaml:4: 'negate' must be 0 or 1"));
  EXPECT_TRUE(contains(err(std::string(kYaml) + "mode: fancy\n"), "m.yaml:7: 'mode' must be"));
  EXPECT_TRUE(contains(err("image: [unclosed\n"), "m.yaml:2: invalid YAML"));
}

TEST(RosMap, MissingImageIsNamed) {
  TempDir dir;
  dir.write("m.yaml", kYaml);
  const std::string e = error_of([&] { read_ros_map(dir.file("m.yaml")); });
  EXPECT_TRUE(contains(e, "names the image 'm.pgm', which cannot be opened")) << e;
}

TEST(RosMap, WriteThenReadKeepsGridAndGeometry) {
  TempDir dir;
  std::mt19937_64 rng(4);
  const Grid g = test::random_grid(rng, 23, 17, 0.3);
  write_ros_map(dir.file("out"), to_occupancy(g, 0.05, {1.5, -2.25, 0.0}));
  const MapData m = load_map(dir.file("out.yaml"));
  EXPECT_EQ(m.format, MapFormat::RosYaml);
  EXPECT_EQ(m.grid, g);
  EXPECT_DOUBLE_EQ(m.resolution, 0.05);
  EXPECT_DOUBLE_EQ(m.origin.x, 1.5);
  EXPECT_DOUBLE_EQ(m.origin.y, -2.25);
}

TEST(MrpbConfig, ReadsTheCasesAndNamesBadLines) {
  TempDir d;
  d.write("config.txt",
          "# Test 1\n<arg name=\"initial_pose_x\" default=\"3.395\"/>\n<arg name=\"initial_pose_y\" "
          "default=\"6.140\"/>\n<arg  name = \"initial_pose_a\"   default=\"0.0\" />\n\n"
          "<arg name=\"goal_pose_x\" default=\"-4.187\"/>\n<arg name=\"goal_pose_y\" default=\"-3.091\"/>\n"
          "<arg name=\"goal_pose_a\" default=\"-3.140\"/>\n<arg name=\"map\" default=\"room\"/>\n");
  const std::vector<MrpbCase> cases = read_mrpb_config(d.file("config.txt"));
  ASSERT_EQ(cases.size(), 1u);
  EXPECT_DOUBLE_EQ(cases[0].start.x, 3.395);
  EXPECT_DOUBLE_EQ(cases[0].start.y, 6.140);
  EXPECT_DOUBLE_EQ(cases[0].goal.x, -4.187);
  EXPECT_DOUBLE_EQ(cases[0].goal.y, -3.091);
  d.write("bad.txt", "# Test 1\n<arg name=\"initial_pose_x\" default=\"3.3.9\"/>\n");
  EXPECT_EQ(error_of([&] { read_mrpb_config(d.file("bad.txt")); }),
            d.file("bad.txt") + ":2: 'initial_pose_x' must be a number");
  // One 50 KB line (std::regex overflowed the stack on it): 10^50000 is not a double.
  d.write("long.txt",
          "# Test 1\n<arg name=\"initial_pose_x\" default=\"" + std::string(50000, '1') + "\"/>\n");
  EXPECT_EQ(error_of([&] { read_mrpb_config(d.file("long.txt")); }),
            d.file("long.txt") + ":2: 'initial_pose_x' must be a number");
  // No case at all (a 50 KB line that is no argument): not a suite of nothing, reported as run.
  d.write("none.txt", "# Test 1\n<arg name=\"" + std::string(50000, 'x') + "\n");
  EXPECT_NE(error_of([&] { read_mrpb_config(d.file("none.txt")); }).find("none.txt: no test case"),
            std::string::npos);
}

TEST(InputFiles, OnlyRegularFilesAreRead) {
  // A FIFO blocked the open, /dev/zero was read to 2 GiB, a directory read as empty.
  EXPECT_EQ(error_of([] { read_text_file("/dev/zero", 1 << 20); }),
            "/dev/zero: is not a regular file (a pipe or a device)");
  EXPECT_EQ(error_of([] { read_text_file("/tmp", 1 << 20); }), "/tmp: is a directory, not a file");
  TempDir d;
  d.write("big.txt", std::string(2000, 'x'));
  EXPECT_EQ(error_of([&] { read_text_file(d.file("big.txt"), 1000); }),
            d.file("big.txt") + ": file is larger than 1000 bytes");
  EXPECT_EQ(read_text_file(d.file("big.txt"), 2000).size(), 2000u);
}

TEST(RosMap, ReadsAnMrpbMap) {
  const std::string yaml = GRIDNAV_SHARED_DATA "/mrpb/move_base_benchmark/map10cm/room02/map.yaml";
  if (!fs::exists(yaml)) GTEST_SKIP() << "shared data not found at " << yaml;
  const OccupancyGrid o = read_ros_map(yaml);
  ASSERT_EQ(o.width, 380);
  ASSERT_EQ(o.height, 380);
  EXPECT_DOUBLE_EQ(o.resolution, 0.1);
  EXPECT_DOUBLE_EQ(o.origin.x, -19.0);
  int64_t occupied = 0, free_cells = 0, unknown = 0;
  for (const int8_t v : o.data) {
    occupied += v == 100;
    free_cells += v == 0;
    unknown += v == -1;
  }
  // Counted with numpy from the PGM raster: 2135 pixels 0, 141466 pixels 254, 799 pixels 205.
  EXPECT_EQ(occupied, 2135);
  EXPECT_EQ(free_cells, 141466);
  EXPECT_EQ(unknown, 799);
}

TEST(LoadMap, DispatchesOnTheExtension) {
  TempDir dir;
  dir.write("a.map", "type octile\nheight 1\nwidth 2\nmap\n.@\n");
  dir.write("a.txt", ".#\n");
  EXPECT_EQ(load_map(dir.file("a.map")).format, MapFormat::MovingAi);
  EXPECT_EQ(load_map(dir.file("a.txt")).grid, load_map(dir.file("a.map")).grid);
  EXPECT_EQ(load_map(GRIDNAV_TEST_DATA "/barn/grid_0.npy").format, MapFormat::Npy);
  EXPECT_THROW(load_map(dir.file("none.yaml")), ParseError);
}

TEST(LoadMap, ResolutionOriginAndThresholdForMapsWithout) {
  TempDir dir;
  dir.write("a.map", "type octile\nheight 1\nwidth 2\nmap\n.@\n");
  MapLoadOptions o;
  o.resolution = 0.15;
  o.origin = Point2D{-1.0, 2.5};
  const MapData m = load_map(dir.file("a.map"), o);
  EXPECT_TRUE(m.has_resolution);
  EXPECT_DOUBLE_EQ(m.resolution, 0.15);
  EXPECT_DOUBLE_EQ(m.origin.x, -1.0);
  EXPECT_DOUBLE_EQ(m.origin.y, 2.5);
  EXPECT_FALSE(load_map(dir.file("a.map")).has_resolution);
  // A ROS YAML gives its own; a threshold is for .npy; nonsense values are refused.
  const std::string ros = std::string(GRIDNAV_TEST_DATA) + "/png/room_rgba.yaml";
  EXPECT_TRUE(contains(error_of([&] { load_map(ros, o); }), "its YAML gives the resolution"));
  MapLoadOptions t;
  t.threshold = 0.5;
  EXPECT_TRUE(
      contains(error_of([&] { load_map(dir.file("a.map"), t); }), "a threshold is for .npy maps only"));
  EXPECT_EQ(load_map(GRIDNAV_TEST_DATA "/barn/grid_0.npy", t).grid,
            load_map(GRIDNAV_TEST_DATA "/barn/grid_0.npy").grid);
  for (const double bad : {0.0, -1.0, std::nan("")}) {
    MapLoadOptions r;
    r.resolution = bad;
    EXPECT_THROW(load_map(dir.file("a.map"), r), std::invalid_argument);
  }
}

}  // namespace
}  // namespace gridnav::io

namespace gridnav::io {
namespace {

std::string fixture_bytes(const std::string& name) {
  return read_text_file(std::string(GRIDNAV_TEST_DATA) + "/png/" + name, 1 << 20);
}

// PNG maps as map_server reads them: grey = the channels' mean, thresholds as for PGM, and a pixel
// that is not fully opaque unknown (tests/data/png/make_png.py writes the fixtures).
TEST(PngMap, GreyAndAlphaAsMapServerReadsThem) {
  const GreyImage grey = parse_png(fixture_bytes("room_gray.png"), "room_gray.png");
  ASSERT_EQ(grey.width, 6);
  ASSERT_EQ(grey.height, 4);
  EXPECT_EQ(grey.at(2, 1), 128);
  RosMapMeta meta;
  const OccupancyGrid g = to_occupancy(grey, meta, "room_gray.png");
  EXPECT_EQ(g.at(0, 3), 100);  // the black top row
  EXPECT_EQ(g.at(0, 2), 0);
  EXPECT_EQ(g.at(2, 2), -1);  // grey 128 is between the thresholds: unknown in trinary mode
  const OccupancyGrid rgba = to_occupancy(parse_png(fixture_bytes("room_rgba.png"), "r.png"), meta, "r.png");
  EXPECT_EQ(rgba.at(5, 1), -1);  // transparent
  EXPECT_EQ(rgba.at(4, 1), 0);
  const MapData m = load_map(std::string(GRIDNAV_TEST_DATA) + "/png/room_rgba.yaml");
  EXPECT_EQ(m.resolution, 0.5);
  EXPECT_TRUE(m.grid.blocked(5, 1));  // unknown is blocked in load_map's view
}

TEST(PngMap, BadBytesAreParseErrorsNamingTheFile) {
  std::string png = fixture_bytes("room_gray.png");
  std::string bad_crc = png;
  bad_crc[29] = char(bad_crc[29] ^ 0x55);  // inside IHDR's CRC
  EXPECT_NE(error_of([&] { parse_png(bad_crc, "m.png"); }).find("m.png: bad PNG"), std::string::npos);
  EXPECT_NE(error_of([&] { parse_png(png.substr(0, 40), "m.png"); }).find("m.png: bad PNG"),
            std::string::npos);
  EXPECT_NE(error_of([] { parse_png("P5 not a png", "m.png"); }).find("no PNG signature"), std::string::npos);
}

}  // namespace
}  // namespace gridnav::io
