"""Every public function, class and property of the module is exercised here or in the other
tests (the last test checks that none is left out), with a check of what it returns."""
import glob
import json
import os
import re
import subprocess

import numpy as np
import pytest

import gridnav

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
ARENA = os.path.join(ROOT, "tests", "data", "movingai", "arena.map")
SCENARIOS = os.path.join(ROOT, "experiments", "scenarios")
BARN = os.path.join(os.path.dirname(ROOT), "shared", "data", "barn")


def test_inflate_matches_the_distance_field():
    rng = np.random.default_rng(11)
    g = gridnav.Grid.from_numpy(rng.random((20, 25)) < 0.05)
    d = gridnav.DistanceField(g).to_numpy()
    for r in (0.0, 1.0, 1.5, 2.3):
        assert np.array_equal(gridnav.inflate(g, r).to_numpy() > 0, d <= r + 1e-9)
    a = g.to_numpy() > 0
    ys, xs = np.nonzero(a)
    square = gridnav.inflate_square(g, 2).to_numpy() > 0
    for y in range(20):
        for x in range(25):
            assert square[y, x] == bool(np.any(np.maximum(abs(xs - x), abs(ys - y)) <= 2))
    with pytest.raises(ValueError):
        gridnav.inflate(g, -1.0)


def test_parse_scenario_and_what_a_scenario_holds(tmp_path, monkeypatch):
    (tmp_path / "room.txt").write_text("....\n....\n....\n")
    monkeypatch.chdir(tmp_path)  # the map path is relative to the current directory
    s = gridnav.parse_scenario(
        "map: room.txt\nresolution: 0.5\norigin: [1, 2]\nstart: [1.5, 2.5, 0.0]\ngoal: [2.75, 3.25]\n"
        "time_limit: 30\nd_safe: 0.2\nseed: 7\nsensor_noise: 0.05\ndwa: {preset: paper, robot: {radius: 0.2}}\n"
        "navigator: {goal_tolerance: 0.2}\n", "inline.yaml")
    assert (s.name, s.resolution, s.origin, s.time_limit, s.d_safe, s.seed, s.sensor_noise) == (
        "inline.yaml", 0.5, (1.0, 2.0), 30.0, 0.2, 7, 0.05)
    assert s.truth.width == 4 and s.movers == [] and s.navigator.dwa.robot.radius == 0.2
    with pytest.raises(gridnav.ParseError, match="inline.yaml:1"):
        gridnav.parse_scenario("map: [", "inline.yaml")


