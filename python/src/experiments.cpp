// The experiments' building blocks: the BARN data, its worlds, robot and score, and the suites'
// navigator, so that a Python sweep runs the worlds `gridnav bench barn` runs.
#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "bindings.hpp"
#include "gridnav/config/scenario.hpp"
#include "gridnav/experiments/barn.hpp"
#include "gridnav/experiments/campaign.hpp"
#include "gridnav/experiments/campaign_file.hpp"
#include "gridnav/experiments/dynamic.hpp"
#include "gridnav/experiments/mrpb.hpp"
#include "gridnav/experiments/phases.hpp"
#include "gridnav/experiments/robots.hpp"
#include "gridnav/io/barn.hpp"

namespace gridnav::python {
namespace {

// Ctrl-C stops a suite: checked after each episode.
void check_signals(const std::string&, size_t, size_t) {
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

// A suite run with its campaign (jsonl, shard, resume as the command line's --jsonl, --shard,
// --resume): the record file opened first, the suite run without the GIL, the file finished.
template <class Run>
auto campaign_without_gil(experiments::RunOptions& o, const experiments::CampaignSettings& campaign,
                          Run&& run) {
  py::gil_scoped_release release;  // the record file's errors raise as any other
  return experiments::with_campaign(campaign, o, run);
}

// The summary's figures, the same properties on every suite's result (its `summary`).
template <class R>
void def_summary(py::class_<R>& c, const char* unit) {
  const std::string u(unit);
  c.def_property_readonly(
       "success_rate", [](const R& r) { return r.summary.success.value; },
       ("the share of " + u + " reached").c_str())
      .def_property_readonly(
          "success_ci", [](const R& r) { return std::make_pair(r.summary.success.lo, r.summary.success.hi); },
          "Wilson 95% interval")
      .def_property_readonly(
          "collision_rate", [](const R& r) { return r.summary.collision.value; },
          ("the share of " + u + " ending in a collision").c_str())
      .def_property_readonly(
          "collision_ci",
          [](const R& r) { return std::make_pair(r.summary.collision.lo, r.summary.collision.hi); },
          "Wilson 95% interval")
      .def_property_readonly(
          "timeout_rate", [](const R& r) { return r.summary.timeout.value; },
          ("the share of " + u + " out of time (or without a path)").c_str())
      .def_property_readonly(
          "collisions_moving", [](const R& r) { return r.summary.collisions_moving; },
          "collisions where the robot drove into the obstacle")
      .def_property_readonly(
          "collisions_hit", [](const R& r) { return r.summary.collisions_hit; },
          "collisions where the robot stood or moved away and was hit")
      .def_property_readonly(
          "mean_time_s", [](const R& r) { return r.summary.mean_time_s; },
          ("[s] of the " + u + " reached").c_str())
      .def_property_readonly(
          "cycle_us",
          [](const R& r) {
            return py::make_tuple(r.summary.cycle.mean, r.summary.cycle.p99, r.summary.cycle.max);
          },
          "the control cycle's (mean, p99, max) [us]")
      .def_property_readonly(
          "reached", [](const R& r) { return r.summary.reached; },
          ("per " + u.substr(0, u.size() - 1)).c_str());
}

// McNemar's test against the first evaluation on the same worlds: its text and p (None for the first).
template <class R>
void def_paired(py::class_<R>& c) {
  c.def_property_readonly(
       "paired",
       [](const R& r) -> std::optional<std::string> {
         if (!r.paired) return std::nullopt;
         return r.paired->text(r.paired_with, r.evaluation);
       },
       "McNemar's test against the first evaluation on the same worlds (None for the first)")
      .def_property_readonly(
          "mcnemar_p",
          [](const R& r) -> std::optional<double> {
            if (!r.paired) return std::nullopt;
            return r.paired->p;
          },
          "the paired test's exact two-sided p-value (None for the first)");
}

void bind_dynamic_suite(py::module_& m) {
  using R = experiments::DynamicLevelResult;
  py::class_<R> c(m, "DynamicLevelResult",
                  "One evaluation on one level of the dynamic worlds (dynamic_suite)");
  c.def_readonly("evaluation", &R::evaluation, "classic, improved or an ablation's name")
      .def_property_readonly(
          "level", [](const R& r) { return r.level.name; }, "easy, medium or hard")
      .def_property_readonly(
          "movers", [](const R& r) { return r.level.movers; }, "movers a world")
      .def_property_readonly(
          "speeds", [](const R& r) { return std::make_pair(r.level.speed_min, r.level.speed_max); },
          "[m/s] the movers' speeds are drawn in this range (lo, hi)")
      .def_readonly("seed", &R::seed, "of the world generator")
      .def_property_readonly(
          "worlds", [](const R& r) { return r.summary.success.n; }, "worlds run")
      .def_readonly("wall_s", &R::wall_s, "[s] of wall-clock time for this evaluation and level");
  def_summary(c, "worlds");
  def_paired(c);
  m.def("dynamic_navigator", &experiments::dynamic_navigator, py::arg("improved") = true,
        "The suites' navigator with the dynamic worlds' robot: radius 0.25 m, v in [-0.3, 1] m/s, d_safe 0.3 "
        "m, "
        "success within 0.5 m");
  m.def(
      "dynamic_suite",
      [](int count, uint64_t seed, const std::string& dwa, bool ablation, const std::string& dwa_set,
         const std::string& navigator_set, int jobs, const std::string& jsonl, const std::string& shard,
         bool resume) {
        const std::vector<experiments::Evaluation> evaluations =
            experiments::evaluations(dwa, ablation, "dwa");
        auto navigator = [&](const experiments::Evaluation& e) {
          return experiments::evaluation_navigator(e, experiments::dynamic_navigator, dwa_set, navigator_set);
        };
        for (const auto& e : evaluations) navigator(e);  // bad YAML raises before any world runs
        experiments::DynamicSuiteOptions o;
        o.count = count;
        o.seed = seed;
        o.jobs = jobs;
        o.progress = check_signals;
        return campaign_without_gil(o, {jsonl, shard, resume},
                                    [&] { return experiments::dynamic_suite(evaluations, navigator, o); });
      },
      py::arg("count") = 100, py::arg("seed") = 1, py::arg("dwa") = "both", py::arg("ablation") = false,
      py::arg("dwa_set") = "", py::arg("navigator_set") = "", py::arg("jobs") = 0, py::arg("jsonl") = "",
      py::arg("shard") = "1/1", py::arg("resume") = false,
      "The randomized dynamic worlds as `gridnav bench dynamic` runs them: count worlds a level (easy, "
      "medium, "
      "hard) from seed, for dwa (classic, improved or both; with ablation every ablation too), dwa_set and "
      "navigator_set YAML over the suite's; a DynamicLevelResult per evaluation and level. jsonl, shard and "
      "resume are the command line's --jsonl, --shard and --resume (a campaign: merge_records). Ctrl-C stops "
      "it");
}

void bind_phases_suite(py::module_& m) {
  using R = experiments::PhasesResult;
  py::class_<R> c(m, "PhasesResult", "One evaluation on one scenario's random mover phases (phases_suite)");
  c.def_readonly("scenario", &R::scenario, "the scenario's name")
      .def_readonly("evaluation", &R::evaluation, "classic, improved or an ablation's name")
      .def_readonly("phases", &R::phases, "draws run")
      .def_readonly("seed", &R::seed, "of the draws")
      .def_readonly("failures", &R::failures, "(draw, 'collision' or 'timeout') of each draw not reached")
      .def_readonly("wall_s", &R::wall_s, "[s] of wall-clock time for this evaluation and scenario");
  def_summary(c, "draws");
  def_paired(c);
  m.def(
      "phases_suite",
      [](const std::vector<config::Scenario>& scenarios, int phases, uint64_t seed, const std::string& dwa,
         bool ablation, const std::string& dwa_set, const std::string& navigator_set, int jobs,
         const std::string& jsonl, const std::string& shard, bool resume) {
        const std::vector<experiments::Evaluation> evaluations =
            experiments::evaluations(dwa, ablation, "dwa");
        auto navigator = [&](const config::Scenario& s, const experiments::Evaluation& e) {
          return experiments::evaluation_navigator(
              e, [&](bool improved) { return experiments::scenario_navigator(s, improved); }, dwa_set,
              navigator_set);
        };
        for (const auto& s : scenarios) {
          for (const auto& e : evaluations) navigator(s, e);  // bad YAML raises before any draw runs
        }
        experiments::PhasesOptions o;
        o.phases = phases;
        o.seed = seed;
        o.jobs = jobs;
        o.progress = check_signals;
        return campaign_without_gil(o, {jsonl, shard, resume}, [&] {
          return experiments::phases_suite(scenarios, evaluations, navigator, o);
        });
      },
      py::arg("scenarios"), py::arg("phases") = 100, py::arg("seed") = 1, py::arg("dwa") = "both",
      py::arg("ablation") = false, py::arg("dwa_set") = "", py::arg("navigator_set") = "",
      py::arg("jobs") = 0, py::arg("jsonl") = "", py::arg("shard") = "1/1", py::arg("resume") = false,
      "The scenarios (read_scenario's) with their movers started at random points of their tracks, as "
      "`gridnav "
      "bench phases` runs them: phases draws from seed for dwa (classic: the classic DWA with the scenario's "
      "robot; improved: the scenario's own), a PhasesResult per scenario and evaluation. jsonl, shard and "
      "resume as dynamic_suite's. Ctrl-C stops it");
}

void bind_barn_suite(py::module_& m) {
  using R = experiments::BarnResult;
  py::class_<R> c(m, "BarnResult", "One evaluation on the BARN worlds (barn_suite)");
  c.def_readonly("evaluation", &R::evaluation, "classic, improved or an ablation's name")
      .def_readonly("known", &R::known, "the fields were known from the start")
      .def_readonly("worlds", &R::worlds, "the world indices run, in order")
      .def_property_readonly(
          "tuning_success_rate", [](const R& r) { return r.tuning.success.value; },
          "over the even worlds, where the suites' parameters were chosen")
      .def_property_readonly(
          "held_out_success_rate", [](const R& r) { return r.held_out.success.value; }, "over the odd worlds")
      .def_readonly("score", &R::score, "the mean of barn_score over the worlds")
      .def_readonly("failures", &R::failures, "(world, 'collision' or 'timeout') of each world not reached")
      .def_readonly("wall_s", &R::wall_s, "[s] of wall-clock time for this evaluation");
  def_summary(c, "worlds");
  m.def(
      "barn_suite",
      [](const io::BarnData& data, const std::string& dwa, bool ablation, bool known, bool evaluation_only,
         const std::string& dwa_set, const std::string& navigator_set, int jobs, const std::string& jsonl,
         const std::string& shard, bool resume) {
        const std::vector<experiments::Evaluation> evaluations =
            experiments::evaluations(dwa, ablation, "dwa");
        auto navigator = [&](const experiments::Evaluation& e) {
          return experiments::evaluation_navigator(e, experiments::barn_navigator, dwa_set, navigator_set);
        };
        for (const auto& e : evaluations) navigator(e);  // bad YAML raises before any world runs
        experiments::BarnSuiteOptions o;
        o.known = known;
        o.evaluation_only = evaluation_only;
        o.jobs = jobs;
        o.progress = check_signals;
        return campaign_without_gil(o, {jsonl, shard, resume},
                                    [&] { return experiments::barn_suite(data, evaluations, navigator, o); });
      },
      py::arg("data"), py::arg("dwa") = "both", py::arg("ablation") = false, py::arg("known") = false,
      py::arg("evaluation_only") = false, py::arg("dwa_set") = "", py::arg("navigator_set") = "",
      py::arg("jobs") = 0, py::arg("jsonl") = "", py::arg("shard") = "1/1", py::arg("resume") = false,
      "The BARN worlds of data (read_barn's) as `gridnav bench barn` runs them: every world, or with "
      "evaluation_only the 50 worlds 0, 6, ..., 294; a BarnResult per evaluation. jsonl, shard and resume as "
      "dynamic_suite's. Ctrl-C stops it");
}

void bind_mrpb_suite(py::module_& m) {
  using R = experiments::MrpbResult;
  py::class_<R> c(m, "MrpbResult", "One evaluation on every MRPB case (mrpb_suite)");
  c.def_readonly("evaluation", &R::evaluation, "classic, improved or an ablation's name")
      .def_readonly("results", &R::results, "an EpisodeResult per case, in order (without traces)")
      .def_readonly("success", &R::success, "cases reached")
      .def_readonly("collision", &R::collision, "cases ending in a collision")
      .def_property_readonly(
          "tuning_success_rate", [](const R& r) { return r.tuning.success.value; },
          "over the cases of test 1, where the suites' parameters were chosen")
      .def_property_readonly(
          "held_out_success_rate", [](const R& r) { return r.held_out.success.value; },
          "over the cases of tests 2 and 3")
      .def_readonly("wall_s", &R::wall_s, "[s] of wall-clock time for this evaluation");
  def_summary(c, "cases");
  m.def("mrpb_navigator", &experiments::mrpb_navigator, py::arg("improved") = true,
        "The suites' navigator on MRPB's Pioneer 3-DX: radius 0.25 m, v in [-0.2, 0.55] m/s, success within "
        "0.3 m");
  m.def(
      "mrpb_suite",
      [](const std::string& data, const std::vector<std::string>& scenes, const std::string& dwa,
         bool ablation, const std::string& dwa_set, const std::string& navigator_set, int jobs,
         const std::string& jsonl, const std::string& shard, bool resume) {
        const std::vector<experiments::MrpbCase> cases = experiments::mrpb_cases(data, scenes);
        std::vector<std::pair<std::string, sim::NavigatorParams>> settings;
        for (const auto& e : experiments::evaluations(dwa, ablation, "dwa")) {
          settings.emplace_back(e.name, experiments::evaluation_navigator(e, experiments::mrpb_navigator,
                                                                          dwa_set, navigator_set));
        }
        experiments::RunOptions o;
        o.jobs = jobs;
        o.progress = check_signals;
        return campaign_without_gil(o, {jsonl, shard, resume},
                                    [&] { return experiments::mrpb_suite(cases, settings, o); });
      },
      py::arg("data"), py::arg("scenes") = std::vector<std::string>{}, py::arg("dwa") = "both",
      py::arg("ablation") = false, py::arg("dwa_set") = "", py::arg("navigator_set") = "",
      py::arg("jobs") = 0, py::arg("jsonl") = "", py::arg("shard") = "1/1", py::arg("resume") = false,
      "Every start and goal of the MRPB data directory (the partially unknown maps with the full maps as "
      "their hidden truth), or of the scenes named, as `gridnav bench mrpb` runs them: an MrpbResult per "
      "evaluation. jsonl, shard and resume as dynamic_suite's. Ctrl-C stops it");
}

}  // namespace

void bind_campaigns(py::module_& m) {
  using R = experiments::CampaignSummary;
  py::class_<R> c(
      m, "CampaignSummary",
      "One suite's set of worlds (or .scen file) and evaluation, from its records (merge_records)");
  c.def_property_readonly(
       "suite", [](const R& r) { return r.key.suite; },
       "dynamic, phases, barn, mrpb, scen, smooth-movingai, ...")
      .def_property_readonly(
          "group", [](const R& r) { return r.key.group; }, "the level, scenario, BARN field, scenes or file")
      .def_property_readonly(
          "evaluation", [](const R& r) { return r.key.evaluation; }, "the evaluation, or the planner's label")
      .def_property_readonly(
          "seed", [](const R& r) { return r.key.seed; }, "of the suite's generator")
      .def_property_readonly(
          "params", [](const R& r) { return r.key.params; }, "the parameters' digest")
      .def_property_readonly(
          "worlds", [](const R& r) { return r.summary.success.n; }, "episodes (0 for queries and paths)")
      .def_readonly("score", &R::score, "BARN's mean score (None elsewhere)")
      .def_readonly("failures", &R::failures, "(index, 'collision' or 'timeout') of each episode not reached")
      .def_property_readonly(
          "paired",
          [](const R& r) -> std::optional<std::string> {
            if (!r.paired) return std::nullopt;
            return r.paired->text(r.paired_with, r.key.evaluation);
          },
          "McNemar's test against the set's first evaluation (None for the first)")
      .def_property_readonly(
          "queries",
          [](const R& r) -> std::optional<py::dict> {
            if (!r.tally) return std::nullopt;
            const experiments::Tally& t = *r.tally;
            py::dict d;
            d["queries"] = t.queries, d["optimal"] = t.optimal, d["suboptimal"] = t.suboptimal;
            d["failed"] = t.failed, d["invalid"] = t.invalid, d["optimum_wrong"] = t.optimum_wrong;
            d["fallbacks"] = t.fallbacks, d["max_ratio"] = t.max_ratio, d["mean_ratio"] = t.mean_ratio();
            d["mean_expanded"] = t.mean_expanded(), d["mean_us"] = t.mean_us(), d["p95_us"] = t.p95_us();
            return d;
          },
          "bench scen's figures of the queries (None for episodes and paths)")
      .def_property_readonly(
          "paths",
          [](const R& r) -> std::optional<py::dict> {
            if (!r.paths) return std::nullopt;
            const experiments::SmoothTally& t = *r.paths;
            py::dict d;
            d["paths"] = t.paths, d["violations"] = t.violations, d["fallbacks"] = t.fallbacks;
            d["repaired"] = t.repaired, d["least_margin_cells"] = t.least_margin;
            d["median_increase"] = experiments::SmoothTally::quantile(t.increase, 0.5);
            return d;
          },
          "bench smooth's figures of the paths (None for episodes and queries)");
  def_summary(c, "episodes");
  m.def(
      "merge_records",
      [](const std::vector<std::string>& files) {
        std::vector<experiments::Record> records;
        for (const std::string& f : files) {
          std::vector<experiments::Record> more = experiments::read_records(f);
          records.insert(records.end(), more.begin(), more.end());
        }
        return experiments::merge_records(records);
      },
      py::arg("files"),
      "The summaries of a campaign from its record files (the suites' jsonl, shard 1 first), as `gridnav "
      "bench merge` makes them: a CampaignSummary per suite, set of worlds and evaluation");
}

void bind_experiments(py::module_& m) {
  py::class_<io::BarnData>(m, "BarnData", "The BARN benchmark's 300 fields and their metadata")
      .def_readonly("fields", &io::BarnData::fields, "the 30 x 30 fields (Grid, 0.15 m cells, y up)")
      .def_property_readonly(
          "path_lengths",
          [](const io::BarnData& d) {
            std::vector<double> out;
            for (const io::BarnMeta& meta : d.meta) out.push_back(meta.path_len_m);
            return out;
          },
          "[m] each world's planned path length (the score's optimal time is half of it, in s)");
  m.def("read_barn", &io::read_barn, py::arg("npy_path"), py::arg("metadata_path"),
        "The BARN data: all_300_grids.npy and metadata.json; raises gridnav.ParseError naming the file");
  m.def("robot_preset_names", &experiments::robot_preset_names,
        "The suites' robot presets compiled in (experiments/robots/*.yaml): barn, dynamic, mrpb, suite");
  m.def("robot_preset_text", &experiments::robot_preset_text, py::arg("name"),
        "One robot preset's YAML, its reasons as comments; raises ValueError naming the presets there are");
  m.def("robot_preset", &experiments::robot_preset, py::arg("name"), py::arg("improved") = true,
        "A robot preset's navigator for the improved (or classic) evaluation: that DWA preset, then the "
        "preset's base, then its own keys");
  m.def("suite_navigator", &experiments::suite_navigator, py::arg("improved") = true,
        "The navigator settings the external suites (BARN, MRPB, dynamic worlds) start from");
  m.def("barn_navigator", &experiments::barn_navigator, py::arg("improved") = true,
        "The suites' navigator on BARN's Jackal: radius 0.225 m, v in [-0.3, 1] m/s, success within 1 m");
  m.def(
      "barn_scenario",
      [](const Grid& field, bool known, const std::optional<sim::NavigatorParams>& navigator) {
        config::Scenario s;
        s.name = "barn";
        s.world = experiments::barn_world(field, known);
        s.episode = experiments::barn_episode();
        s.navigator = navigator ? *navigator : experiments::barn_navigator(true);
        s.world.validate();
        s.navigator.validate();
        return s;
      },
      py::arg("field"), py::arg("known") = false, py::arg("navigator") = py::none(),
      "The BARN world round a field (the robot from (3, 2.25) to (13, 2.25) m, 100 s), as `gridnav bench "
      "barn` "
      "runs it; navigator defaults to barn_navigator(improved=True); with known the field is known from the "
      "start");
  bind_dynamic_suite(m);
  bind_phases_suite(m);
  bind_barn_suite(m);
  bind_mrpb_suite(m);
  bind_campaigns(m);
  m.def("barn_score", &experiments::barn_score, py::arg("success"), py::arg("time_s"), py::arg("path_len_m"),
        "BARN's score of one run: optimal_time / clamp(time_s, 2, 8 x optimal_time) on success, else 0 "
        "(optimal_time = path_len_m / 2 m/s)");
}

}  // namespace gridnav::python
