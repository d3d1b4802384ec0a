// gridnav bench smooth: B-spline smoothing of every jump-point path of the Moving AI sets and of
// every BARN world, with the clearance checked again independently on a dense sampling.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "common.hpp"
#include "gridnav/core/distance_field.hpp"
#include "gridnav/experiments/movingai.hpp"
#include "gridnav/io/barn.hpp"
#include "gridnav/io/error.hpp"
#include "gridnav/io/movingai.hpp"
#include "gridnav/io/npy.hpp"
#include "gridnav/smooth/bspline.hpp"
#include "gridnav/smooth/smoother.hpp"

namespace gridnav::app {
namespace {

namespace fs = std::filesystem;

struct SmoothArgs {
  std::string data = "../shared/data";
  std::string planner = "jps-improved";
  int64_t every = 1;
  bool json = false;
};

struct Tally {
  std::string suite;
  double radius_cells = 0.0;
  int64_t paths = 0, fallbacks = 0, repaired = 0, violations = 0;
  double least_margin = 1e300;  // [cells] of the dense check
  std::vector<double> increase, curvature;

  // The least clearance [m] of the curve at points 1/10 cell apart along it (exact below
  // radius + 1 cell, which is all a violation or the margin needs).
  double dense_clearance(const smooth::SmoothResult& r, const ClearanceMap& m) const {
    double least = 1e300;
    const double cap = (radius_cells + 1.0) * m.resolution();
    auto along = [&](auto&& point, double length) {
      const auto n = int64_t(std::ceil(10.0 * length / m.resolution())) + 1;
      for (int64_t k = 0; k <= n; ++k) {
        least = std::min(least, m.clearance(point(double(k) / n), cap));
      }
    };
    if (r.fallback || r.control.size() < 2) {
      for (size_t i = 0; i + 1 < r.control.size(); ++i) {
        const Point2D a = r.control[i], b = r.control[i + 1];
        along(
            [&](double t) {
              return Point2D{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
            },
            std::hypot(b.x - a.x, b.y - a.y));
      }
      if (r.control.size() == 1) least = m.clearance(r.control[0], cap);
      return least;
    }
    const smooth::BSpline c(r.control);
    along([&](double u) { return c.point(u); }, 2.0 * r.length);
    return least;
  }

  void add(const smooth::SmoothResult& r, const ClearanceMap& m) {
    ++paths;
    fallbacks += r.fallback;
    repaired += r.repaired > 0;
    const double dense = dense_clearance(r, m) / m.resolution();
    least_margin = std::min(least_margin, dense - radius_cells);
    violations += dense < radius_cells || r.min_clearance / m.resolution() < radius_cells;
    increase.push_back(r.length_increase);
    if (std::isfinite(r.max_curvature)) curvature.push_back(r.max_curvature * m.resolution());
  }
  static double quantile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[size_t(q * double(v.size() - 1))];
  }
};

void print(const Tally& t, bool json) {
  if (json) {
    nlohmann::json j;
    j["suite"] = t.suite;
    j["radius_cells"] = t.radius_cells;
    j["paths"] = t.paths;
    j["violations"] = t.violations;
    j["fallbacks"] = t.fallbacks;
    j["repaired"] = t.repaired;
    j["least_margin_cells"] = t.least_margin;
    j["median_increase"] = Tally::quantile(t.increase, 0.5);
    j["max_increase"] = Tally::quantile(t.increase, 1.0);
    j["median_max_curvature"] = Tally::quantile(t.curvature, 0.5);
    fmt::print("{}\n", j.dump());
    return;
  }
  fmt::print("{:<28} {:>7} {:>6} {:>10} {:>9} {:>9} {:>12} {:>12} {:>11} {:>14}\n", t.suite, t.paths,
             fmt::format("{:.3f}", t.radius_cells), t.violations, t.fallbacks, t.repaired,
             fmt::format("{:+.3f}%", 100 * Tally::quantile(t.increase, 0.5)),
             fmt::format("{:+.3f}%", 100 * Tally::quantile(t.increase, 1.0)),
             fmt::format("{:.4f}", t.least_margin), fmt::format("{:.3f}", Tally::quantile(t.curvature, 0.5)));
}

// Every every-th query of each .scen file under `movingai` (each file's row printed as it ends),
// smoothed for a point robot; the total.
Tally smooth_movingai(const SmoothArgs& a, const fs::path& movingai) {
  std::vector<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(movingai)) {
    if (e.path().extension() == ".scen") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());
  Tally total;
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
    Tally t;
    t.suite = fs::path(file).stem().stem().string();
    t.radius_cells = total.radius_cells;
    for (size_t i = 0; i < queries.size(); i += size_t(a.every)) {
      const Cell s = io::from_movingai(queries[i].start, grid.height());
      const Cell g = io::from_movingai(queries[i].goal, grid.height());
      const plan::PlanResult p = planner->plan({s, g, {}, {}});
      if (!p.ok()) continue;
      const smooth::SmoothResult r = smooth::smooth_path(p.waypoints, map, o);
      t.add(r, map);
      total.add(r, map);
    }
    print(t, a.json);
    std::fflush(stdout);
  }
  return total;
}

// Every BARN world's path, smoothed for the Jackal's c-space radius.
Tally smooth_barn(const SmoothArgs& a, const fs::path& barn) {
  const io::BarnData data =
      io::read_barn(barn.string(), (fs::path(a.data) / "barn" / "metadata.json").string());
  const std::vector<Grid>& grids = data.fields;
  Tally t;
  t.suite = "barn (300 worlds)";
  t.radius_cells = 2.0;  // the Jackal c-space radius, 0.30 m at 0.15 m cells
  for (size_t w = 0; w < grids.size(); ++w) {
    const Grid planning = inflate(grids[w], t.radius_cells);
    const int32_t h = grids[w].height();
    const io::BarnMeta& m = data.meta[w];
    const Cell s{m.start_col, h - 1 - m.start_row};
    const Cell g{m.goal_col, h - 1 - m.goal_row};
    const plan::PlanResult p = plan::make_planner(a.planner, planning)->plan({s, g, {}, {}});
    if (!p.ok()) continue;
    const ClearanceMap map(grids[w], 0.15);
    smooth::SmoothOptions o;
    o.radius = t.radius_cells * 0.15;
    t.add(smooth::smooth_path(p.waypoints, map, o), map);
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
  std::vector<Tally> all;
  if (fs::is_directory(movingai)) all.push_back(smooth_movingai(a, movingai));
  if (fs::exists(barn)) all.push_back(smooth_barn(a, barn));
  if (!a.json) fmt::print("\n");
  int64_t violations = 0;
  for (const Tally& t : all) {
    print(t, a.json);
    violations += t.violations;
  }
  if (!a.json) {
    fmt::print(
        "\nradius and margin in cells; margin = least dense-checked clearance - radius; "
        "max_k = max |curvature| [1/cell]\n");
  }
  return violations == 0 ? kExitOk : kExitNoAnswer;
}

}  // namespace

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
  sub->callback([args, &run] { run = [args] { return run_smooth(*args); }; });
}

}  // namespace gridnav::app
