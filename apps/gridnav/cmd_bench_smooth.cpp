// gridnav bench smooth: B-spline smoothing of every jump-point path of the Moving AI sets and of
// every BARN world, with the clearance checked again independently on a dense sampling.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "campaign.hpp"
#include "commands.hpp"
#include "common.hpp"
#include "gridnav/core/distance_field.hpp"
#include "gridnav/experiments/movingai.hpp"
#include "gridnav/experiments/smoothing.hpp"
#include "gridnav/io/barn.hpp"
#include "gridnav/io/error.hpp"
#include "gridnav/io/movingai.hpp"
#include "gridnav/io/npy.hpp"
#include "gridnav/smooth/bspline.hpp"
#include "gridnav/smooth/smoother.hpp"
#include "suites.hpp"

namespace gridnav::app {
namespace {

namespace fs = std::filesystem;

std::string smooth_digest(const std::string& planner, double radius_cells) {
  return experiments::hex_digest(fmt::format("planner={}\nradius_cells={:.17g}\n", planner, radius_cells));
}

struct SmoothArgs {
  std::string data = "../shared/data";
  std::string planner = "jps-improved";
  int64_t every = 1;
  bool json = false;
  CampaignFlags campaign;  // --jsonl (one record a path), --shard, --resume
};

using experiments::Record;
using experiments::SmoothTally;

void print(const SmoothTally& t, bool json) {
  if (json) {
    fmt::print("{}\n", smooth_tally_json(t).dump());
    return;
  }
  fmt::print("{:<28} {:>7} {:>6} {:>10} {:>9} {:>9} {:>12} {:>12} {:>11} {:>14}\n", t.suite, t.paths,
             fmt::format("{:.3f}", t.radius_cells), t.violations, t.fallbacks, t.repaired,
             fmt::format("{:+.3f}%", 100 * SmoothTally::quantile(t.increase, 0.5)),
             fmt::format("{:+.3f}%", 100 * SmoothTally::quantile(t.increase, 1.0)),
             fmt::format("{:.4f}", t.least_margin),
             fmt::format("{:.3f}", SmoothTally::quantile(t.curvature, 0.5)));
}

/// One path smoothed and judged, as the campaign hooks ask: left out when another shard's or
/// recorded, recorded when it is made. Returns whether it was made.
bool smooth_one(Record& r, size_t k, const experiments::CampaignHooks& hooks,
                const std::function<experiments::SmoothOutcome()>& make) {
  if (!hooks.shard.has(k) || (hooks.recorded && hooks.recorded(r.key))) return false;
  r.smooth = make();
  if (hooks.on_record) hooks.on_record(r);
  return true;
}

// Every every-th query of each .scen file under `movingai` (each file's row printed as it ends),
// smoothed for a point robot; the total.
SmoothTally smooth_movingai(const SmoothArgs& a, const fs::path& movingai,
                            const experiments::CampaignHooks& hooks) {
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(movingai)) {
    if (e.path().extension() == ".scen") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  SmoothTally total;
  total.suite = "movingai (all files)";
  // A point robot: the curve must keep more than sqrt(2)/2 cell from blocked cell centres,
  // i.e. never enter a blocked cell (the polyline keeps at least 1 cell).
  total.radius_cells = std::sqrt(0.5) + 1e-9;
  for (const std::string& file : files) {
    const auto queries = io::read_scen(file);
    if (queries.empty()) continue;
    const Grid grid = io::read_movingai_map(experiments::find_map(file, queries)).grid;
    const ClearanceMap map(grid, 1.0);
    auto planner = plan::make_planner(a.planner, grid);
    smooth::SmoothOptions o;
    o.radius = total.radius_cells;
    SmoothTally t;
    t.suite = fs::path(file).stem().stem().string();
    t.radius_cells = total.radius_cells;
    Record r;
    r.key = {"smooth-movingai", t.suite, a.planner, 0, 0, smooth_digest(a.planner, t.radius_cells)};
    for (size_t i = 0, k = 0; i < queries.size(); i += size_t(a.every), ++k) {
      r.key.index = size_t(queries[i].line);
      const bool made = smooth_one(r, k, hooks, [&] {
        const Cell s = io::from_movingai(queries[i].start, grid.height());
        const Cell g = io::from_movingai(queries[i].goal, grid.height());
        const plan::PlanResult p = planner->plan({s, g, {}, {}});
        experiments::SmoothOutcome out;
        out.no_path = !p.ok();
        out.radius_cells = t.radius_cells;
        return p.ok() ? experiments::smooth_outcome(smooth::smooth_path(p.waypoints, map, o), map,
                                                    t.radius_cells)
                      : out;
      });
      if (!made) continue;
      t.add(*r.smooth);
      total.add(*r.smooth);
    }
    print(t, a.json);
    std::fflush(stdout);
  }
  return total;
}

// Every BARN world's path, smoothed for the Jackal's c-space radius.
SmoothTally smooth_barn(const SmoothArgs& a, const fs::path& barn, const experiments::CampaignHooks& hooks) {
  const io::BarnData data =
      io::read_barn(barn.string(), (fs::path(a.data) / "barn" / "metadata.json").string());
  const std::vector<Grid>& grids = data.fields;
  SmoothTally t;
  t.suite = "barn (300 worlds)";
  t.radius_cells = 2.0;  // the Jackal c-space radius, 0.30 m at 0.15 m cells
  Record r;
  r.key = {"smooth-barn", t.suite, a.planner, 0, 0, smooth_digest(a.planner, t.radius_cells)};
  for (size_t w = 0; w < grids.size(); ++w) {
    r.key.index = w;
    const bool made = smooth_one(r, w, hooks, [&] {
      const Grid planning = inflate(grids[w], t.radius_cells);
      const int32_t h = grids[w].height();
      const io::BarnMeta& m = data.meta[w];
      const Cell s{m.start_col, h - 1 - m.start_row};
      const Cell g{m.goal_col, h - 1 - m.goal_row};
      const plan::PlanResult p = plan::make_planner(a.planner, planning)->plan({s, g, {}, {}});
      experiments::SmoothOutcome out;
      out.no_path = !p.ok();
      out.radius_cells = t.radius_cells;
      if (!p.ok()) return out;
      const ClearanceMap map(grids[w], 0.15);
      smooth::SmoothOptions o;
      o.radius = t.radius_cells * 0.15;
      return experiments::smooth_outcome(smooth::smooth_path(p.waypoints, map, o), map, t.radius_cells);
    });
    if (made) t.add(*r.smooth);
  }
  return t;
}

int run_smooth(const SmoothArgs& a) {
  if (a.every < 1) throw std::invalid_argument("--every must be >= 1");
  const fs::path movingai = fs::path(a.data) / "movingai";
  const fs::path barn = fs::path(a.data) / "barn" / "all_300_grids.npy";
  if (!fs::is_directory(movingai) && !fs::exists(barn)) {
    throw std::invalid_argument("no movingai/ or barn/ under --data " + a.data);
  }
  if (!a.json) {
    fmt::print("{:<28} {:>7} {:>6} {:>10} {:>9} {:>9} {:>12} {:>12} {:>11} {:>14}\n", "suite", "paths",
               "radius", "violations", "fallback", "repaired", "median_incr", "max_incr", "margin",
               "median_max_k");
  }
  CampaignOutput campaign(a.campaign);
  experiments::CampaignHooks hooks;
  campaign.attach(hooks);
  std::vector<SmoothTally> all;
  if (fs::is_directory(movingai)) all.push_back(smooth_movingai(a, movingai, hooks));
  if (fs::exists(barn)) all.push_back(smooth_barn(a, barn, hooks));
  campaign.finish();
  if (!a.json) fmt::print("\n");
  int64_t violations = 0;
  for (const SmoothTally& t : all) {
    print(t, a.json);
    violations += t.violations;
  }
  if (!a.json) {
    fmt::print(
        "\nradius and margin in cells; margin = least dense-checked clearance - radius; "
        "max_k = max |curvature| [1/cell]\n");
  }
  print_campaign_note(campaign.summary_note());
  return violations == 0 ? kExitOk : kExitNoAnswer;
}

}  // namespace

nlohmann::json smooth_tally_json(const SmoothTally& t) {
  nlohmann::json j;
  j["suite"] = t.suite;
  j["radius_cells"] = t.radius_cells;
  j["paths"] = t.paths;
  j["violations"] = t.violations;
  j["fallbacks"] = t.fallbacks;
  j["repaired"] = t.repaired;
  j["least_margin_cells"] = t.least_margin;
  j["median_increase"] = SmoothTally::quantile(t.increase, 0.5);
  j["max_increase"] = SmoothTally::quantile(t.increase, 1.0);
  j["median_max_curvature"] = SmoothTally::quantile(t.curvature, 0.5);
  return j;
}

void add_bench_smooth_command(CLI::App& bench, Action& run) {
  auto args = std::make_shared<SmoothArgs>();
  CLI::App* sub = bench.add_subcommand(
      "smooth", "Smooth every jump-point path of the Moving AI sets and the BARN worlds");
  sub->add_option("--data", args->data, "The shared data directory")->capture_default_str();
  sub->add_option("--planner", args->planner, "Global planner")
      ->capture_default_str()
      ->check(CLI::IsMember(plan::planner_names()));
  sub->add_option("--every", args->every, "Smooth every Nth Moving AI query only")->capture_default_str();
  sub->add_flag("--json", args->json, "One JSON object per suite per line");
  args->campaign.add_to(*sub);
  sub->callback([args, &run] { run = [args] { return run_smooth(*args); }; });
}

}  // namespace gridnav::app
