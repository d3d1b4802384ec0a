"""The Python module: numpy round trips, every planner against Dijkstra, smoothing, DWA, episodes,
and errors as Python exceptions with the library's messages."""
import json
import os
import subprocess

import numpy as np
import pytest

import gridnav

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DATA = os.path.join(ROOT, "tests", "data")
ARENA = os.path.join(DATA, "movingai", "arena.map")
SCENARIOS = os.path.join(ROOT, "experiments", "scenarios")


def random_grid(rng, w, h, density):
    a = (rng.random((h, w)) < density).astype(np.uint8)
    a[0, 0] = a[h - 1, w - 1] = 0
    return a


def test_numpy_round_trip_and_view():
    rng = np.random.default_rng(1)
    a = random_grid(rng, 37, 23, 0.3)
    g = gridnav.Grid.from_numpy(a)
    assert (g.width, g.height) == (37, 23)
    assert g.count_blocked() == int(a.sum())
    v = g.to_numpy()
    assert v.shape == (23, 37) and v.dtype == np.uint8
    assert np.array_equal(v, a)
    assert not v.flags.writeable and not v.flags.owndata  # a view of the grid's bytes, no copy
    assert g.blocked(3, 5) == bool(a[5, 3])  # row y, column x
    with pytest.raises(ValueError):
        v[0, 0] = 1
    del g
    assert v.sum() == a.sum()  # the view keeps its grid alive
    assert gridnav.Grid.from_numpy(a.astype(bool)) == gridnav.Grid.from_numpy(a)


def test_grid_errors():
    with pytest.raises(ValueError, match="2-D array"):
        gridnav.Grid.from_numpy(np.zeros(5))
    g = gridnav.Grid(4, 3)
    assert g.blocked(-1, 0)  # outside is blocked
    with pytest.raises(IndexError, match="outside the map"):
        g.set_blocked(4, 0)


def test_every_planner_matches_dijkstra_on_random_maps():
    rng = np.random.default_rng(7)
    optimal = {"dijkstra", "astar", "jps", "jps-plus", "jps2", "jps2-plus", "subgoal"}
    for trial in range(60):
        a = random_grid(rng, 24, 18, 0.25)
        g = gridnav.Grid.from_numpy(a)
        ref = gridnav.Planner("dijkstra", g).plan((0, 0), (23, 17))
        for name in gridnav.planner_names():
            r = gridnav.Planner(name, g).plan((0, 0), (23, 17), record_expanded=True)
            assert r.ok == ref.ok, (trial, name)
            if not r.ok:
                assert r.status == "no_path"
                continue
            cells = r.cells
            assert tuple(cells[0]) == (0, 0) and tuple(cells[-1]) == (23, 17)
            steps = np.abs(np.diff(cells, axis=0))
            assert steps.max() <= 1 and (steps.sum(axis=1) > 0).all()
            assert not any(a[y, x] for x, y in cells)
            assert r.length == pytest.approx(gridnav.path_length(cells))
            assert len(r.expanded) == r.stats["expanded"]
            if name in optimal:
                assert r.length == pytest.approx(ref.length, abs=1e-9), (trial, name)
            else:
                assert r.length >= ref.length - 1e-9


def test_movingai_map_and_scen_optimum():
    m = gridnav.load_map(ARENA)
    assert m.format == "movingai" and m.resolution == 1.0
    with open(ARENA + ".scen") as f:
        q = f.read().split("\n")[-2].split()
    h = m.grid.height
    start, goal = (int(q[4]), h - 1 - int(q[5])), (int(q[6]), h - 1 - int(q[7]))  # .scen y is down
    r = gridnav.Planner("jps", m.grid).plan(start, goal)
    assert r.ok and r.length == pytest.approx(float(q[8]), abs=1e-4)


def test_statuses_not_exceptions_for_queries():
    g = gridnav.Grid.from_numpy(np.array([[0, 0, 0], [0, 1, 0], [0, 0, 0]]))
    p = gridnav.Planner("astar", g)
    assert p.plan((1, 1), (2, 2)).status == "start_occupied"
    assert p.plan((0, 0), (5, 5)).status == "goal_out_of_bounds"
    assert not p.plan((0, 0), (1, 1)).ok


