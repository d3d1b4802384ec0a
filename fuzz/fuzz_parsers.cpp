// libFuzzer targets, one per parser, chosen at compile time by GRIDNAV_FUZZ_TARGET.
// A ParseError (for a trace: std::invalid_argument, its documented error) is the expected
// answer to bad input; anything else (another exception, a crash, a leak, a sanitizer report,
// UBSan included: -fno-sanitize-recover) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <stdexcept>

#include "gridnav/config/dwa_params.hpp"
#include "gridnav/config/ros_params.hpp"
#include "gridnav/config/scenario.hpp"
#include "gridnav/io/ascii.hpp"
#include "gridnav/io/barn.hpp"
#include "gridnav/io/error.hpp"
#include "gridnav/io/movingai.hpp"
#include "gridnav/io/mrpb.hpp"
#include "gridnav/io/npy.hpp"
#include "gridnav/io/pgm.hpp"
#include "gridnav/io/png.hpp"
#include "gridnav/io/rosmap.hpp"
#include "gridnav/report/encounters.hpp"
#include "gridnav/report/replay.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  using namespace gridnav::io;
  try {
#if GRIDNAV_FUZZ_TARGET == 1
    const gridnav::Grid g = parse_movingai_map(text, "fuzz.map");
    (void)g.count_blocked();
#elif GRIDNAV_FUZZ_TARGET == 2
    (void)parse_scen(text, "fuzz.scen");
#elif GRIDNAV_FUZZ_TARGET == 3
    const MapData m = parse_ascii_map(text, "fuzz.txt");
    (void)format_ascii_grid(m.grid);
#elif GRIDNAV_FUZZ_TARGET == 4
    // With a threshold first (it decodes every dtype's values, floats too), then without.
    const size_t cells = parse_npy_grids(text, "fuzz.npy", 0.5).size();
    if (cells != parse_npy_grids(text, "fuzz.npy").size()) __builtin_trap();
#elif GRIDNAV_FUZZ_TARGET == 5
    const GreyImage img = parse_pgm(text, "fuzz.pgm");
    RosMapMeta meta;
    (void)to_occupancy(img, meta, "fuzz.pgm");
#elif GRIDNAV_FUZZ_TARGET == 6
    (void)parse_ros_map_yaml(text, "fuzz.yaml");
#elif GRIDNAV_FUZZ_TARGET == 7
    const gridnav::control::DwaParams p = gridnav::config::parse_dwa_params(text, "fuzz.yaml");
    if (!p.robot.footprint.empty()) {  // a polygon the reader accepted: its distances are numbers
      const gridnav::Footprint f = p.robot.outline();
      const double box = gridnav::footprint_box_gap(f, {0.5, -0.25, 0.7}, {1.0, 1.0}, {0.2, 0.3});
      const double disc = gridnav::footprint_disc_gap(f, {0.5, -0.25, 0.7}, {1.0, 1.0}, 0.1);
      if (box != box || disc != disc || !(f.inscribed_radius() > 0.0)) __builtin_trap();
    }
#elif GRIDNAV_FUZZ_TARGET == 8
    (void)gridnav::config::parse_scenario(text, "fuzz.yaml");
#elif GRIDNAV_FUZZ_TARGET == 9
    (void)parse_mrpb_config(text, "config.txt");
#elif GRIDNAV_FUZZ_TARGET == 10
    (void)parse_barn_metadata(text, "metadata.json", 3);
#elif GRIDNAV_FUZZ_TARGET == 11
    const std::string trace(text);
    (void)gridnav::report::replay_html(trace);
    (void)gridnav::report::mover_encounters(trace);
#elif GRIDNAV_FUZZ_TARGET == 12
    const GreyImage img = parse_png(text, "fuzz.png");
    RosMapMeta meta;
    meta.mode = "scale";
    (void)to_occupancy(img, meta, "fuzz.png");
#elif GRIDNAV_FUZZ_TARGET == 13
    // A move_base / nav2 parameter file over the improved navigator; a result that validates
    // must be one the DWA accepts.
    gridnav::sim::NavigatorParams p;
    gridnav::config::RosParamReport report;
    gridnav::config::apply_ros_params_text(std::string(text), "fuzz.yaml", p, report);
    p.validate();
    (void)p.dwa.robot.outline();
#else
#error "GRIDNAV_FUZZ_TARGET must be 1..13"
#endif
  } catch (const ParseError&) {
#if GRIDNAV_FUZZ_TARGET == 11 || GRIDNAV_FUZZ_TARGET == 13
  } catch (const std::invalid_argument&) {
#endif
  }
  return 0;
}
