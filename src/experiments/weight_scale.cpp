#include "gridnav/experiments/weight_scale.hpp"

#include <stdexcept>

#include "gridnav/core/param_table.hpp"
#include "gridnav/plan/planner.hpp"

namespace gridnav::experiments {
namespace {

plan::PlannerOptions scaled(double k) {
  plan::PlannerOptions o;
  o.improved.weight_scale = k;
  o.improved.validate();
  return o;
}

// One k on one of the paper's maps: its one query, timed as Table 2 times it.
WeightScalePoint map_point(const MapTable& t, double k, int runs) {
  const Grid& grid = t.scenario.world.truth;
  auto planner = plan::make_planner("jps-improved", grid, scaled(k));
  const plan::PlanQuery query{t.start, t.goal, {}, {}};
  const plan::PlanResult r = planner->plan(query);
  if (!r.ok())
    throw std::runtime_error("weight scale " + number_text(k) + ": no path on the " + t.name + " map");
  PlannerRun timed;
  time_planner(*planner, query, runs, timed);
  const double optimum = t.optimal_m / t.scenario.world.resolution;
  return {k, optimum > 0.0 ? r.stats.length / optimum : 1.0, double(r.stats.expanded), timed.time_us};
}

}  // namespace

const WeightScaleCurve& WeightScaleSweep::curve(const std::string& set) const {
  for (const WeightScaleCurve& c : curves) {
    if (c.set == set) return c;
  }
  throw std::logic_error("no weight-scale curve " + set);
}

std::vector<double> sweep_scales() {
  std::vector<double> ks;
  for (int i = 0; i <= 10; ++i) ks.push_back(double(i) / 10.0);
  return ks;
}

double largest_scale_within(const WeightScaleCurve& curve, double limit) {
  double best = -1.0;
  for (const WeightScalePoint& p : curve.points) {
    if (p.ratio < limit && p.k > best) best = p.k;
  }
  return best;
}

std::vector<PlannerEntry> weight_scale_entries(const std::vector<double>& ks) {
  std::vector<PlannerEntry> entries;
  for (const double k : ks) entries.push_back({"k=" + number_text(k), "jps-improved", scaled(k)});
  return entries;
}

WeightScaleSweep weight_scale_sweep(const std::vector<MapTable>& maps, const std::string& movingai,
                                    int64_t every, int runs, const std::vector<double>& ks) {
  return weight_scale_sweep(maps, movingai_tables(movingai, every, weight_scale_entries(ks)), runs, ks);
}

WeightScaleSweep weight_scale_sweep(const std::vector<MapTable>& maps, const std::vector<SetTable>& sets,
                                    int runs, const std::vector<double>& ks) {
  WeightScaleSweep out;
  out.ks = ks;
  for (const MapTable& t : maps) {
    WeightScaleCurve c{t.name, false, {}};
    for (const double k : ks) c.points.push_back(map_point(t, k, runs));
    out.curves.push_back(std::move(c));
  }
  for (const SetTable& s : sets) {
    WeightScaleCurve c{s.name, true, {}};
    for (const double k : ks) {
      const Tally& t = s.tally("k=" + number_text(k));
      c.points.push_back({k, t.mean_ratio(), t.mean_expanded(), t.mean_us()});
    }
    out.curves.push_back(std::move(c));
  }
  return out;
}

}  // namespace gridnav::experiments