def test_planner_option_errors():
    g = gridnav.Grid(5, 5)
    with pytest.raises(ValueError, match="unknown planner 'nope'"):
        gridnav.Planner("nope", g)
    with pytest.raises(ValueError, match="weight must be"):
        gridnav.Planner("jps-improved", g, weight="cubic")
    with pytest.raises(ValueError, match="turn_penalty"):
        gridnav.Planner("bijps", g, turn_penalty=float("nan"))
    with pytest.raises(ValueError, match="time_budget_ms"):
        gridnav.Planner("jps", g).plan((0, 0), (4, 4), time_budget_ms=-1)


def test_smoothing_keeps_its_clearance():
    m = gridnav.load_map(ARENA)
    r = gridnav.Planner("jps-improved", m.grid).plan((5, 5), (45, 40))
    s = gridnav.smooth_path(r.waypoints, m.grid, radius=0.7072)
    assert not s.fallback
    assert s.min_clearance >= 0.7072
    assert s.samples.shape[1] == 5
    assert np.allclose(s.samples[0, :2], [5.5, 5.5]) and np.allclose(s.samples[-1, :2], [45.5, 40.5])
    assert s.length == pytest.approx(s.polyline_length * (1 + s.length_increase))
    with pytest.raises(ValueError, match="sample_spacing"):
        gridnav.smooth_path(r.waypoints, m.grid, sample_spacing=0)
    with pytest.raises(ValueError, match="more than 1e7 points"):  # it hung (issue 13)
        gridnav.smooth_path(r.waypoints, m.grid, sample_spacing=1e-300)
    kept = gridnav.smooth_path(r.waypoints, m.grid, radius=0.7072, keep_path_clearance=2.0)
    assert kept.min_clearance >= 0.7072 and np.allclose(kept.samples[-1, :2], [45.5, 40.5])
    with pytest.raises(ValueError, match="keep_path_clearance"):
        gridnav.smooth_path(r.waypoints, m.grid, keep_path_clearance=float("nan"))
    # The interpolating curve passes through its polygon: never shorter than the polyline.
    inter = gridnav.smooth_path(r.waypoints, m.grid, radius=0.7072, spline="interpolate")
    assert not inter.fallback and inter.min_clearance >= 0.7072
    assert inter.length_increase >= -1e-9 > s.length_increase
    assert inter.through.shape == inter.control.shape and np.allclose(inter.through[0], inter.control[0])
    assert np.allclose(s.through, s.control)  # approximating: the polygon is the control points
    with pytest.raises(ValueError, match="approximate or interpolate"):
        gridnav.smooth_path(r.waypoints, m.grid, spline="bezier")


def test_dwa_cycle_and_its_critics():
    g = gridnav.Grid(40, 40)
    params = gridnav.DwaParams.preset("improved")
    d = gridnav.DwaPlanner(g, 0.25, (0.0, 0.0), params)
    out = d.plan((2.0, 5.0, 0.0), (0.0, 0.0), (8.0, 5.0))
    assert out["ok"] and out["command"][0] > 0.0  # drives towards the goal ahead
    n = len(out["samples"])
    assert out["admissible"].dtype == bool and len(out["admissible"]) == n == len(out["score"])
    assert set(out["critics"]) >= {"heading", "clearance", "velocity"}
    mover = gridnav.MovingObstacle((2.6, 5.0), (-0.5, 0.0), radius=0.3)
    blocked = d.plan((2.0, 5.0, 0.0), (0.0, 0.0), (8.0, 5.0), movers=[mover])
    assert blocked["admissible_count"] < out["admissible_count"]
    assert out["way_out"] and params.contingency and params.evasion_manoeuvres
    # goal_arrival: at 0.6 m/s, 1 m before the goal, the rollouts through it score the best heading
    score = lambda r: r["critics"]["heading"][1]  # noqa: E731 (raw)
    unknown = d.plan((7.0, 5.0, 0.0), (0.6, 0.0), (8.0, 5.0))
    arrives = d.plan((7.0, 5.0, 0.0), (0.6, 0.0), (8.0, 5.0), goal_tolerance=0.3)
    assert params.goal_arrival and (score(arrives) > score(unknown) + 1e-9).any()  # some arrive
    assert (score(arrives) >= score(unknown) - 1e-12).all()  # and none scores worse
    with pytest.raises(ValueError, match="goal_tolerance"):
        d.plan((7.0, 5.0, 0.0), (0.6, 0.0), (8.0, 5.0), goal_tolerance=-1.0)
    bad = gridnav.DwaParams.preset("classic")
    bad.dt = float("nan")
    with pytest.raises(ValueError, match="dt"):
        gridnav.DwaPlanner(g, 0.25, (0.0, 0.0), bad)
    with pytest.raises(ValueError, match="classic, improved, paper"):
        gridnav.DwaParams.preset("fast")
    # With a costmap read, the clearance critic follows its inflation costs near a wall.
    walled = gridnav.Grid(40, 40)
    for x in range(40):
        walled.set_blocked(x, 24, True)
    plain, costed = gridnav.DwaPlanner(walled, 0.25), gridnav.DwaPlanner(walled, 0.25)
    costed.read_costmap(gridnav.Costmap(walled, 0.25, inscribed_radius=0.4, inflation_radius=2.0, cost_scaling_factor=2.0))
    a = plain.plan((2.0, 5.0, 0.5), (0.3, 0.0), (8.0, 5.0))["critics"]["clearance"][1]
    b = costed.plan((2.0, 5.0, 0.5), (0.3, 0.0), (8.0, 5.0))["critics"]["clearance"][1]
    assert len(a) == len(b) and not np.allclose(a, b)
    # A mover at NaN was silently ignored (every comparison with NaN is false).
    nan = gridnav.MovingObstacle((float("nan"), 5.0), (0.0, 0.0), radius=0.3)
    with pytest.raises(ValueError, match="mover 0: position or velocity not finite"):
        d.plan((2.0, 5.0, 0.0), (0.0, 0.0), (8.0, 5.0), movers=[nan])
    with pytest.raises(ValueError, match="mover 0: its size must be finite and > 0"):
        d.plan((2.0, 5.0, 0.0), (0.0, 0.0), (8.0, 5.0), movers=[gridnav.MovingObstacle((3.0, 5.0), radius=0.0)])
    with pytest.raises(ValueError, match="the pose is not finite"):
        d.plan((2.0, float("inf"), 0.0), (0.0, 0.0), (8.0, 5.0))


