// Google Benchmark: each planner on a fixed sample of Moving AI queries (side by side in one run),
// and the distance transform. Usage: build/release/bench/gridnav_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "gridnav/core/distance_field.hpp"
#include "gridnav/io/movingai.hpp"
#include "gridnav/plan/planner.hpp"

namespace {

using namespace gridnav;
namespace fs = std::filesystem;

struct Suite {
  Grid grid;
  std::vector<plan::PlanQuery> queries;
};

// Every 10th query of a .scen of the shared data (empty when the data is missing).
const Suite& suite(const std::string& scen) {
  static std::map<std::string, Suite> cache;
  auto it = cache.find(scen);
  if (it != cache.end()) return it->second;
  Suite s;
  const std::string path = GRIDNAV_SHARED_DATA "/movingai/" + scen;
  if (fs::exists(path)) {
    const auto q = io::read_scen(path);
    s.grid =
        io::read_movingai_map((fs::path(path).parent_path() / fs::path(q.front().map).filename()).string())
            .grid;
    for (size_t i = 0; i < q.size(); i += 10) {
      s.queries.push_back({io::from_movingai(q[i].start, s.grid.height()),
                           io::from_movingai(q[i].goal, s.grid.height()),
                           {},
                           {}});
    }
  }
  return cache.emplace(scen, std::move(s)).first->second;
}

void BM_Plan(benchmark::State& state, const std::string& planner, const std::string& scen) {
  const Suite& s = suite(scen);
  if (s.queries.empty()) {
    state.SkipWithError("shared data not found");
    return;
  }
  auto p = plan::make_planner(planner, s.grid);
  size_t i = 0;
  int64_t expanded = 0;
  for (auto _ : state) {
    const plan::PlanResult r = p->plan(s.queries[i]);
    benchmark::DoNotOptimize(r.stats.length);
    expanded += r.stats.expanded;
    i = (i + 1) % s.queries.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["expanded/query"] = benchmark::Counter(double(expanded) / double(state.iterations()));
}

void BM_DistanceField(benchmark::State& state, const std::string& scen) {
  const Suite& s = suite(scen);
  if (s.queries.empty()) {
    state.SkipWithError("shared data not found");
    return;
  }
  for (auto _ : state) {
    const DistanceField f(s.grid);
    benchmark::DoNotOptimize(f.distance(0, 0));
  }
  state.SetItemsProcessed(state.iterations() * s.grid.cell_count());
}

void register_all() {
  for (const std::string scen : {"dao/brc202d.map.scen", "bgmaps/AR0011SR.map.scen",
                                 "starcraft/Aftershock.map.scen", "street/Boston_0_512.map.scen"}) {
    for (const std::string planner : {"astar", "jps", "jps-improved", "bijps"}) {
      benchmark::RegisterBenchmark(("plan/" + planner + "/" + scen).c_str(), BM_Plan, planner, scen)
          ->Unit(benchmark::kMicrosecond);
    }
  }
  benchmark::RegisterBenchmark("distance_field/brc202d", BM_DistanceField,
                               std::string("dao/brc202d.map.scen"))
      ->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
