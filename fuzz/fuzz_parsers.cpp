// libFuzzer targets, one per parser, chosen at compile time by GRIDNAV_FUZZ_TARGET_NAME (fuzz/targets.txt).
// A ParseError (for a trace, ROS parameters and merged records also std::invalid_argument, their
// documented error) is the expected answer to bad input; anything else (another exception, a
// crash, a leak, a sanitizer report, UBSan included: -fno-sanitize-recover) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <stdexcept>

#include "gridnav/config/dwa_params.hpp"
#include "gridnav/config/ros_params.hpp"
#include "gridnav/config/scenario.hpp"
#include "gridnav/experiments/campaign.hpp"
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
#if defined(GRIDNAV_FUZZ_TARGET_movingai_map)
    const gridnav::Grid g = parse_movingai_map(text, "fuzz.map");
    (void)g.count_blocked();
#elif defined(GRIDNAV_FUZZ_TARGET_scen)
    (void)parse_scen(text, "fuzz.scen");
#elif defined(GRIDNAV_FUZZ_TARGET_ascii)
    const MapData m = parse_ascii_map(text, "fuzz.txt");
    (void)format_ascii_grid(m.grid);
#elif defined(GRIDNAV_FUZZ_TARGET_npy)
    // With a threshold first (it decodes every dtype's values, floats too), then without.
    const size_t cells = parse_npy_grids(text, "fuzz.npy", 0.5).size();
    if (cells != parse_npy_grids(text, "fuzz.npy").size()) __builtin_trap();
#elif defined(GRIDNAV_FUZZ_TARGET_pgm)
    const GreyImage img = parse_pgm(text, "fuzz.pgm");
    RosMapMeta meta;
    (void)to_occupancy(img, meta, "fuzz.pgm");
#elif defined(GRIDNAV_FUZZ_TARGET_ros_yaml)
    (void)parse_ros_map_yaml(text, "fuzz.yaml");
#elif defined(GRIDNAV_FUZZ_TARGET_dwa_yaml)
    const gridnav::control::DwaParams p = gridnav::config::parse_dwa_params(text, "fuzz.yaml");
    if (!p.robot.footprint.empty()) {  // a polygon the reader accepted: its distances are numbers
      const gridnav::Footprint f = p.robot.outline();
      const double box = gridnav::footprint_box_gap(f, {0.5, -0.25, 0.7}, {1.0, 1.0}, {0.2, 0.3});
      const double disc = gridnav::footprint_disc_gap(f, {0.5, -0.25, 0.7}, {1.0, 1.0}, 0.1);
      if (box != box || disc != disc || !(f.inscribed_radius() > 0.0)) __builtin_trap();
    }
#elif defined(GRIDNAV_FUZZ_TARGET_scenario)
    (void)gridnav::config::parse_scenario(text, "fuzz.yaml");
#elif defined(GRIDNAV_FUZZ_TARGET_mrpb_config)
    (void)parse_mrpb_config(text, "config.txt");
#elif defined(GRIDNAV_FUZZ_TARGET_barn_metadata)
    (void)parse_barn_metadata(text, "metadata.json", 3);
#elif defined(GRIDNAV_FUZZ_TARGET_trace)
    const std::string trace(text);
    (void)gridnav::report::replay_html(trace);
    (void)gridnav::report::mover_encounters(trace);
#elif defined(GRIDNAV_FUZZ_TARGET_png)
    const GreyImage img = parse_png(text, "fuzz.png");
    RosMapMeta meta;
    meta.mode = "scale";
    (void)to_occupancy(img, meta, "fuzz.png");
#elif defined(GRIDNAV_FUZZ_TARGET_ros_params)
    // A move_base / nav2 parameter file over the improved navigator; a result that validates
    // must be one the DWA accepts.
    gridnav::sim::NavigatorParams p;
    gridnav::config::RosParamReport report;
    gridnav::config::apply_ros_params_text(std::string(text), "fuzz.yaml", p, report);
    p.validate();
    (void)p.dwa.robot.outline();
#elif defined(GRIDNAV_FUZZ_TARGET_records)
    // Campaign records (bench --jsonl): what reads must write back the same, and merge.
    const auto records = gridnav::experiments::parse_records(text, "fuzz.jsonl");
    for (const auto& r : records) {
      const std::string line = gridnav::experiments::record_json(r);
      if (gridnav::experiments::record_json(gridnav::experiments::record_from_json(line)) != line)
        __builtin_trap();
    }
    (void)gridnav::experiments::merge_records(records);
#else
#error "define GRIDNAV_FUZZ_TARGET_NAME for a NAME of fuzz/targets.txt"
#endif
  } catch (const ParseError&) {
#if defined(GRIDNAV_FUZZ_TARGET_trace) || defined(GRIDNAV_FUZZ_TARGET_ros_params) || \
    defined(GRIDNAV_FUZZ_TARGET_records)
  } catch (const std::invalid_argument&) {
#endif
  }
  return 0;
}