def test_dwa_params_are_the_tables():
    p = gridnav.DwaParams.preset("improved")
    assert p.normalization == "sum" and p.safe_stop and p.mover_braking and p.stand_time == 3.0
    p.normalization = "minmax"
    assert p.normalization == "minmax"
    with pytest.raises(ValueError, match="none, sum or minmax"):
        p.normalization = "max"
    p.v_samples = 21
    assert p.v_samples == 21
    assert "[s]" in gridnav.DwaParams.stand_time.__doc__ and "valid: in [0, 100]" in gridnav.DwaParams.stand_time.__doc__
    assert gridnav.RobotParams.accel.__doc__.startswith("linear acceleration")
    p.robot.accel = -1.0
    with pytest.raises(ValueError, match="robot.accel"):
        p.validate()
    n = gridnav.read_scenario(os.path.join(SCENARIOS, "u_trap.yaml")).navigator
    assert n.planner == "jps-improved" and n.lookahead > 0 and isinstance(n.lane_gate, bool)
    assert "[m]" in gridnav.NavigatorParams.deviation.__doc__
    n.sample_spacing = 0.0
    with pytest.raises(ValueError, match="sample_spacing"):
        n.validate()


def test_episode_and_trace():
    s = gridnav.read_scenario(os.path.join(SCENARIOS, "u_trap.yaml"))
    r = gridnav.run_episode(s, record_search=True)
    assert r.success and r.summary["success"] and not r.summary["collision"]
    t = r.trace
    assert len(t["t"]) == r.summary["steps"]
    assert np.all(np.diff(t["t"]) > 0)
    driven = np.sum(np.hypot(np.diff(t["x"]), np.diff(t["y"])))
    assert driven == pytest.approx(r.summary["path_length"], rel=0.05)
    assert t["plans"][0]["reason"] == "start" and len(t["plans"][0]["expanded"]) > 0
    assert np.hypot(t["x"][-1] - s.goal[0], t["y"][-1] - s.goal[1]) <= 0.5
    again = gridnav.run_episode(s, record_search=True)
    assert gridnav.trace_json(s, r) == gridnav.trace_json(s, again)  # same scenario, same trace


