"""The Moving AI and MRPB suites and the paper's measurements from Python: the same figures the
command line prints (`gridnav bench scen`, `bench mrpb`, `gridnav paper`)."""
import json
import os
import shutil
import subprocess

import pytest

import gridnav

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ARENA_SCEN = os.path.join(ROOT, "tests", "data", "movingai", "arena.map.scen")
EXPERIMENTS = os.path.join(ROOT, "experiments")
SHARED = os.path.join(os.path.dirname(ROOT), "shared", "data")
MRPB = os.path.join(SHARED, "mrpb")
MOVINGAI = os.path.join(SHARED, "movingai")


def cli_lines(*args):
    cli = os.environ.get("GRIDNAV_CLI")
    if not cli:
        return None
    out = subprocess.run([cli, *args], capture_output=True, text=True).stdout
    return [json.loads(line) for line in out.splitlines() if line.startswith("{")]


def test_movingai_file_checks_every_path_as_bench_scen_does():
    r = gridnav.movingai_file(ARENA_SCEN, planners=["astar", "jps"], ablation=True, every=3)
    assert isinstance(r, gridnav.ScenFileResult)
    assert r.file == ARENA_SCEN and r.map.endswith("arena.map") and (r.width, r.height) == (49, 49)
    assert r.queries == 160
    assert [t.planner for t in r.tallies] == ["astar", "jps", "jps-imp:prune", "jps-imp:weight", "jps-imp:none"]
    for t in r.tallies:
        assert isinstance(t, gridnav.Tally) and t.queries == 54  # queries 0, 3, ..., 159
        assert t.invalid == t.failed == t.optimum_wrong == 0 and t.optimum_wrong_lines == []
        assert t.optimal + t.suboptimal == t.queries and t.fallbacks >= 0
        assert len(t.times_us) == t.queries and t.p95_us <= max(t.times_us)
        assert t.mean_us == pytest.approx(sum(t.times_us) / len(t.times_us))
        assert 1.0 - 1e-4 <= t.mean_ratio <= t.max_ratio and t.mean_expanded > 0
    astar = r.tallies[0]
    assert astar.optimal == astar.queries and astar.max_ratio == pytest.approx(1.0, abs=1e-4)
    rows = cli_lines("bench", "scen", ARENA_SCEN, "--planners", "astar,jps", "--ablation", "--every", "3", "--json")
    if rows is not None:
        for row, t in zip(rows, r.tallies):
            assert (row["planner"], row["optimal"], row["suboptimal"], row["mean_expanded"]) == (
                t.planner, t.optimal, t.suboptimal, t.mean_expanded)
    options = gridnav.PlannerOptions()
    options.weight = "none"
    plain = gridnav.movingai_file(ARENA_SCEN, planners=["jps-improved"], options=options, every=3, timeout_ms=0.0)
    assert plain.tallies[0].mean_expanded == r.tallies[2].mean_expanded  # the pruning alone, either way
    with pytest.raises(gridnav.ParseError, match="cspace_0.npy"):  # not a .scen file
        gridnav.movingai_file(os.path.join(ROOT, "tests", "data", "movingai", "cspace_0.npy"))
    with pytest.raises(ValueError, match="every"):
        gridnav.movingai_file(ARENA_SCEN, every=0)
    with pytest.raises(ValueError, match="unknown planner"):
        gridnav.movingai_file(ARENA_SCEN, planners=["best-first"], map=os.path.join(ROOT, "tests", "data",
                                                                                     "movingai", "arena.map"))


@pytest.mark.skipif(not os.path.isdir(MOVINGAI), reason="the shared Moving AI data is not beside the checkout")
def test_movingai_tables_are_the_reports_table_two():
    sets = gridnav.movingai_tables(MOVINGAI, every=400)
    assert isinstance(sets[0], gridnav.SetTable) and sets[-1].name == "all"
    assert sets[-1].maps == sum(s.maps for s in sets[:-1]) > 0
    for i, label in enumerate(["astar", "jps", "bijps", "jps-improved"]):
        assert sets[-1].tallies[i].planner == label
        assert sets[-1].tallies[i].queries == sum(s.tallies[i].queries for s in sets[:-1])
    assert sets[-1].tallies[1].optimal == sets[-1].tallies[1].queries  # JPS is exact


