// The Moving AI benchmark and the paper's measurements (experiments/movingai.hpp, paper.hpp):
// the tables `gridnav bench scen` and `gridnav paper` print, as Python objects; and the whole
// report (paper/paper.hpp: write_paper) with its claims.
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "gridnav/experiments/movingai.hpp"
#include "gridnav/experiments/paper.hpp"
#include "gridnav/experiments/weight_scale.hpp"
#include "gridnav/paper/paper.hpp"
#include "gridnav/plan/planner.hpp"

namespace gridnav::python {
namespace {

void bind_tally(py::module_& m) {
  using T = experiments::Tally;
  py::class_<T>(m, "Tally", "One planner's figures over a set of Moving AI queries")
      .def_readonly("planner", &T::planner, "the planner's label")
      .def_readonly("queries", &T::queries, "queries run")
      .def_readonly("optimal", &T::optimal, "valid paths as long as the file's optimum")
      .def_readonly("suboptimal", &T::suboptimal, "valid paths longer than the optimum")
      .def_readonly("failed", &T::failed, "queries without a path")
      .def_readonly("invalid", &T::invalid, "paths through a blocked cell or a cut corner")
      .def_readonly("fallbacks", &T::fallbacks, "searches that fell back to the unpruned search")
      .def_readonly("optimum_wrong", &T::optimum_wrong, "valid paths shorter than the file's optimum")
      .def_readonly("optimum_wrong_lines", &T::optimum_wrong_lines, "the .scen lines of the first few")
      .def_readonly("max_ratio", &T::max_ratio, "the largest length / optimum")
      .def_readonly("times_us", &T::times_us, "[us] each query's search time")
      .def_property_readonly("mean_ratio", &T::mean_ratio, "mean length / optimum over the answered queries")
      .def_property_readonly("mean_us", &T::mean_us, "[us] mean search time")
      .def_property_readonly("p95_us", &T::p95_us, "[us] 95th percentile of the search time")
      .def_property_readonly("mean_expanded", &T::mean_expanded, "mean expanded nodes a query");
}

void bind_movingai(py::module_& m) {
  using R = experiments::ScenFileResult;
  py::class_<R>(m, "ScenFileResult", "Every planner on one .scen file (movingai_file)")
      .def_readonly("file", &R::file, "the .scen file")
      .def_readonly("map", &R::map, "the map file read")
      .def_readonly("width", &R::width, "the map's width in cells")
      .def_readonly("height", &R::height, "the map's height in cells")
      .def_readonly("queries", &R::queries, "queries in the file (every every-th was run)")
      .def_readonly("tallies", &R::tallies, "one Tally per planner, in order");
  m.def(
      "movingai_file",
      [](const std::string& file, const std::vector<std::string>& planners,
         const plan::PlannerOptions& options, bool ablation, const std::string& map, int64_t every,
         double timeout_ms) {
        std::vector<experiments::PlannerEntry> entries;
        entries.reserve(planners.size() + 3);
        for (const std::string& p : planners) entries.push_back({p, p, options});
        if (ablation) {
          for (auto& e : experiments::ablation_entries(options)) entries.push_back(std::move(e));
        }
        py::gil_scoped_release release;
        return experiments::run_scen_file(file, map, entries, every, timeout_ms);
      },
      py::arg("file"),
      py::arg("planners") = std::vector<std::string>{"dijkstra", "astar", "jps", "jps-improved", "bijps"},
      py::arg("options") = plan::PlannerOptions{}, py::arg("ablation") = false, py::arg("map") = "",
      py::arg("every") = 1, py::arg("timeout_ms") = 0.0,
      "One Moving AI .scen file as `gridnav bench scen` runs it: each planner (with options; with ablation "
      "also jps-improved with the pruning only, the weight only and neither) on every every-th query, the "
      "paths checked against the file's optimum. The map is found from the .scen's map column unless given. "
      "Raises gridnav.ParseError naming the file and line");
  using S = experiments::SetTable;
  py::class_<S>(m, "SetTable", "Table 2 on one Moving AI set (movingai_tables)")
      .def_readonly("name", &S::name, "the set's directory name, or 'all'")
      .def_readonly("maps", &S::maps, ".scen files in the set")
      .def_readonly("tallies", &S::tallies, "astar, jps, bijps, jps-improved, then the ablation");
  m.def(
      "movingai_tables",
      [](const std::string& movingai, int64_t every) {
        py::gil_scoped_release release;
        return experiments::movingai_tables(movingai, every);
      },
      py::arg("movingai"), py::arg("every") = 20,
      "The report's Table 2 on the Moving AI sets: one SetTable per subdirectory of movingai holding .scen "
      "files, then 'all'; every every-th query");
}

void bind_map_table(py::module_& m) {
  using P = experiments::PlannerRun;
  py::class_<P>(m, "PlannerRun", "One planner on one of the paper's maps (paper_map_table)")
      .def_readonly("label", &P::label, "astar, jps, bijps, jps-improved, jps-imp:prune, ...")
      .def_readonly("result", &P::result, "its PlanResult, with the expanded cells")
      .def_readonly("length_m", &P::length_m, "[m] the path's length")
      .def_readonly("ratio", &P::ratio, "length / the optimum (Dijkstra's)")
      .def_readonly("time_us", &P::time_us, "[us] mean over the runs of the mean search time")
      .def_readonly("time_min_us", &P::time_min_us, "[us] the fastest run's mean search time")
      .def_readonly("run_us", &P::run_us, "[us] each run's mean search time")
      .def_readonly("repeats", &P::repeats, "searches in each run (enough for >= 2 ms)");
  using T = experiments::MapTable;
  py::class_<T>(m, "MapTable", "The paper's Table 2 on one of its maps (paper_map_table)")
      .def_readonly("name", &T::name, "simple, standard or complex")
      .def_readonly("scenario", &T::scenario, "the static scenario the map comes from")
      .def_property_readonly(
          "start", [](const T& t) { return py::make_tuple(t.start.x, t.start.y); }, "the start cell (x, y)")
      .def_property_readonly(
          "goal", [](const T& t) { return py::make_tuple(t.goal.x, t.goal.y); }, "the goal cell (x, y)")
      .def_readonly("optimal_m", &T::optimal_m, "[m] the optimum (Dijkstra's)")
      .def_readonly("planners", &T::planners, "astar, jps, bijps, jps-improved, then the ablation")
      .def_readonly("curve", &T::curve, "the B-spline of jps-improved's jump points")
      .def_readonly("curve_radius_m", &T::curve_radius_m, "[m] the clearance the curve keeps")
      .def("run", &T::run, py::arg("label"), py::return_value_policy::reference_internal,
           "The PlannerRun of one label; raises RuntimeError for another");
  m.def(
      "paper_map_table",
      [](const std::string& experiments_dir, const std::string& name, int runs) {
        if (runs < 1) throw py::value_error("runs must be at least 1");
        py::gil_scoped_release release;
        return experiments::map_table(experiments_dir, name, runs);
      },
      py::arg("experiments"), py::arg("name"), py::arg("runs") = 10,
      "The report's Table 2 on experiments/scenarios/<name>_static.yaml: each planner timed over runs runs");
}

void bind_weight_scale(py::module_& m) {
  using P = experiments::WeightScalePoint;
  py::class_<P>(m, "WeightScalePoint", "One sine-weight scale k on one map or set (weight_scale_sweep)")
      .def_readonly("k", &P::k, "the scale")
      .def_readonly("ratio", &P::ratio, "mean path length / the optimum")
      .def_readonly("expanded", &P::expanded, "mean expanded nodes")
      .def_readonly("time_us", &P::time_us, "[us] mean search time");
  using C = experiments::WeightScaleCurve;
  py::class_<C>(m, "WeightScaleCurve", "One map or Moving AI set of the sweep: a point per k")
      .def_readonly("set", &C::set, "simple, standard, complex, a Moving AI set, or 'all'")
      .def_readonly("movingai", &C::movingai, "a Moving AI set (else one of the paper's maps)")
      .def_readonly("points", &C::points, "one WeightScalePoint per k");
  m.def(
      "weight_scale_sweep",
      [](const std::vector<experiments::MapTable>& maps, const std::string& movingai, int64_t every, int runs,
         const std::vector<double>& ks) {
        if (runs < 1) throw py::value_error("runs must be at least 1");
        py::gil_scoped_release release;
        return experiments::weight_scale_sweep(maps, movingai, every, runs, ks).curves;
      },
      py::arg("maps"), py::arg("movingai"), py::arg("every") = 40, py::arg("runs") = 10,
      py::arg("ks") = experiments::sweep_scales(),
      "The report's sweep of the sine weight's scale k: the improved JPS with each k on each MapTable's "
      "query and on every every-th Moving AI query (the paper's maps, each set, then 'all')");
  m.def("largest_scale_within", &experiments::largest_scale_within, py::arg("curve"), py::arg("limit") = 1.01,
        "The rule for the default k: the largest k whose mean length ratio stays below limit (-1: none)");
}

void bind_dynamic_run(py::module_& m) {
  using E = sim::Encounter;
  py::class_<E>(m, "Encounter", "A stretch of an episode when a mover came near the robot")
      .def_readonly("mover", &E::mover, "index in the world's movers")
      .def_readonly("t_begin", &E::t_begin, "[s]")
      .def_readonly("t_end", &E::t_end, "[s]")
      .def_readonly("min_distance", &E::min_distance, "[m] surface to surface")
      .def_readonly("v_before", &E::v_before, "[m/s] at t_begin")
      .def_readonly("v_min", &E::v_min, "[m/s] least during the stretch")
      .def_readonly("omega_peak", &E::omega_peak, "[rad/s] largest |omega| during the stretch")
      .def_readonly("attributed", &E::attributed, "compared with the run without movers")
      .def_readonly("v_alone", &E::v_alone, "[m/s] the run without movers where this one was slowest")
      .def_readonly("omega_difference", &E::omega_difference, "[rad/s] the largest |omega - omega there|")
      .def_readonly("slowed", &E::slowed,
                    "below 0.8 of the run without movers' speed (unattributed: v_before)")
      .def_readonly("steered", &E::steered,
                    "omega differing from that run's by > 0.05 rad/s (unattributed: omega_peak > 0.2)");
  using D = experiments::DynamicRun;
  py::class_<D>(m, "DynamicRun", "One of the paper's dynamic scenarios with one DWA (paper_dynamic_run)")
      .def_readonly("scenario", &D::scenario, "e.g. standard_dynamic")
      .def_readonly("dwa", &D::dwa, "improved (the scenario's paper preset) or classic")
      .def_readonly("result", &D::result, "the first run's EpisodeResult, with its trace")
      .def_readonly("trace_json", &D::trace_json, "the first run's trace, as `gridnav simulate --trace`")
      .def_readonly("reference_points", &D::reference_points, "points of the first plan's smoothed path")
      .def_readonly("reference_length", &D::reference_length, "[m] its length")
      .def_readonly("cycle_us", &D::cycle_us, "[us] mean control cycle over the runs")
      .def_readonly("run_ms", &D::run_ms, "[ms] mean compute time of a whole run")
      .def_readonly("encounters", &D::encounters, "the first run's encounters, attributed")
      .def_readonly("chatter", &D::chatter, "[1/s] the angular acceleration's sign changes per second")
      .def_readonly("chatter_alone", &D::chatter_alone, "[1/s] the same without movers");
  m.def(
      "paper_dynamic_run",
      [](const std::string& experiments_dir, const std::string& name, bool improved, int runs) {
        if (runs < 1) throw py::value_error("runs must be at least 1");
        py::gil_scoped_release release;
        return experiments::dynamic_run(experiments_dir, name, improved, runs);
      },
      py::arg("experiments"), py::arg("name"), py::arg("improved") = true, py::arg("runs") = 10,
      "The report's dynamic run of experiments/scenarios/<name>.yaml: driven runs times (the same "
      "trajectory: "
      "the runs time the compute), with the scenario's preset or the classic DWA");
}

void bind_claims(py::module_& m) {
  using C = report::ClaimCase;
  py::class_<C>(m, "ClaimCase", "One case a claim of the paper is checked on (a map, a set, a suite)")
      .def_readonly("name", &C::name, "e.g. simple, dao, barn, 'no collision'")
      .def_readonly("measured", &C::measured, "ours, in the claim's measure (nan: none)")
      .def_readonly("paper", &C::paper, "the paper's figure for this case (nan: it gives none)")
      .def_readonly("holds", &C::holds, "the claim's rule holds on this case")
      .def_readonly("lo", &C::lo, "the lower end of the 95% interval of measured (nan: exact; inf: unknown)")
      .def_readonly("hi", &C::hi, "the upper end of that interval")
      .def_property_readonly(
          "evident", &C::evident,
          "holds with evidence: half the paper's effect at least, the interval apart from 0");
  using L = report::Claim;
  py::class_<L>(m, "Claim", "A claim of the paper judged case by case, as report.md and claims.csv give it")
      .def_readonly("quote", &L::quote, "what the paper claims")
      .def_readonly("context", &L::context, "how it is read here (may be empty)")
      .def_readonly("rule", &L::rule, "what makes a case hold")
      .def_readonly("cases", &L::cases, "the ClaimCases")
      .def_readonly("evidence", &L::evidence, "the measured values in words")
      .def_readonly("measure", &L::measure, "what a case's measured is")
      .def_property_readonly(
          "verdict", [](const L& c) { return std::string(report::to_string(c.verdict())); },
          "confirmed, direction only, confirmed only in part, not confirmed or not judged");
  using S = paper::PaperSummary;
  py::class_<S>(m, "PaperSummary", "What write_paper wrote")
      .def_readonly("report", &S::report, "the report.md it wrote")
      .def_readonly("claims", &S::claims, "the Claims, in the report's order")
      .def_readonly("wall_s", &S::wall_s, "[s] of wall-clock time")
      .def_readonly("threads", &S::threads, "threads the suites ran on");
  m.def(
      "write_paper",
      [](const std::string& out, int runs, const std::string& experiments_dir, const std::string& data,
         int64_t every, bool suites, int jobs, int phases, int worlds, bool ablation,
         const std::function<void(const std::string&)>& log) {
        paper::PaperOptions o;
        o.out = out;
        o.runs = runs;
        o.experiments = experiments_dir;
        o.data = data;
        o.every = every;
        o.suites = suites;
        o.jobs = jobs;
        o.phases = phases;
        o.worlds = worlds;
        o.ablation = ablation;
        if (log) {
          o.log = [log](const std::string& line) {
            py::gil_scoped_acquire gil;
            log(line);
          };
        }
        const std::function<void()> check = check_signals_every(1);
        o.progress = [check](const std::string&, size_t, size_t) { check(); };
        o.validate();  // ValueError before anything runs
        py::gil_scoped_release release;
        return paper::write_paper(o);
      },
      py::arg("out") = "out/paper", py::arg("runs") = 10, py::arg("experiments") = "experiments",
      py::arg("data") = "../shared/data", py::arg("every") = 40, py::arg("suites") = true,
      py::arg("jobs") = 0, py::arg("phases") = 100, py::arg("worlds") = 100, py::arg("ablation") = false,
      py::arg("log") = py::none(),
      "The paper reproduced as `gridnav paper` does it: every experiment, written into out as report.md "
      "(the claims first), its CSV tables, pictures and replay pages (out replaced whole at the end; a "
      "failed run leaves the last report). log(line) is called as each step starts (print, say). A "
      "PaperSummary; ValueError for bad options, Ctrl-C stops it between episodes");
}

}  // namespace

void bind_paper(py::module_& m) {
  bind_tally(m);
  bind_movingai(m);
  bind_map_table(m);
  bind_weight_scale(m);
  bind_dynamic_run(m);
  bind_claims(m);
}

}  // namespace gridnav::python