def test_navigator_cycle_by_cycle():
    s = gridnav.read_scenario(os.path.join(SCENARIOS, "u_trap.yaml"))
    nav = gridnav.Navigator(s)
    assert nav.start(s.start, s.goal)
    assert len(nav.jump_points) >= 2 and nav.reference.shape[1] == 5
    pose, v, w = list(s.start), 0.0, 0.0
    dt = 0.1
    for k in range(50):  # drive its commands with the unicycle model
        step = nav.step(tuple(pose), (v, w), k * dt)
        v, w = step.command
        pose[2] += w * dt
        pose[0] += v * np.cos(pose[2]) * dt
        pose[1] += v * np.sin(pose[2]) * dt
    assert np.hypot(pose[0] - s.start[0], pose[1] - s.start[1]) > 0.5  # it drove off


def test_navigator_tracks_the_movers_it_sees():
    # The crossing mover: the navigator's tracks come from its sensor; once tracked, the velocity
    # estimate is the mover's (0.6 m/s along y).
    s = gridnav.read_scenario(os.path.join(SCENARIOS, "crossing_mover.yaml"))
    nav = gridnav.Navigator(s)
    assert nav.start(s.start, s.goal)
    pose, v, w, speeds = list(s.start), 0.0, 0.0, []
    for k in range(60):
        step = nav.step(tuple(pose), (v, w), k * 0.1)
        assert step.tracked.shape[1] == 4
        if len(step.tracked):
            speeds.append(np.hypot(step.tracked[0, 2], step.tracked[0, 3]))
        v, w = step.command
        pose[2] += w * 0.1
        pose[0] += v * np.cos(pose[2]) * 0.1
        pose[1] += v * np.sin(pose[2]) * 0.1
    assert speeds and speeds[-1] == pytest.approx(0.6, abs=0.05)
    assert isinstance(step.evasive, bool) and isinstance(step.holding, bool)


def test_file_errors_name_file_and_line(tmp_path):
    bad = tmp_path / "bad.map"
    bad.write_text("type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n")
    with pytest.raises(gridnav.ParseError) as e:
        gridnav.load_map(str(bad))
    assert e.value.file == str(bad) and e.value.line == 6
    assert str(bad) + ":6:" in str(e.value)
    assert isinstance(e.value, ValueError)
    scenario = tmp_path / "s.yaml"
    scenario.write_text("map: nowhere.txt\nstart: [0.5, 0.5, 0]\ngoal: [1.5, 0.5]\n")
    with pytest.raises(gridnav.ParseError, match="cannot open"):
        gridnav.read_scenario(str(scenario))


def test_a_long_episode_stops_on_a_signal():
    # The episode runs with the GIL released; Python's signal handlers still run (every 50
    # cycles), and the exception one raises comes out of run_episode. (This checks the plumbing;
    # that the check stops the episode between cycles is the C++ test
    # Episode.AnInterruptCheckStopsItBetweenCycles.)
    import signal

    class Stop(Exception):
        pass

    def handler(signum, frame):
        raise Stop()

    s = gridnav.read_scenario(os.path.join(SCENARIOS, "complex_dynamic.yaml"))
    old = signal.signal(signal.SIGALRM, handler)
    try:
        signal.setitimer(signal.ITIMER_REAL, 0.005)
        with pytest.raises(Stop):
            gridnav.run_episode(s)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)


def test_npy_file_row_zero_is_the_top_as_the_readme_says(tmp_path):
    # One convention, written once (README, "The y convention"): a .npy file is read as a picture
    # (row 0 at the top, flipped on reading); Grid.from_numpy takes an array already y up.
    a = np.zeros((3, 4), dtype=bool)
    a[0, 1] = True  # the file's first row: the top of the map
    path = tmp_path / "m.npy"
    np.save(path, a)
    m = gridnav.load_map(str(path))
    assert m.grid.blocked(1, 2) and not m.grid.blocked(1, 0)
    assert np.array_equal(m.grid.to_numpy(), gridnav.Grid.from_numpy(np.flipud(a)).to_numpy())


