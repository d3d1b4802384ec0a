"""The Python API's contract: safe numpy conversions, parity with the C++ parameter structs,
docstrings everywhere, scenarios built in Python, the .scen reader, and one version."""
import inspect
import json
import os
import re
import subprocess

import numpy as np
import pytest

import gridnav

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DATA = os.path.join(ROOT, "tests", "data")
ARENA = os.path.join(DATA, "movingai", "arena.map")
SCENARIOS = os.path.join(ROOT, "experiments", "scenarios")


# ---- conversions ----

def test_from_numpy_integers_and_bools_are_nonzero_blocked():
    a = np.array([[0, 256], [-1, 0]], dtype=np.int64)  # 256 was cast to uint8 0: free
    g = gridnav.Grid.from_numpy(a)
    assert g.blocked(1, 0) and g.blocked(0, 1) and not g.blocked(0, 0)
    assert gridnav.Grid.from_numpy(np.array([[0, 2**63]], dtype=np.uint64)).count_blocked() == 1
    assert gridnav.Grid.from_numpy(np.array([[True, False]])).count_blocked() == 1
    occupancy = np.array([[0, 50, 65, 100]], dtype=np.int8)
    assert gridnav.Grid.from_numpy(occupancy, threshold=65).to_numpy().tolist() == [[0, 0, 1, 1]]


def test_from_numpy_floats_need_a_threshold_and_nan_is_refused():
    a = np.array([[0.0, 0.9], [0.2, 1.0]])
    with pytest.raises(ValueError, match="threshold"):
        gridnav.Grid.from_numpy(a)
    assert gridnav.Grid.from_numpy(a, threshold=0.5).to_numpy().tolist() == [[0, 1], [0, 1]]
    a[1, 0] = np.nan
    with pytest.raises(ValueError, match="NaN at row 1, column 0"):
        gridnav.Grid.from_numpy(a, threshold=0.5)
    with pytest.raises(ValueError, match="threshold must be a finite"):
        gridnav.Grid.from_numpy(np.zeros((2, 2)), threshold=float("inf"))
    with pytest.raises(TypeError, match="dtype"):
        gridnav.Grid.from_numpy(np.array([["a", "b"]]))


def test_from_numpy_reads_any_memory_order():
    rng = np.random.default_rng(3)
    a = (rng.random((9, 13)) < 0.3).astype(np.uint8)
    expected = gridnav.Grid.from_numpy(np.ascontiguousarray(a))
    assert gridnav.Grid.from_numpy(np.asfortranarray(a)) == expected
    big = np.zeros((18, 26), dtype=np.int32)
    big[::2, ::2] = a
    assert gridnav.Grid.from_numpy(big[::2, ::2]) == expected  # a strided view
    assert gridnav.Grid.from_numpy(a.T.copy().T) == expected
    assert np.array_equal(gridnav.Grid.from_numpy(a[::-1]).to_numpy(), a[::-1])


def test_distance_field_is_exact_and_a_view():
    rng = np.random.default_rng(5)
    a = rng.random((15, 21)) < 0.1
    a[7, 10] = True
    field = gridnav.DistanceField(gridnav.Grid.from_numpy(a))
    d = field.to_numpy()
    assert d.shape == (15, 21) and d.dtype == np.float32 and not d.flags.writeable and not d.flags.owndata
    ys, xs = np.nonzero(a)
    for y in range(15):
        for x in range(21):
            brute = np.sqrt(((xs - x) ** 2 + (ys - y) ** 2).min())
            assert d[y, x] == pytest.approx(brute, abs=1e-5)
            assert field.distance(x, y) == d[y, x]
            nx, ny = field.nearest(x, y)
            assert a[ny, nx] and np.hypot(nx - x, ny - y) == pytest.approx(brute, abs=1e-5)
    del field
    assert d[7, 10] == 0.0  # the view keeps its field alive
    empty = gridnav.DistanceField(gridnav.Grid(4, 3))
    assert not empty.has_obstacle and np.isinf(empty.to_numpy()).all() and empty.nearest(0, 0) is None
    with pytest.raises(IndexError):
        empty.distance(4, 0)