def test_map_data_from_a_ros_map(tmp_path):
    (tmp_path / "m.pgm").write_bytes(b"P5\n3 2\n255\n" + bytes([254, 0, 254, 254, 254, 254]))
    (tmp_path / "m.yaml").write_text("image: m.pgm\nresolution: 0.05\norigin: [-1.0, 2.0, 0.5]\n"
                                     "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
    m = gridnav.load_map(str(tmp_path / "m.yaml"))
    assert m.has_resolution and not gridnav.load_map(ARENA).has_resolution
    assert isinstance(m, gridnav.MapData) and m.format == "ros" and m.source.endswith("m.yaml") and m.resolution == 0.05
    assert m.origin == (-1.0, 2.0, 0.5)
    assert m.grid.blocked(1, 1) and m.grid.count_blocked() == 1  # the image's top row is y = 1
    assert m.start is None and m.goal is None


def test_scen_query_fields():
    q = gridnav.read_scen(ARENA + ".scen")[-1]
    assert isinstance(q, gridnav.ScenQuery)
    assert q.map.endswith("arena.map") and (q.map_width, q.map_height) == (49, 49)
    assert q.bucket == int(q.optimal // 4) and q.line > 1


def test_smooth_result_figures():
    m = gridnav.load_map(ARENA)
    r = gridnav.Planner("jps", m.grid).plan((5, 5), (45, 40))
    s = gridnav.smooth_path(r.waypoints, m.grid, radius=0.5)
    assert s.control.shape[1] == 2 and len(s.control) >= len(r.waypoints)
    assert s.max_curvature >= np.abs(s.samples[:, 4]).max() - 1e-9  # over the whole curve, not the samples
    assert isinstance(s, gridnav.SmoothResult) and isinstance(r, gridnav.PlanResult)
    assert s.repaired >= 0


def test_planner_options_reopen_and_bijps_fallback():
    o = gridnav.PlannerOptions()
    assert o.reopen and o.bijps_fallback
    o.reopen = False
    o.bijps_fallback = False
    assert not o.reopen and not o.bijps_fallback
    g = gridnav.load_map(ARENA).grid
    assert gridnav.Planner("bijps", g, options=o).plan((5, 5), (45, 40)).ok
    d = gridnav.PlannerOptions()
    assert not d.defer_pruned
    d.defer_pruned = True
    d.fallback = False
    r = gridnav.Planner("jps-improved", g, options=d).plan((5, 5), (45, 40))
    assert r.ok and r.stats["searches"] == 1


def test_movers_and_moving_obstacles_read_back():
    box = gridnav.Mover([(1.0, 1.0), (5.0, 1.0), (5.0, 4.0)], speed=0.5, loop=True, phase=2.0, half_extent=(0.3, 0.4))
    assert box.box and box.loop and box.phase == 2.0 and box.half_extent == (0.3, 0.4)
    assert box.position(0.0) == pytest.approx((3.0, 1.0))  # 2 m along the first leg
    disc = gridnav.Mover([(0.0, 0.0), (2.0, 0.0)], radius=0.25)
    assert not disc.box and disc.radius == 0.25 and not disc.loop
    assert disc.position(5.0) == pytest.approx((1.5, 0.0))  # there (4 s) and 1 s (0.5 m) back
    o = gridnav.MovingObstacle((1.0, 2.0), (0.5, 0.0), half_extent=(0.2, 0.3))
    assert o.box and o.half_extent == (0.2, 0.3) and o.position == (1.0, 2.0) and o.velocity == (0.5, 0.0)
    assert gridnav.MovingObstacle((0.0, 0.0), radius=0.7).radius == 0.7


def test_dwa_planner_keeps_its_params():
    p = gridnav.DwaParams.preset("paper")
    d = gridnav.DwaPlanner(gridnav.Grid(20, 20), 0.25, (0.0, 0.0), p)
    assert d.params.robot.v_max == p.robot.v_max and d.params.predict_time == p.predict_time
    out = d.plan((2.0, 2.0, 0.0), (0.0, 0.0), (4.0, 2.0), v_limit=0.0)
    assert out["command"][0] == pytest.approx(0.0, abs=1e-9)  # the speed limit holds it
    assert out["d_near"] > 0


def test_navigator_steps_reveal_and_replan():
    s = gridnav.read_scenario(os.path.join(SCENARIOS, "standard_dynamic.yaml"))
    nav = gridnav.Navigator(s)
    assert nav.start()
    pose, v, w, revealed, replans = list(s.start), 0.0, 0.0, 0, 0
    dt = s.navigator.dwa.dt
    for k in range(1000):  # driven with the unicycle model until it has seen and replanned
        step = nav.step(tuple(pose), (v, w), k * dt)
        assert isinstance(step, gridnav.NavigatorStep)
        revealed += len(step.revealed)
        replans += step.replanned
        assert not step.no_path and isinstance(step.no_admissible, bool)
        assert np.isfinite(step.subgoal).all()
        if revealed and replans:
            break
        v, w = step.command
        pose[2] += w * dt
        pose[0] += v * np.cos(pose[2]) * dt
        pose[1] += v * np.sin(pose[2]) * dt
    assert revealed > 0 and replans == nav.replans >= 1  # unknown cells seen, and planned around
    assert nav.belief.count_blocked() == s.known.count_blocked() + revealed


def test_episode_result_flags_agree_with_the_summary():
    s = gridnav.read_scenario(os.path.join(SCENARIOS, "complex_dynamic.yaml"))
    r = gridnav.run_episode(s)
    assert isinstance(r, gridnav.EpisodeResult)
    j = r.summary
    assert (r.success, r.collision, r.timeout, r.no_path, r.replans) == (
        j["success"], j["collision"], j["timeout"], j["no_path"], j["replans"])
    assert sum([r.success, r.collision, r.timeout]) == 1


@pytest.mark.skipif(not os.path.isdir(BARN), reason="the shared BARN data is not beside the checkout")
def test_barn_experiment_as_the_command_line_runs_it():
    barn = gridnav.read_barn(os.path.join(BARN, "all_300_grids.npy"), os.path.join(BARN, "metadata.json"))
    assert isinstance(barn, gridnav.BarnData) and len(barn.fields) == len(barn.path_lengths) == 300 and barn.fields[0].width == 30
    assert barn.fields[0] == gridnav.load_map(os.path.join(BARN, "grid_files", "grid_0.npy")).grid
    suite, jackal = gridnav.suite_navigator(True), gridnav.barn_navigator(True)
    assert suite.sensor_range == 6.0 and jackal.dwa.robot.radius == 0.225 and jackal.goal_tolerance == 1.0
    assert gridnav.barn_navigator(False).dwa.normalization == gridnav.DwaParams.preset("classic").normalization
    s = gridnav.barn_scenario(barn.fields[0])
    assert (s.truth.width, s.truth.height, s.resolution, s.cell_shape) == (94, 30, 0.15, "disc")
    assert s.known.count_blocked() < s.truth.count_blocked()  # the field is unknown at the start
    assert gridnav.barn_scenario(barn.fields[0], known=True).known == s.truth
    with pytest.raises(ValueError, match="a BARN field is 30 x 30 cells, got 20 x 30"):
        gridnav.barn_scenario(gridnav.Grid(20, 30))
    r = gridnav.run_episode(s)
    assert r.success
    optimal = barn.path_lengths[0] / 2
    assert gridnav.barn_score(True, r.time_s, barn.path_lengths[0]) == pytest.approx(
        optimal / min(max(r.time_s, 2 * optimal), 8 * optimal))
    assert gridnav.barn_score(False, r.time_s, barn.path_lengths[0]) == 0.0


def test_every_public_name_is_exercised():
    """A name of __all__ (and each class member) must appear in a test or example; the parameter
    classes' table properties are exercised by test_api's parity test through their `names`."""
    text = "".join(open(f).read() for f in glob.glob(os.path.join(ROOT, "python", "tests", "*.py")))
    tables = {gridnav.RobotParams, gridnav.DwaParams, gridnav.TrackerParams, gridnav.NavigatorParams}
    missing = []
    for name in gridnav.__all__:
        if name.startswith("__"):
            continue
        if not re.search(r"gridnav\." + name + r"\b", text):
            missing.append(name)
        obj = getattr(gridnav, name)
        if isinstance(obj, type) and obj is not gridnav.ParseError:
            for attr in vars(obj):
                if attr.startswith("_") or (obj in tables and attr in obj.names):
                    continue
                if not re.search(r"\." + attr + r"\b", text):
                    missing.append(f"{name}.{attr}")
    assert not missing, f"never exercised by a test: {missing}"


def test_costmap_is_nav2s_inflation_on_the_exact_distances():
    rng = np.random.default_rng(8)
    a = rng.random((18, 24)) < 0.06
    g = gridnav.Grid.from_numpy(a)
    c = gridnav.Costmap(g, 0.1, inscribed_radius=0.15, inflation_radius=0.6, cost_scaling_factor=4.0)
    costs = c.to_numpy()
    assert costs.shape == (18, 24) and costs.dtype == np.uint8 and not costs.flags.writeable
    d = gridnav.DistanceField(g).to_numpy() * 0.1
    for y in range(18):
        for x in range(24):
            expected = gridnav.inflation_cost(float(d[y, x]), 0.15, 0.6, 4.0)
            assert costs[y, x] == expected == c.cost(x, y)
    assert (costs[a] == gridnav.LETHAL_COST).all()
    assert np.array_equal(c.lethal().to_numpy() > 0, costs >= gridnav.INSCRIBED_COST)
    assert gridnav.inflation_cost(1.0, 0.15, 0.6, 4.0) == gridnav.FREE_COST
    unknown = gridnav.Grid(24, 18)
    unknown.set_blocked(0, 0)
    cu = gridnav.Costmap(g, 0.1, unknown=unknown)
    assert cu.cost(0, 0) in (gridnav.UNKNOWN_COST, gridnav.LETHAL_COST) and cu.resolution == 0.1
    assert (cu.width, cu.height) == (24, 18)
    assert cu.lethal(allow_unknown=True).blocked(0, 0) == bool(a[0, 0])
    with pytest.raises(ValueError, match="inflation_radius"):
        gridnav.Costmap(g, 0.1, inscribed_radius=1.0, inflation_radius=0.5)


def test_a_costmap_keeps_astar_off_the_walls():
    a = np.zeros((9, 30), dtype=bool)
    a[0, :] = True
    g = gridnav.Grid.from_numpy(a)
    c = gridnav.Costmap(g, 1.0, inflation_radius=4.0, cost_scaling_factor=0.8)
    plain = gridnav.Planner("astar", g).plan((1, 1), (28, 1))
    costed = gridnav.Planner("astar", c.lethal(), costmap=c, cost_multiplier=4.0).plan((1, 1), (28, 1))
    assert plain.cells[:, 1].max() == 1 and costed.cells[:, 1].max() >= 4
    assert costed.stats["cost"] > costed.length > plain.length == plain.stats["cost"]
    o = gridnav.PlannerOptions()
    o.cost_multiplier = 4.0
    same = gridnav.Planner("dijkstra", c.lethal(), o, costmap=c).plan((1, 1), (28, 1))
    assert same.stats["cost"] == pytest.approx(costed.stats["cost"])
    with pytest.raises(ValueError, match="size"):
        gridnav.Planner("astar", gridnav.Grid(5, 5), costmap=c)


@pytest.mark.skipif(not os.path.isdir(BARN), reason="the shared BARN data is not beside the checkout")
def test_barn_suite_runs_the_evaluation_worlds_as_the_command_line_does():
    barn = gridnav.read_barn(os.path.join(BARN, "all_300_grids.npy"), os.path.join(BARN, "metadata.json"))
    rs = gridnav.barn_suite(barn, dwa="improved", evaluation_only=True, jobs=2)
    assert len(rs) == 1 and isinstance(rs[0], gridnav.BarnResult)
    r = rs[0]
    assert r.evaluation == "improved" and not r.known and r.worlds == list(range(0, 300, 6))
    assert len(r.reached) == 50 and r.success_ci[0] <= r.success_rate <= r.success_ci[1]
    assert [w for w, _ in r.failures] == [w for w, ok in zip(r.worlds, r.reached) if not ok]
    assert r.collision_rate == sum(why == "collision" for _, why in r.failures) / 50
    assert 0.0 < r.score <= 0.5  # at most optimal / (2 optimal)
    assert 0.0 <= r.tuning_success_rate <= 1.0 and 0.0 <= r.held_out_success_rate <= 1.0
    cli = os.environ.get("GRIDNAV_CLI")
    if cli:
        out = subprocess.run([cli, "bench", "barn", "--data", BARN, "--worlds", "eval", "--dwa", "improved", "--json",
                              "--jobs", "2"], capture_output=True, text=True).stdout
        row = json.loads(out.splitlines()[0])
        assert (row["success_rate"], row["score"]) == (r.success_rate, r.score)
        assert [tuple(f) for f in row["failures"]] == r.failures