def test_unknown_cells_of_a_ros_map(tmp_path):
    (tmp_path / "m.pgm").write_bytes(b"P5\n4 2\n255\n" + bytes([254, 254, 205, 0]) * 2)
    (tmp_path / "m.yaml").write_text("image: m.pgm\nresolution: 0.5\norigin: [0, 0, 0]\nnegate: 0\n"
                                     "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    m = gridnav.load_map(str(tmp_path / "m.yaml"))
    assert [m.unknown.blocked(x, 0) for x in range(4)] == [False, False, True, False]
    assert [m.grid.blocked(x, 0) for x in range(4)] == [False, False, True, True]
    assert gridnav.load_map(ARENA).unknown.width == 0


def test_load_map_takes_what_the_file_does_not_say(tmp_path):
    m = gridnav.load_map(ARENA, resolution=0.25, origin=(1.0, -2.0))
    assert m.has_resolution and m.resolution == 0.25 and m.origin == (1.0, -2.0, 0.0)
    p = tmp_path / "p.npy"
    np.save(p, np.array([[0.9, 0.1], [0.0, 0.7]]))
    with pytest.raises(gridnav.ParseError, match="give a threshold"):
        gridnav.load_map(str(p))
    g = gridnav.load_map(str(p), threshold=0.5).grid
    assert [g.blocked(0, 1), g.blocked(1, 1), g.blocked(0, 0), g.blocked(1, 0)] == [True, False, False, True]
    with pytest.raises(ValueError, match="resolution must be a finite number"):
        gridnav.load_map(ARENA, resolution=float("nan"))


def test_path_poses_and_their_files_match_the_command_line(tmp_path):
    # A ROS map with an offset origin and a wall: the poses, the nav_msgs/Path and the CSV that
    # gridnav plan writes, made here from the Python planner's cells.
    w, h = 12, 8
    pixels = bytearray([254] * (w * h))
    for y in range(1, 7):
        pixels[y * w + 6] = 0  # a wall at x = 6 with a gap at the top and bottom rows
    (tmp_path / "m.pgm").write_bytes(b"P5\n%d %d\n255\n" % (w, h) + bytes(pixels))
    (tmp_path / "m.yaml").write_text("image: m.pgm\nresolution: 0.25\norigin: [1.5, -2.0, 0]\nnegate: 0\n"
                                     "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
    m = gridnav.load_map(str(tmp_path / "m.yaml"))
    r = gridnav.Planner("jps", m.grid).plan((1, 3), (10, 4))
    assert r.ok
    poses = gridnav.cell_path_poses(r.cells, m.resolution, m.origin[:2])
    assert poses.shape == (len(r.cells), 3)
    assert np.allclose(poses[0], [1.5 + 1.5 * 0.25, -2.0 + 3.5 * 0.25, poses[0, 2]])
    step = r.cells[1] - r.cells[0]
    assert poses[0, 2] == pytest.approx(np.arctan2(step[1], step[0]))
    assert poses[-1, 2] == poses[-2, 2]  # the last keeps the heading before it
    gridnav.write_poses_csv(str(tmp_path / "py.csv"), poses)
    nav = json.loads(gridnav.nav_path_json(poses, frame_id="odom"))
    assert nav["header"]["frame_id"] == "odom" and len(nav["poses"]) == len(poses)
    with pytest.raises(ValueError, match="pose 1 of the path is not finite"):
        gridnav.nav_path_json([[0, 0, 0], [float("nan"), 0, 0]])
    with pytest.raises(ValueError, match=r"\(n, 3\)"):
        gridnav.write_poses_csv(str(tmp_path / "bad.csv"), [[0, 0]])
    cli = os.environ.get("GRIDNAV_CLI")
    if cli:
        out = subprocess.run([cli, "plan", "--map", str(tmp_path / "m.yaml"), "--start", "1,3", "--goal", "10,4",
                              "--planner", "jps", "--format", "nav-path", "--csv", str(tmp_path / "cli.csv")],
                             capture_output=True, text=True, check=True).stdout
        assert (tmp_path / "cli.csv").read_text() == (tmp_path / "py.csv").read_text()
        assert out.strip() == gridnav.nav_path_json(poses)


def test_jps_plus_searches_as_jps_and_builds_its_table_once():
    rng = np.random.default_rng(22)
    a = random_grid(rng, 40, 30, 0.2)
    g = gridnav.Grid.from_numpy(a)
    plus, jps = gridnav.Planner("jps-plus", g), gridnav.Planner("jps", g)
    first = plus.plan((0, 0), (39, 29))
    ref = jps.plan((0, 0), (39, 29))
    assert first.ok == ref.ok
    if ref.ok:
        assert (first.waypoints == ref.waypoints).all()
        assert first.stats["expanded"] == ref.stats["expanded"]
    assert first.stats["preprocess_bytes"] >= 16 * 40 * 30 and first.stats["preprocess_us"] > 0
    again = plus.plan((0, 0), (39, 29))
    assert again.stats["preprocess_us"] == 0  # the table was current
    assert gridnav.Planner("jps", g).plan((0, 0), (39, 29)).stats["preprocess_bytes"] == 0