def test_scen_reader_gives_the_optimum():
    m = gridnav.load_map(ARENA)
    queries = gridnav.read_scen(ARENA + ".scen")
    assert len(queries) > 10 and queries[0].map_height == m.grid.height
    planner = gridnav.Planner("jps", m.grid)
    for q in queries[::7]:
        r = planner.plan(q.start_cell, q.goal_cell)
        assert r.ok and r.length == pytest.approx(q.optimal, abs=1e-4), q.line
        assert q.start_cell == (q.start[0], m.grid.height - 1 - q.start[1])
    with pytest.raises(gridnav.ParseError, match="x.scen:2"):
        gridnav.parse_scen("version 1\nnot a query\n", "x.scen")


# ---- scenarios, movers, the navigator ----

def test_scenario_movers_are_objects():
    s = gridnav.read_scenario(os.path.join(SCENARIOS, "crossing_mover.yaml"))
    movers = s.movers
    assert len(movers) >= 1 and isinstance(movers[0], gridnav.Mover)
    mv = movers[0]
    assert mv.waypoints.shape[1] == 2 and mv.speed > 0
    x0, y0 = mv.position(0.0)
    x1, y1 = mv.position(0.5)
    assert np.hypot(x1 - x0, y1 - y0) == pytest.approx(0.5 * mv.speed, rel=1e-6)
    assert np.hypot(*mv.velocity(0.5)) == pytest.approx(mv.speed)


def corridor_scenario(start=(1.5, 5.0, 0.0), goal=(27.5, 5.0), **kwargs):
    a = np.zeros((10, 30), dtype=bool)
    a[0, :] = a[-1, :] = True
    return gridnav.Scenario(gridnav.Grid.from_numpy(a), start, goal, **kwargs)


def test_a_scenario_built_in_python_runs():
    mover = gridnav.Mover([(15.0, 1.8), (15.0, 8.2)], speed=0.3, radius=0.4)
    s = corridor_scenario(movers=[mover], time_limit=120.0, name="corridor")
    assert s.name == "corridor" and s.known == s.truth and len(s.movers) == 1 and s.cell_shape == "square"
    r = gridnav.run_episode(s)
    assert r.success and not r.collision and r.summary["success"]
    assert r.time_s == pytest.approx(r.summary["time_s"]) and r.steps == len(r.trace["t"])
    again = gridnav.run_episode(s)
    assert gridnav.trace_json(s, r) == gridnav.trace_json(s, again)


def test_a_scenario_built_in_python_is_checked():
    with pytest.raises(ValueError, match="the start is inside an obstacle"):
        corridor_scenario(start=(1.5, 0.5, 0.0))
    with pytest.raises(ValueError, match="the goal is inside an obstacle or outside the map"):
        corridor_scenario(goal=(31.5, 5.0))
    with pytest.raises(ValueError, match="the start is not finite"):
        corridor_scenario(start=(float("nan"), 5.0, 0.0))
    with pytest.raises(ValueError, match="time_limit"):
        corridor_scenario(time_limit=float("nan"))
    with pytest.raises(ValueError, match="cell_shape"):
        corridor_scenario(cell_shape="hexagon")
    with pytest.raises(ValueError, match="sensor_noise"):
        corridor_scenario(sensor_noise=-1.0)
    with pytest.raises(ValueError, match="waypoint"):
        gridnav.Mover([(1.0, 1.0)])
    with pytest.raises(ValueError):
        gridnav.Mover([(1.0, 1.0), (2.0, 1.0)], speed=0.0)
    known_bigger = gridnav.Grid(30, 10, True)
    with pytest.raises(ValueError, match="known"):
        corridor_scenario(known=known_bigger)
    bad = gridnav.NavigatorParams()
    bad.lookahead = -1.0
    with pytest.raises(ValueError, match="lookahead"):
        corridor_scenario(navigator=bad)