def test_paper_map_table_is_table_two_on_a_paper_map():
    t = gridnav.paper_map_table(EXPERIMENTS, "simple", runs=1)
    assert isinstance(t, gridnav.MapTable) and t.name == "simple"
    assert isinstance(t.scenario, gridnav.Scenario) and t.start != t.goal
    labels = [p.label for p in t.planners]
    assert labels[:4] == ["astar", "jps", "bijps", "jps-improved"]
    for p in t.planners:
        assert isinstance(p, gridnav.PlannerRun) and p.result.ok and p.repeats >= 1
        assert p.length_m == pytest.approx(p.ratio * t.optimal_m)
        assert 0 < p.time_min_us <= p.time_us + 1e-9
    assert t.run("astar").ratio == pytest.approx(1.0)
    assert t.curve.length > 0 and t.curve_radius_m == pytest.approx(0.5 ** 0.5 * t.scenario.resolution)
    with pytest.raises(RuntimeError, match="no planner"):
        t.run("dijkstra")
    with pytest.raises(ValueError, match="runs"):
        gridnav.paper_map_table(EXPERIMENTS, "simple", runs=0)


def test_weight_scale_sweep_is_the_reports_sweep(tmp_path):
    arena = tmp_path / "arena"
    arena.mkdir()
    for f in ("arena.map", "arena.map.scen"):
        shutil.copy(os.path.join(ROOT, "tests", "data", "movingai", f), arena / f)
    t = gridnav.paper_map_table(EXPERIMENTS, "simple", runs=2)
    assert len(t.run("jps").run_us) == 2
    curves = gridnav.weight_scale_sweep([t], str(tmp_path), every=8, runs=1, ks=[0.0, 0.4])
    assert [c.set for c in curves] == ["simple", "arena", "all"]
    assert [c.movingai for c in curves] == [False, True, True]
    assert all(isinstance(c, gridnav.WeightScaleCurve) for c in curves)
    assert isinstance(curves[0].points[0], gridnav.WeightScalePoint)
    assert [p.k for p in curves[0].points] == [0.0, 0.4]
    assert curves[0].points[0].ratio == pytest.approx(1.0)
    assert curves[0].points[1].expanded == t.run("jps-improved").result.stats["expanded"]  # the default k
    assert gridnav.largest_scale_within(curves[0], 1.01) == 0.4  # k = 0.4 keeps the optimum on simple
    longer = gridnav.weight_scale_sweep([t], str(tmp_path), every=8, runs=1, ks=[0.0, 1.0])
    assert gridnav.largest_scale_within(longer[0], 1.01) == 0.0  # k = 1 is 21.6% longer on simple
    assert len(gridnav.weight_scale_sweep([t], str(tmp_path), every=8, runs=1)[0].points) == 11
    with pytest.raises(ValueError, match="weight_scale"):
        gridnav.weight_scale_sweep([t], str(tmp_path), ks=[-1.0])


def test_paper_dynamic_run_drives_a_paper_scenario():
    d = gridnav.paper_dynamic_run(EXPERIMENTS, "simple_dynamic", improved=False, runs=1)
    assert isinstance(d, gridnav.DynamicRun) and (d.scenario, d.dwa) == ("simple_dynamic", "classic")
    assert d.result.steps > 0 and d.cycle_us > 0 and d.run_ms > 0
    assert json.loads(d.trace_json)["scenario"] == "simple_dynamic"
    assert d.reference_points > 1 and d.reference_length > 0
    for e in d.encounters:
        assert isinstance(e, gridnav.Encounter) and e.mover >= 0 and e.t_begin <= e.t_end
        assert e.min_distance >= -1e-9 and e.v_min <= e.v_before + 1e-9 and e.omega_peak >= 0
        assert e.attributed and e.v_alone >= 0 and e.omega_difference >= 0  # against the run without movers
        assert e.steered == (e.omega_difference > 0.05)
        assert not e.slowed or e.v_alone > 0.05  # slowed against a run that was moving there
    assert d.chatter >= 0 and d.chatter_alone >= 0
    with pytest.raises(ValueError, match="runs"):
        gridnav.paper_dynamic_run(EXPERIMENTS, "simple_dynamic", runs=0)