def test_navigator_starts_from_its_scenario_and_refuses_a_step_before():
    s = corridor_scenario()
    nav = gridnav.Navigator(s)
    with pytest.raises(RuntimeError, match="before start"):
        nav.step(s.start, (0.0, 0.0), 0.0)
    assert nav.start() and nav.has_path
    assert tuple(nav.reference[0, :2]) == pytest.approx(s.start[:2], abs=0.51)
    assert nav.belief == s.known
    step = nav.step(s.start, (0.0, 0.0), 0.0)
    assert step.command[0] >= 0.0 and step.replan_reason == ""


# ---- parity with the C++ structs ----

def struct_fields(header, struct):
    """The data members of `struct` in a C++ header, by reading it (so a new field needs its property)."""
    text = open(os.path.join(ROOT, "include", "gridnav", header)).read()
    body = text[text.index("struct " + struct + " {"):]
    body = body[: body.index("\n};")]
    fields = []
    for line in body.split("\n")[1:]:
        code = line.split("//")[0].strip()
        m = re.match(r"^(?:[\w:<>]+\s+)+(\w+)(?:\s*=\s*[^;]+|\{[^}]*\})?;$", code)
        if m and "(" not in code:
            fields.append(m.group(1))
    return fields


@pytest.mark.parametrize("header,struct,cls", [
    ("control/dwa.hpp", "RobotParams", gridnav.RobotParams),
    ("control/dwa.hpp", "DwaParams", gridnav.DwaParams),
    ("sim/tracker.hpp", "TrackerParams", gridnav.TrackerParams),
    ("sim/navigator.hpp", "NavigatorParams", gridnav.NavigatorParams),
])
def test_every_cpp_parameter_field_has_its_property(header, struct, cls):
    fields = struct_fields(header, struct)
    assert len(fields) >= 5, fields
    missing = [f for f in fields if not isinstance(getattr(cls, f, None), property)]
    assert not missing, f"{struct} fields without a Python property: {missing}"
    obj = cls()
    for name in cls.names:  # each table row reads and writes its field
        value = getattr(obj, name)
        setattr(obj, name, value)
        assert getattr(obj, name) == value


def test_planner_options_drive_the_planner():
    o = gridnav.PlannerOptions()
    assert o.pruning and o.weight == "one-plus-sine" and o.heuristic == "euclidean"
    o.weight = "none"
    with pytest.raises(ValueError, match="weight"):
        o.weight = "cubic"
    with pytest.raises(ValueError, match="turn_penalty"):
        o.turn_penalty = -1.0
    g = gridnav.load_map(ARENA).grid
    a = gridnav.Planner("jps-improved", g, options=o).plan((5, 5), (45, 40))
    b = gridnav.Planner("jps-improved", g, weight="none").plan((5, 5), (45, 40))
    assert a.length == b.length and a.stats["expanded"] == b.stats["expanded"]
    # The sine weight's scale k: 0 leaves the Euclidean heuristic alone (as weight "none").
    k = gridnav.PlannerOptions()
    assert k.weight_scale == 0.4  # the README rule's k, the default
    k.weight_scale = 0.0
    c = gridnav.Planner("jps-improved", g, options=k).plan((5, 5), (45, 40))
    assert c.length == b.length and c.stats["expanded"] == b.stats["expanded"]
    for bad in (-1.0, 11.0, float("nan")):
        with pytest.raises(ValueError, match="weight_scale must be in"):
            k.weight_scale = bad
    assert k.weight_scale == 0.0  # a refused value leaves it as it was
    n = gridnav.NavigatorParams()
    n.planner_options.pruning = False
    n.tracker.gate = 2.0
    assert not n.planner_options.pruning and n.tracker.gate == 2.0
    t = gridnav.TrackerParams()
    t.beta = 3.9
    with pytest.raises(ValueError, match="beta"):
        t.validate()


# ---- documentation and version ----

def public_objects():
    for name in gridnav.__all__:
        obj = getattr(gridnav, name)
        if name.startswith("__"):
            continue
        yield name, obj
        if inspect.isclass(obj) and obj is not gridnav.ParseError:
            for attr, member in vars(obj).items():
                if attr.startswith("_"):
                    continue
                yield f"{name}.{attr}", member


def described(obj):
    doc = getattr(obj, "__doc__", None) or ""
    if isinstance(obj, property):
        doc = obj.fget.__doc__ if obj.__doc__ is None and obj.fget is not None else obj.__doc__ or ""
    # pybind11 puts the signature first; a description must follow it.
    lines = [ln for ln in doc.split("\n") if ln.strip() and not re.match(r"^\w+\(.*\) -> ", ln)
             and not re.match(r"^\d+\. \w+\(", ln) and ln.strip() != "Overloaded function."]
    return bool(lines)


def test_every_public_name_has_a_docstring():
    missing = [name for name, obj in public_objects() if not described(obj)]
    assert not missing, f"without a docstring: {missing}"


def test_one_version_everywhere():
    cmake = open(os.path.join(ROOT, "CMakeLists.txt")).read()
    version = re.search(r"project\(gridnav VERSION ([\d.]+)", cmake).group(1)
    assert gridnav.__version__ == version
    citation = open(os.path.join(ROOT, "CITATION.cff")).read()
    assert re.search(r"^version: ([\d.]+)$", citation, re.M).group(1) == version
    cli = os.environ.get("GRIDNAV_CLI")
    if cli:
        out = subprocess.run([cli, "--version"], capture_output=True, text=True, check=True).stdout
        assert out.strip() == "gridnav " + version


def test_a_footprint_polygon_reads_back_and_a_bad_one_is_refused():
    r = gridnav.RobotParams()
    assert r.footprint == [] and r.inscribed_radius() == r.radius
    r.footprint = [(0.254, 0.215), (-0.254, 0.215), (-0.254, -0.215), (0.254, -0.215)]
    assert r.footprint[0] == pytest.approx((0.254, 0.215))
    assert r.inscribed_radius() == pytest.approx(0.215)
    assert r.bounding_radius() == pytest.approx(0.33277, abs=1e-5)
    with pytest.raises(ValueError, match="at least 3 vertices"):
        r.footprint = [(1.0, 0.0), (0.0, 1.0)]
    with pytest.raises(ValueError, match="cross"):
        r.footprint = [(1, 1), (-1, -1), (1, -1), (-1, 1)]
    assert len(r.footprint) == 4  # the refused one left it as it was


def test_ros_parameter_files_as_the_cli_reads_them(tmp_path):
    dwa = tmp_path / "dwa.yaml"
    dwa.write_text("DWAPlannerROS:\n  max_vel_x: 0.55\n  acc_lim_x: 2.5\n  occdist_scale: 0.02\n")
    costmap = tmp_path / "costmap.yaml"
    costmap.write_text('footprint: "[[0.3, 0.2], [-0.3, 0.2], [-0.3, -0.2], [0.3, -0.2]]"\n')
    base = gridnav.suite_navigator(True)
    nav, applied, unmatched = gridnav.apply_ros_params([str(dwa), str(costmap)], base)
    assert nav.dwa.robot.v_max == 0.55 and nav.dwa.robot.accel == 2.5
    assert len(nav.dwa.robot.footprint) == 4
    assert base.dwa.robot.v_max == 1.0  # a copy: the argument is left as it was
    assert applied[0] == f"{dwa}:2: max_vel_x -> robot.v_max = 0.55"
    assert unmatched == [f"{dwa}:4: occdist_scale: scoring bias: our critics score heading, clearance and velocity, normalized"]
    bad = tmp_path / "bad.yaml"
    bad.write_text("max_vel_x: fast\n")
    with pytest.raises(gridnav.ParseError, match="bad.yaml:1"):
        gridnav.apply_ros_params([str(bad)], base)