@pytest.mark.skipif(not os.path.isdir(MRPB), reason="the shared MRPB data is not beside the checkout")
def test_mrpb_suite_runs_every_case_as_bench_mrpb_does():
    rs = gridnav.mrpb_suite(MRPB, scenes=["room02"], dwa="improved", jobs=2)  # its three cases
    assert len(rs) == 1 and isinstance(rs[0], gridnav.MrpbResult)
    r = rs[0]
    assert r.evaluation == "improved" and len(r.results) == len(r.reached) == 3
    assert r.success == sum(r.reached) and r.collision == sum(e.collision for e in r.results)
    assert r.success_rate == r.success / 3 and r.collision_rate == r.collision / 3
    assert 0.0 <= r.tuning_success_rate <= 1.0 and 0.0 <= r.held_out_success_rate <= 1.0 and r.wall_s > 0
    nav = gridnav.mrpb_navigator(True)
    assert (nav.dwa.robot.radius, nav.dwa.robot.v_max) == (0.25, 0.55)
    rows = cli_lines("bench", "mrpb", "--data", MRPB, "--scenes", "room02", "--dwa", "improved", "--json", "--jobs",
                     "2")
    if rows is not None:
        assert [row["success"] for row in rows] == r.reached
        assert [row["time_s"] for row in rows] == [e.time_s for e in r.results]
    with pytest.raises(ValueError, match="map10cm"):
        gridnav.mrpb_suite(EXPERIMENTS)
    with pytest.raises(ValueError, match="no MRPB scene 'room03'.*room02"):
        gridnav.mrpb_suite(MRPB, scenes=["room03"])


def test_the_suites_robots_are_data_files():
    assert gridnav.robot_preset_names() == ["barn", "dynamic", "mrpb", "suite"]
    text = gridnav.robot_preset_text("barn")
    assert text.startswith("#") and "base: suite" in text
    barn = gridnav.robot_preset("barn", improved=True)
    assert barn.dwa.robot.radius == gridnav.barn_navigator(True).dwa.robot.radius == 0.225
    assert gridnav.robot_preset("mrpb").dwa.clearance_to_path
    assert not gridnav.robot_preset("mrpb", improved=False).dwa.clearance_to_path
    with pytest.raises(ValueError, match="no robot preset 'jackal' \\(there are barn, dynamic, mrpb, suite\\)"):
        gridnav.robot_preset("jackal")


def test_a_campaign_in_shards_from_python_merges_as_bench_merge_does(tmp_path):
    whole = str(tmp_path / "all.jsonl")
    one = gridnav.dynamic_suite(count=4, seed=5, dwa="both", jobs=2, jsonl=whole)
    shards = [str(tmp_path / f"s{i}.jsonl") for i in (1, 2)]
    for i, path in enumerate(shards, 1):
        gridnav.dynamic_suite(count=4, seed=5, dwa="both", jobs=2, jsonl=path, shard=f"{i}/2")
    merged = gridnav.merge_records(shards)
    assert all(isinstance(m, gridnav.CampaignSummary) for m in merged)
    assert [(m.evaluation, m.group) for m in merged] == [(r.evaluation, r.level) for r in one]
    for m, r in zip(merged, one):  # the unsharded run's own figures
        assert m.suite == "dynamic" and m.seed == 5 and len(m.params) == 16
        assert m.reached == r.reached
        assert m.success_rate == r.success_rate
        assert m.mean_time_s == r.mean_time_s
        assert m.paired == r.paired
        assert m.queries is None and m.paths is None
    # Resumed on shard 1's file, the whole suite runs only shard 2's episodes, into that file.
    again = gridnav.dynamic_suite(count=4, seed=5, dwa="both", jobs=2, jsonl=shards[0], resume=True)
    assert sum(r.worlds for r in again) == 12
    assert [m.reached for m in gridnav.merge_records([shards[0]])] == [m.reached for m in merged]
    with pytest.raises(ValueError, match="resume needs a jsonl file"):
        gridnav.dynamic_suite(count=1, resume=True)
    with pytest.raises(ValueError, match="shard"):
        gridnav.dynamic_suite(count=1, shard="3/2")
    with pytest.raises(gridnav.ParseError):
        gridnav.merge_records([str(tmp_path)])
    cli = os.environ.get("GRIDNAV_CLI")
    if cli:  # the command line's merge of the same records (shard 1's file holds them all now)
        rows = cli_lines("bench", "merge", "--json", shards[0])
        assert [row["success_rate"] for row in rows] == [m.success_rate for m in merged]