def test_the_dynamic_suite_runs_from_python_as_the_command_line_does():
    rs = gridnav.dynamic_suite(count=3, seed=2, dwa="both", jobs=2)
    assert [(r.evaluation, r.level) for r in rs] == [
        (e, l) for e in ("classic", "improved") for l in ("easy", "medium", "hard")]
    first = rs[0]
    assert first.paired is None and rs[3].paired.startswith("improved alone on")
    assert first.worlds == 3 and len(first.reached) == 3 and first.movers == 5
    assert isinstance(first, gridnav.DynamicLevelResult)
    lo, hi = first.success_ci
    assert lo <= first.success_rate <= hi
    assert first.collision_ci[0] <= first.collision_rate <= first.collision_ci[1]
    assert first.success_rate + first.collision_rate + first.timeout_rate == pytest.approx(1.0)
    assert first.speeds == (0.2, 0.5) and first.mean_time_s > 0.0 and first.wall_s > 0.0
    assert first.mcnemar_p is None and 0.0 <= rs[3].mcnemar_p <= 1.0
    assert rs[5].cycle_us[0] > 0.0 and rs[5].cycle_us[0] <= rs[5].cycle_us[2]
    cli = os.environ.get("GRIDNAV_CLI")
    if cli:  # the same worlds, the same outcomes
        out = subprocess.run([cli, "bench", "dynamic", "--count", "3", "--seed", "2", "--json", "--jobs", "2"],
                             capture_output=True, text=True, check=True).stdout
        rows = [json.loads(line) for line in out.splitlines()]
        for row, r in zip(rows, rs):
            assert (row["dwa"], row["level"]) == (r.evaluation, r.level)
            assert row["success_rate"] == r.success_rate and row["collision_rate"] == r.collision_rate
            assert (row["collisions_moving"], row["collisions_hit"]) == (r.collisions_moving, r.collisions_hit)
            assert row.get("paired") == r.paired
    with pytest.raises(ValueError, match="dwa must be classic, improved or both"):
        gridnav.dynamic_suite(count=1, dwa="best")
    with pytest.raises(ValueError, match="count must be at least 1"):
        gridnav.dynamic_suite(count=0)
    with pytest.raises(ValueError, match="--dwa-set"):
        gridnav.dynamic_suite(count=1, dwa_set="{stand_tim: 2}")
    assert gridnav.dynamic_navigator(True).dwa.robot.radius == 0.25


def test_the_phase_draws_run_from_python_as_the_command_line_does():
    s = gridnav.read_scenario(os.path.join(SCENARIOS, "simple_dynamic.yaml"))
    rs = gridnav.phases_suite([s], phases=2, seed=3, dwa="both", jobs=2)
    assert [(r.scenario, r.evaluation) for r in rs] == [("simple_dynamic", "classic"), ("simple_dynamic", "improved")]
    assert isinstance(rs[0], gridnav.PhasesResult) and rs[0].paired is None and rs[1].paired
    for r in rs:
        assert r.phases == 2 and r.seed == 3 and len(r.reached) == 2
        assert r.success_ci[0] <= r.success_rate <= r.success_ci[1]
        assert [d for d, _ in r.failures] == [i for i, ok in enumerate(r.reached) if not ok]
        assert r.collisions_moving + r.collisions_hit == sum(why == "collision" for _, why in r.failures)
    cli = os.environ.get("GRIDNAV_CLI")
    if cli:
        out = subprocess.run([cli, "bench", "phases", os.path.join(SCENARIOS, "simple_dynamic.yaml"), "--phases", "2",
                              "--seed", "3", "--json", "--jobs", "2"], capture_output=True, text=True, check=True).stdout
        rows = [json.loads(line) for line in out.splitlines()]
        assert [(row["success_rate"], row.get("paired")) for row in rows] == [(r.success_rate, r.paired) for r in rs]
        assert [[tuple(f) for f in row["failures"]] for row in rows] == [r.failures for r in rs]
    with pytest.raises(ValueError, match="phases must be 1..100000"):
        gridnav.phases_suite([s], phases=0)
