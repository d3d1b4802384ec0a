"""The gridnav command line as a script would use it: exit codes, --json keys, error messages."""
import csv
import json
import math
import os
import shutil
import signal
import struct
import subprocess
import sys
import tempfile
import time
import unittest

GRIDNAV = sys.argv.pop(1)
DATA = os.path.abspath(sys.argv.pop(1))  # tests/data
ARENA = os.path.join(DATA, "movingai", "arena.map")
ARENA_SCEN = ARENA + ".scen"


def run(*args, timeout=300):
    p = subprocess.run([GRIDNAV, *args], capture_output=True, text=True, timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def scen_queries(path):
    with open(path) as f:
        lines = f.read().split("\n")[1:]
    return [l.split() for l in lines if l.strip()]


class Plan(unittest.TestCase):
    def test_json_matches_the_scen_optimum(self):
        q = scen_queries(ARENA_SCEN)[-1]
        for planner in ["dijkstra", "astar", "jps"]:
            code, out, err = run("plan", "--map", ARENA, "--start", f"{q[4]},{q[5]}",
                                 "--goal", f"{q[6]},{q[7]}", "--planner", planner, "--json")
            self.assertEqual(code, 0, err)
            j = json.loads(out)
            for key in ["status", "length", "expanded", "time_us", "fallback", "path"]:
                self.assertIn(key, j)
            self.assertEqual(j["status"], "ok")
            self.assertAlmostEqual(j["length"], float(q[8]), delta=1e-4)
            # Coordinates come back as the .scen writes them.
            self.assertEqual(j["path"][0], [int(q[4]), int(q[5])])
            self.assertEqual(j["path"][-1], [int(q[6]), int(q[7])])

    def test_preprocessed_planners_report_their_build(self):
        q = scen_queries(ARENA_SCEN)[-1]
        args = ["plan", "--map", ARENA, "--start", f"{q[4]},{q[5]}", "--goal", f"{q[6]},{q[7]}"]
        for planner, built in [("jps-plus", "jump table"), ("subgoal", "subgoal graph")]:
            code, out, err = run(*args, "--planner", planner, "--json")
            self.assertEqual(code, 0, err)
            j = json.loads(out)
            self.assertAlmostEqual(j["length"], float(q[8]), delta=1e-4)
            self.assertGreater(j["preprocess_bytes"], 0)
            code, out, err = run(*args, "--planner", planner)
            self.assertEqual(code, 0, err)
            self.assertIn(f"MiB {built} (before the search, not in its time)", out)

    def test_costmap_keeps_astar_off_the_walls_and_is_written_for_map_server(self):
        with tempfile.TemporaryDirectory() as d:
            room = os.path.join(d, "room.txt")
            with open(room, "w") as f:  # a 30 x 9 room, a wall along its bottom row
                f.write("\n".join(["." * 30] * 8 + ["#" * 30]) + "\n")
            base = ["plan", "--map", room, "--start", "1,1", "--goal", "28,1", "--json"]
            code, out, err = run(*base, "--planner", "astar")
            self.assertEqual(code, 0, err)
            plain = json.loads(out)
            stem = os.path.join(d, "costs")
            code, out, err = run(*base, "--planner", "astar", "--costmap", "--inflation-radius", "4",
                                 "--cost-scaling-factor", "0.8", "--cost-multiplier", "4", "--costmap-out", stem)
            self.assertEqual(code, 0, err)
            costed = json.loads(out)
            self.assertEqual(max(y for _, y in plain["path"]), 1)
            self.assertGreaterEqual(max(y for _, y in costed["path"]), 4)
            self.assertGreater(costed["cost"], costed["length"])
            self.assertEqual(plain["cost"], plain["length"])
            self.assertTrue(costed["costmap"]["costs_used"])
            # The costmap as map_server's raw mode: nav2's occupancy, lethal 100 on the wall row.
            with open(stem + ".yaml") as f:
                self.assertIn("mode: raw", f.read())
            code, out, err = run("plan", "--map", stem + ".yaml", "--start", "1,8", "--goal", "28,8",
                                 "--json", "--planner", "astar")
            self.assertEqual(code, 0, err)  # it reads back as a map
            code, out, err = run(*base, "--planner", "jps", "--costmap")
            self.assertEqual(code, 0, err)
            self.assertIn("lethal cells only", err)
            self.assertFalse(json.loads(out)["costmap"]["costs_used"])
            code, _, err = run(*base, "--costmap", "--cost-scaling-factor", "0")
            self.assertEqual(code, 2)

    def test_world_frame_nav_path_and_csv(self):
        with tempfile.TemporaryDirectory() as d:
            # A ROS map: 0.5 m cells, origin (-2, 1): cell (x, y) has its centre at (-1.75 + 0.5 x, 1.25 + 0.5 y).
            with open(os.path.join(d, "m.pgm"), "wb") as f:
                f.write(b"P5\n10 6\n255\n" + bytes([254] * 60))
            with open(os.path.join(d, "m.yaml"), "w") as f:
                f.write("image: m.pgm\nresolution: 0.5\norigin: [-2.0, 1.0, 0.0]\nnegate: 0\n"
                        "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
            m = os.path.join(d, "m.yaml")
            csv_path = os.path.join(d, "path.csv")
            code, out, err = run("plan", "--map", m, "--frame", "world", "--start=-1.6,1.4", "--goal", "2.6,3.9,1.5",
                                 "--json", "--csv", csv_path)
            self.assertEqual(code, 0, err)
            j = json.loads(out)
            self.assertEqual((j["frame"], j["origin"], j["resolution"]), ("world", [-2.0, 1.0, 0.0], 0.5))
            self.assertEqual(j["path"][0], [0, 0])
            self.assertEqual(j["path"][-1], [9, 5])
            self.assertEqual(j["poses_m"][0][:2], [-1.75, 1.25])
            self.assertEqual(j["poses_m"][-1], [2.75, 3.75, 1.5])  # the goal's yaw
            with open(csv_path) as f:
                rows = f.read().split()
            self.assertEqual(rows[0], "x,y,yaw")
            self.assertEqual(len(rows) - 1, len(j["poses_m"]))
            code, out, err = run("plan", "--map", m, "--frame", "world", "--start=-1.6,1.4", "--goal", "2.6,3.9",
                                 "--format", "nav-path")
            self.assertEqual(code, 0, err)
            path = json.loads(out)
            self.assertEqual(path["header"]["frame_id"], "map")
            first = path["poses"][0]["pose"]
            self.assertEqual((first["position"]["x"], first["position"]["y"]), (-1.75, 1.25))
            q = first["orientation"]
            self.assertAlmostEqual(q["z"] ** 2 + q["w"] ** 2, 1.0)
            code, _, err = run("plan", "--map", m, "--frame", "world", "--start=-2.5,1.4", "--goal", "2.6,3.9")
            self.assertEqual(code, 2)
            self.assertIn("off the map, which spans x -2 .. 3 m and y 1 .. 4 m", err)
            code, _, err = run("plan", "--map", m, "--frame", "world", "--start", "1,nan", "--goal", "2.6,3.9")
            self.assertEqual(code, 2)
            self.assertIn("X,Y or X,Y,YAW", err)

    def test_png_maps_by_their_bytes(self):
        png = os.path.join(DATA, "png")
        code, out, err = run("plan", "--map", os.path.join(png, "room_rgba.yaml"), "--start", "0,1", "--goal", "4,1",
                             "--json")
        self.assertEqual(code, 0, err)
        self.assertEqual(json.loads(out)["resolution"], 0.5)
        code, out, err = run("plan", "--map", os.path.join(png, "room_rgba.yaml"), "--start", "0,1", "--goal", "5,1")
        self.assertEqual(code, 1)  # (5, 1) is transparent: unknown, blocked
        with tempfile.TemporaryDirectory() as d:
            bare = os.path.join(d, "room.bin")  # a bare PNG under any name
            with open(os.path.join(png, "room_gray.png"), "rb") as f:
                data = f.read()
            with open(bare, "wb") as f:
                f.write(data)
            code, out, err = run("plan", "--map", bare, "--start", "0,1", "--goal", "5,1", "--json")
            self.assertEqual(code, 0, err)
            broken = os.path.join(d, "broken.png")
            with open(broken, "wb") as f:
                f.write(data[:40])
            code, _, err = run("plan", "--map", broken, "--start", "0,1", "--goal", "5,1")
            self.assertEqual(code, 2)
            self.assertIn("broken.png: bad PNG", err)
            text = os.path.join(d, "odd.txt")
            with open(text, "w") as f:
                f.write("..x\n")
            code, _, err = run("plan", "--map", text, "--start", "0,0", "--goal", "1,0")
            self.assertEqual(code, 2)
            self.assertIn("tried PNG, PGM and npy", err)

    def test_start_in_a_wall(self):
        code, out, err = run("plan", "--map", ARENA, "--start", "0,0", "--goal", "5,5")
        self.assertEqual(code, 1)
        self.assertIn("start (0,0) is inside an obstacle", err)
        code, out, _ = run("plan", "--map", ARENA, "--start", "0,0", "--goal", "5,5", "--json")
        self.assertEqual(code, 1)
        self.assertEqual(json.loads(out)["status"], "start_occupied")

    def test_resolution_origin_and_threshold_for_maps_without_them(self):
        with tempfile.TemporaryDirectory() as d:
            m = os.path.join(d, "m.txt")
            with open(m, "w") as f:
                f.write("..........\n..........\n")
            code, out, err = run("plan", "--map", m, "--start", "0,0", "--goal", "9,0", "--json")
            self.assertEqual(code, 0, err)
            self.assertNotIn("length_m", json.loads(out))  # no resolution: no metres
            code, out, err = run("plan", "--map", m, "--start", "0,0", "--goal", "9,0", "--json",
                                 "--resolution", "0.15", "--origin", "-1,2")
            self.assertEqual(code, 0, err)
            j = json.loads(out)
            self.assertAlmostEqual(j["length_m"], 9 * 0.15)
            self.assertEqual(j["origin"][:2], [-1.0, 2.0])
            self.assertAlmostEqual(j["poses_m"][0][0], -1.0 + 0.5 * 0.15)
            code, out, err = run("plan", "--map", m, "--start", "0,0", "--goal", "9,0", "--resolution", "0.15")
            self.assertIn("9.00000 cells (1.350 m)", out)
            # A float .npy (row 0 at the top) needs a threshold; the refusals name the file.
            npy = os.path.join(d, "p.npy")
            header = "{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), }"
            header += " " * (63 - len(header)) + "\n"
            with open(npy, "wb") as f:
                f.write(b"\x93NUMPY\x01\x00" + bytes([len(header), 0]) + header.encode() +
                        struct.pack("<6d", 0.0, 0.9, 0.0, 0.0, 0.3, 0.0))
            code, _, err = run("plan", "--map", npy, "--start", "0,0", "--goal", "2,0")
            self.assertEqual(code, 2)
            self.assertIn(f"{npy}: npy array of floats: give a threshold", err)
            code, out, err = run("plan", "--map", npy, "--start", "0,0", "--goal", "2,0", "--threshold", "0.5",
                                 "--json")
            self.assertEqual(code, 0, err)
            self.assertAlmostEqual(json.loads(out)["length"], 2.0)  # (1, 1) is blocked, (1, 0) is not
            code, _, err = run("plan", "--map", npy, "--start", "0,1", "--goal", "2,1", "--threshold", "0.5")
            self.assertEqual(code, 0, err)
            code, _, err = run("plan", "--map", npy, "--start", "1,1", "--goal", "2,1", "--threshold", "0.5")
            self.assertIn("start (1,1) is inside an obstacle", err)
            code, _, err = run("plan", "--map", m, "--start", "0,0", "--goal", "9,0", "--threshold", "0.5")
            self.assertEqual(code, 2)
            self.assertIn("a threshold is for .npy maps only", err)
            code, _, err = run("plan", "--map", m, "--start", "0,0", "--goal", "9,0", "--resolution", "-1")
            self.assertEqual(code, 2)
            self.assertIn("resolution must be a finite number > 0", err)
            ros = os.path.join(DATA, "png", "room_rgba.yaml")
            code, _, err = run("plan", "--map", ros, "--start", "1,1", "--goal", "2,2", "--resolution", "0.1")
            self.assertEqual(code, 2)
            self.assertIn("its YAML gives the resolution", err)

    def test_start_or_goal_in_unknown_space_is_named_so(self):
        with tempfile.TemporaryDirectory() as d:
            # A 6 x 4 map_server image: free (254), its right half unknown (205, trinary).
            pgm = os.path.join(d, "m.pgm")
            with open(pgm, "wb") as f:
                f.write(b"P5\n6 4\n255\n" + (bytes([254] * 3 + [205] * 3)) * 4)
            with open(os.path.join(d, "m.yaml"), "w") as f:
                f.write("image: m.pgm\nresolution: 0.5\norigin: [0, 0, 0]\nnegate: 0\n"
                        "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
            code, _, err = run("plan", "--map", os.path.join(d, "m.yaml"), "--start", "0,0", "--goal", "5,0")
            self.assertEqual(code, 1)
            self.assertIn("goal (5,0) is in unknown space", err)
            code, _, err = run("plan", "--map", pgm, "--start", "4,1", "--goal", "0,0")
            self.assertEqual(code, 1)
            self.assertIn("start (4,1) is in unknown space", err)
            # nav2's allow_unknown: through the unknown half of a 10 x 6 map, not inflated either.
            with open(pgm, "wb") as f:
                f.write(b"P5\n10 6\n255\n" + (bytes([254] * 5 + [205] * 5)) * 6)
            for extra in ([], ["--costmap"]):
                code, out, err = run("plan", "--map", os.path.join(d, "m.yaml"), "--start", "1,2", "--goal", "8,2",
                                     "--allow-unknown", "--radius", "0.5", "--json", *extra)
                self.assertEqual(code, 0, err)
                self.assertAlmostEqual(json.loads(out)["length"], 7.0)
            code, out, err = run("plan", "--map", os.path.join(d, "m.yaml"), "--start", "1,2", "--goal", "8,2",
                                 "--radius", "0.5", "--json")
            self.assertEqual(code, 1)
            self.assertIn("goal (8,2) is in unknown space", json.loads(out)["message"])

    def test_out_of_bounds_and_bad_arguments(self):
        code, _, err = run("plan", "--map", ARENA, "--start", "3,3", "--goal", "60,1")
        self.assertEqual(code, 1)
        self.assertIn("outside the map", err)
        code, _, err = run("plan", "--map", ARENA, "--start", "3;3", "--goal", "4,4")
        self.assertEqual(code, 2)
        self.assertIn("--start must be two integers", err)
        code, _, err = run("plan", "--map", ARENA, "--start", "3,3", "--goal", "4,4",
                           "--planner", "rrt")
        self.assertEqual(code, 2)
        code, _, err = run("plan", "--map", ARENA, "--start", "3,3", "--goal", "4,4",
                           "--radius", "nan")
        self.assertEqual(code, 2)

    def test_malformed_map_names_file_and_line(self):
        with tempfile.TemporaryDirectory() as d:
            bad = os.path.join(d, "bad.map")
            with open(bad, "w") as f:
                f.write("type octile\nheight 2\nwidth 3\nmap\n...\n.?.\n")
            code, _, err = run("plan", "--map", bad, "--start", "0,0", "--goal", "2,0")
            self.assertEqual(code, 2)
            self.assertIn(f"{bad}:6: unknown terrain '?' at column 2", err)
            code, _, err = run("plan", "--map", os.path.join(d, "missing.yaml"),
                               "--start", "0,0", "--goal", "1,1")
            self.assertEqual(code, 2)
            self.assertIn("cannot open", err)

    def test_smooth_adds_the_curve(self):
        q = scen_queries(ARENA_SCEN)[-1]
        code, out, err = run("plan", "--map", ARENA, "--start", f"{q[4]},{q[5]}",
                             "--goal", f"{q[6]},{q[7]}", "--smooth", "--radius", "0.7072",
                             "--json")
        self.assertEqual(code, 0, err)
        j = json.loads(out)
        s = j["smooth"]
        for key in ["fallback", "length", "polyline_length", "length_increase", "max_curvature",
                    "min_clearance", "repaired", "samples"]:
            self.assertIn(key, s)
        self.assertGreaterEqual(s["min_clearance"], 0.7072)
        self.assertAlmostEqual(s["polyline_length"], j["length"], delta=1e-9)
        # Start and goal exact, at the cell centres, in the .scen's y-down convention.
        self.assertEqual(s["samples"][0][:2], [int(q[4]) + 0.5, int(q[5]) + 0.5])
        self.assertAlmostEqual(s["samples"][-1][0], int(q[6]) + 0.5, delta=1e-9)
        self.assertAlmostEqual(s["samples"][-1][1], int(q[7]) + 0.5, delta=1e-9)
        code, out, err = run("plan", "--map", ARENA, "--start", f"{q[4]},{q[5]}",
                             "--goal", f"{q[6]},{q[7]}", "--smooth", "--smooth-spacing", "0")
        self.assertEqual(code, 2)

    def test_png_of_the_search(self):
        q = scen_queries(ARENA_SCEN)[-1]
        with tempfile.TemporaryDirectory() as d:
            png = os.path.join(d, "plan.png")
            code, out, err = run("plan", "--map", ARENA, "--start", f"{q[4]},{q[5]}",
                                 "--goal", f"{q[6]},{q[7]}", "--smooth", "--png", png)
            self.assertEqual(code, 0, err)
            with open(png, "rb") as f:
                head = f.read(24)
            self.assertEqual(head[:8], b"\x89PNG\r\n\x1a\n")
            self.assertEqual(int.from_bytes(head[16:20], "big"), 900)  # the IHDR width
            code, _, err = run("plan", "--map", ARENA, "--start", f"{q[4]},{q[5]}",
                               "--goal", f"{q[6]},{q[7]}", "--png", os.path.join(d, "x.bmp"))
            self.assertEqual(code, 2)
            self.assertIn("must be .png or .svg", err)

    def test_png_cropped_to_the_occupied_area(self):
        # A 6 x 2 room amid a wide blocked margin: --crop draws the room and one cell round it.
        with tempfile.TemporaryDirectory() as d:
            m = os.path.join(d, "m.txt")
            rows = ["#" * 40 for _ in range(30)]
            rows[13] = "#" * 20 + "S....G" + "#" * 14
            rows[14] = "#" * 20 + "......" + "#" * 14
            with open(m, "w") as f:
                f.write("\n".join(rows) + "\n")
            heights = {}
            for crop in (False, True):
                png = os.path.join(d, f"plan_{crop}.png")
                code, _, err = run("plan", "--map", m, "--png", png, *(["--crop"] if crop else []))
                self.assertEqual(code, 0, err)
                with open(png, "rb") as f:
                    heights[crop] = int.from_bytes(f.read(24)[20:24], "big")  # the IHDR height
            # 900 - 60 - 190 = 650 px of map and 84 px of margins: all 40 x 30 cells at 16.25 px,
            # cropped 8 x 4 cells at 81.25 px.
            self.assertEqual(heights[False], 572)
            self.assertEqual(heights[True], 409)

    def test_ascii_markers_and_radius(self):
        with tempfile.TemporaryDirectory() as d:
            m = os.path.join(d, "m.txt")
            rows = ["." * 14] * 9
            rows[4] = "...S......G..."
            rows[6] = "......#......."
            with open(m, "w") as f:
                f.write("\n".join(rows) + "\n")
            code, out, err = run("plan", "--map", m, "--json")
            self.assertEqual(code, 0, err)
            self.assertAlmostEqual(json.loads(out)["length"], 7.0)
            self.assertEqual(json.loads(out)["planner"], "jps")  # the default: exact
            # Inflating by 2.1 cells blocks the cell two rows from the obstacle, on the line.
            code, out, err = run("plan", "--map", m, "--radius", "2.1", "--json")
            self.assertEqual(code, 0, err)
            self.assertGreater(json.loads(out)["length"], 7.0)
            # The map's edge is an obstacle too, as in the navigator: a start 2 cells from it.
            code, out, err = run("plan", "--map", m, "--radius", "2.1", "--start", "1,4", "--json")
            self.assertEqual(code, 1)
            self.assertIn("start (1,4) is within 2.1 m of an obstacle or the map's edge", json.loads(out)["message"])

EXPERIMENTS = os.path.join(os.path.dirname(os.path.dirname(DATA)), "experiments")


class Simulate(unittest.TestCase):
    U_TRAP = os.path.join(EXPERIMENTS, "scenarios", "u_trap.yaml")

    def test_json_and_a_byte_identical_trace(self):
        with tempfile.TemporaryDirectory() as d:
            a, b = os.path.join(d, "a.json"), os.path.join(d, "b.json")
            code, out, err = run("simulate", self.U_TRAP, "--json", "--trace", a)
            self.assertEqual(code, 0, err)
            j = json.loads(out)
            for key in ["success", "collision", "timeout", "time_s", "path_length",
                        "min_clearance", "replans", "mean_cycle_us", "p50_cycle_us", "p95_cycle_us",
                        "p99_cycle_us", "max_cycle_us"]:
                self.assertIn(key, j)
            self.assertTrue(0 < j["p50_cycle_us"] <= j["p95_cycle_us"] <= j["p99_cycle_us"] <= j["max_cycle_us"])
            self.assertLessEqual(j["mean_cycle_us"], j["max_cycle_us"])
            code, out, err = run("simulate", self.U_TRAP)
            self.assertEqual(code, 0, err)
            self.assertRegex(out, r"reached the goal .* control cycle \d+ us mean / \d+ p50 / \d+ p95 / \d+ p99 / \d+ max")
            self.assertTrue(j["success"])
            self.assertFalse(j["collision"])
            self.assertGreater(j["replans"], 0)
            run("simulate", self.U_TRAP, "--trace", b)
            with open(a, "rb") as fa, open(b, "rb") as fb:
                self.assertEqual(fa.read(), fb.read())
            with open(a) as f:
                trace = json.load(f)
            self.assertEqual(trace["format"], "gridnav-trace-1")
            self.assertEqual(len(trace["trace"]), j["steps"])
            for key in ["t", "x", "y", "yaw", "v", "omega", "left", "right", "subgoal", "gap"]:
                self.assertIn(key, trace["trace"][0])

    def test_pictures(self):
        with tempfile.TemporaryDirectory() as d:
            png, svg, trace = (os.path.join(d, n) for n in ("run.png", "run.svg", "t.json"))
            code, _, err = run("simulate", self.U_TRAP, "--png", png, "--trace", trace)
            self.assertEqual(code, 0, err)
            with open(png, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            code, _, err = run("render", trace, "-o", svg, "--width", "600")
            self.assertEqual(code, 0, err)
            with open(svg) as f:
                self.assertIn("<svg", f.read())
            vel = os.path.join(d, "v.png")
            code, _, err = run("render", trace, "-o", vel, "--velocity")
            self.assertEqual(code, 0, err)
            with open(vel, "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
            page = os.path.join(d, "replay.html")
            code, _, err = run("render", trace, "-o", page)
            self.assertEqual(code, 0, err)
            page2 = os.path.join(d, "replay2.html")
            code, _, err = run("simulate", self.U_TRAP, "--html", page2)
            self.assertEqual(code, 0, err)
            with open(page) as f, open(page2) as g:
                text = f.read()
                self.assertEqual(text, g.read())  # the same page either way
            self.assertIn("gridnavReplay", text)
            self.assertIn('"rollouts"', text)
            self.assertIn('"expanded"', text)
            code, _, err = run("render", trace, "-o", os.path.join(d, "x.gif"))
            self.assertEqual(code, 2)
            self.assertIn("must be .png or .svg", err)
            bad = os.path.join(d, "bad.json")
            with open(bad, "w") as f:
                f.write("{\"world\": 3}")
            code, _, err = run("render", bad, "-o", png)
            self.assertEqual(code, 2)
            self.assertIn(bad, err)

    def test_bad_scenarios_name_file_line_and_key(self):
        with tempfile.TemporaryDirectory() as d:
            mp = os.path.join(d, "m.txt")
            with open(mp, "w") as f:
                f.write("..........\n..........\n....##....\n..........\n")
            cases = [
                ("map: m.txt\nstart: [0.5, 0.5, 0]\n", "missing key 'goal'"),
                ("map: m.txt\nstart: [0.5, 0.5, 0]\ngoal: [9.5, 3.5]\nspeed: 3\n",
                 ":4: unknown key 'speed'"),
                ("map: none.txt\nstart: [0.5, 0.5, 0]\ngoal: [9.5, 3.5]\n", "cannot open"),
                ("map: m.txt\nstart: [4.5, 1.5, 0]\ngoal: [9.5, 3.5]\n",
                 ":2: the start is inside an obstacle"),
                ("map: m.txt\nstart: [0.5, .nan, 0]\ngoal: [9.5, 3.5]\n",
                 ":2: 'start' must be a finite number"),
                ("map: m.txt\nstart: [1.5, 0.5, 0]\ngoal: [9.5, 3.5]\ndwa:\n  robot:\n    accel: -1\n",
                 ":6: DWA parameter 'robot.accel' must be > 0"),
                ("map: m.txt\nstart: [1.5, 0.5, 0]\ngoal: [9.5, 3.5]\nmovers:\n  - {waypoints: [[1, 1]]}\n",
                 "'movers.waypoints' must list at least two"),
                ("map: m.txt\nstart: [1.5, 0.5, 0]\ngoal: [9.5, 3.5]\nunknown: {rects: [[0, 0, 20, 1]]}\n",
                 "unknown obstacle outside the 10 x 4 map"),
                # movers: no speed, a route of zero length, a phase that is no number
                ("map: m.txt\nstart: [1.5, 0.5, 0]\ngoal: [9.5, 3.5]\nmovers:\n"
                 "  - {speed: 0, waypoints: [[1, 1], [2, 1]]}\n", ":5: 'movers.speed' must be > 0"),
                ("map: m.txt\nstart: [1.5, 0.5, 0]\ngoal: [9.5, 3.5]\nmovers:\n"
                 "  - {speed: -0.5, waypoints: [[1, 1], [2, 1]]}\n", ":5: 'movers.speed' must be > 0"),
                ("map: m.txt\nstart: [1.5, 0.5, 0]\ngoal: [9.5, 3.5]\nmovers:\n"
                 "  - {waypoints: [[1, 1], [1, 1]]}\n", ":5: a mover's route has zero length"),
                ("map: m.txt\nstart: [1.5, 0.5, 0]\ngoal: [9.5, 3.5]\nmovers:\n"
                 "  - {phase: soon, waypoints: [[1, 1], [2, 1]]}\n", "'movers.phase' must be a"),
                ("map: m.txt\nstart: [1.5, 0.5, 0]\ngoal: [9.5, 3.5]\nsensor_noise: -0.1\n",
                 ":4: 'sensor_noise' must be >= 0"),
            ]
            for i, (text, expected) in enumerate(cases):
                sc = os.path.join(d, f"s{i}.yaml")
                with open(sc, "w") as f:
                    f.write(text)
                code, _, err = run("simulate", sc)
                self.assertEqual(code, 2, text)
                self.assertIn(expected, err, text)
                self.assertIn(sc, err)


class PaperScenarios(unittest.TestCase):
    """The paper's three maps, known (static) and with unknown cells and four movers (dynamic)."""

    def simulate(self, name, d):
        path = os.path.join(EXPERIMENTS, "scenarios", name + ".yaml")
        trace = os.path.join(d, name + ".json")
        code, out, err = run("simulate", path, "--json", "--trace", trace)
        self.assertEqual(code, 0, name + ": " + err)
        with open(trace) as f:
            return json.loads(out), json.load(f), trace

    def test_static_runs_arrive(self):
        with tempfile.TemporaryDirectory() as d:
            for m in ["simple", "standard", "complex"]:
                j, _, _ = self.simulate(m + "_static", d)
                self.assertTrue(j["success"], m)
                self.assertFalse(j["collision"], m)
                self.assertGreater(j["min_clearance"], 0.3, m)

    def test_dynamic_runs_replan_and_pass_every_mover(self):
        with tempfile.TemporaryDirectory() as d:
            for m in ["simple", "standard", "complex"]:
                j, t, _ = self.simulate(m + "_dynamic", d)
                self.assertTrue(j["success"], m)
                self.assertFalse(j["collision"], m)
                self.assertGreater(j["min_clearance"], 0.0, m)
                # unknown cells are seen (not those hidden behind others), one blocks the path
                revealed = {tuple(c) for s in t["trace"] for c in s.get("revealed", [])}
                unknown = {tuple(c) for c in t["world"]["unknown_cells"]}
                self.assertTrue(revealed and revealed <= unknown, m)
                self.assertIn("blocked", [p["reason"] for p in t["plans"]], m)
                self.assertEqual(t["plans"][0]["reason"], "start")
                self.assertTrue(all(p["found"] and p["reference"] for p in t["plans"]), m)
                # at least two of the four movers are met (centres within 3 m; the robot may
                # time its crossing of a lane so that its mover is far: standard's mover 3 stays
                # 6 m away; at k = 0.4 the simple map's route meets two), and the robot slows or
                # turns for each one it meets
                self.assertEqual(len(t["world"]["movers"]), 4)
                met = 0
                for k in range(4):
                    near = [s for s in t["trace"]
                            if math.hypot(s["x"] - s["movers"][k][0], s["y"] - s["movers"][k][1]) < 3.0]
                    met += bool(near)
                    self.assertTrue(not near or any(s["v"] < 0.29 or abs(s["omega"]) > 0.05 for s in near),
                                    f"{m}: no reaction to mover {k}")
                self.assertGreaterEqual(met, 2, m)

    def test_same_scenario_same_trace_bytes(self):
        with tempfile.TemporaryDirectory() as d:
            _, _, a = self.simulate("standard_dynamic", d)
            with open(a, "rb") as f:
                first = f.read()
            _, _, b = self.simulate("standard_dynamic", d)
            with open(b, "rb") as f:
                self.assertEqual(first, f.read())


class Traps(unittest.TestCase):
    """The classic local-planner traps as scenario files, run by the navigator."""

    def simulate(self, path, d):
        trace = os.path.join(d, "t.json")
        code, out, err = run("simulate", path, "--json", "--trace", trace)
        self.assertEqual(code, 0, err)
        with open(trace) as f:
            return json.loads(out), json.load(f)

    def test_every_trap_is_passed(self):
        with tempfile.TemporaryDirectory() as d:
            for name in ["u_trap", "narrow_corridor", "doorway", "goal_behind", "crossing_mover"]:
                j, t = self.simulate(os.path.join(EXPERIMENTS, "scenarios", name + ".yaml"), d)
                self.assertTrue(j["success"], name)
                self.assertFalse(j["collision"], name)
                tr = t["trace"]
                if name == "goal_behind":  # it turns round first
                    self.assertTrue(any(abs(math.remainder(s["yaw"], 2 * math.pi)) > 2.5 for s in tr))
                if name == "crossing_mover":  # it gives way: slower and turning near the mover
                    near = [s for s in tr if math.hypot(s["x"] - s["movers"][0][0],
                                                        s["y"] - s["movers"][0][1]) < 3.0]
                    self.assertTrue(near)
                    # (it sees the mover from 3 m and estimates its velocity itself: it slows by
                    # about half, 0.80 -> 0.41 m/s, and turns at its limit)
                    self.assertLess(min(s["v"] for s in near), 0.6 * max(s["v"] for s in tr))
                    self.assertGreater(max(abs(s["omega"]) for s in near), 0.2)


SHARED = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(DATA))), "shared", "data")
EXPERIMENTS = os.path.join(os.path.dirname(os.path.dirname(DATA)), "experiments")


@unittest.skipUnless(os.path.isdir(os.path.join(SHARED, "barn")) or os.environ.get("CI"),
                     "no shared data")
class Paper(unittest.TestCase):
    """The main job, shortened (2 runs, every 400th Moving AI query, 3 phases, 20 dynamic worlds a
    level), the suites included."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.out = os.path.join(cls.tmp.name, "paper")
        # About 3 minutes on a quiet 2-core machine; the CI runs the fuzzers beside it.
        cls.code, cls.stdout, cls.stderr = run("paper", "--out", cls.out, "--runs", "2", "--every", "400",
                                               "--phases", "3", "--worlds", "20", "--experiments", EXPERIMENTS,
                                               "--data", SHARED, timeout=900)
        with open(os.path.join(cls.out, "report.md")) as f:
            cls.report = f.read()

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def csv(self, name):
        with open(os.path.join(self.out, name), newline="") as f:
            rows = list(csv.reader(f))
        return rows[0], rows[1:]

    def test_prints_where_the_report_is(self):
        self.assertEqual(self.code, 0, self.stderr)
        self.assertIn(os.path.join(self.out, "report.md"), self.stdout)

    def test_every_claim_has_a_verdict(self):
        claims = self.report.split("## The paper's claims")[1].split("\n## ")[0]
        bullets = [l for l in claims.splitlines() if l.startswith("- ")]
        self.assertGreaterEqual(len(bullets), 10)
        verdicts = ("**Confirmed**", "**Direction only**", "**Not confirmed**", "**Confirmed only in part**",
                    "Not a claim")
        for b in bullets:
            self.assertTrue(any(v in b for v in verdicts), b)

    def test_every_deterministic_figure_is_the_pinned_one(self):
        """The CSV tables' columns that do not depend on the clock, against tests/data/paper_figures.json
        (made by tests/cli/paper_figures.py from a run with these arguments: rerun it with --pin after a
        change that is meant to alter a figure, and say so in the commit)."""
        sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
        import paper_figures
        with open(os.path.join(DATA, "paper_figures.json")) as f:
            pinned = json.load(f)
        self.assertEqual(pinned["columns"], paper_figures.COLUMNS)
        got = paper_figures.figures(self.out)
        self.assertEqual(sorted(got), sorted(pinned["tables"]))
        for table, rows in pinned["tables"].items():
            self.assertEqual(len(got[table]), len(rows), table)
            for want, have in zip(rows, got[table]):
                self.assertEqual(have, want, f"{table}: {dict(zip(paper_figures.COLUMNS[table], have))}")

    def test_the_claims_as_data_agree_with_their_cases(self):
        header, rows = self.csv("claims.csv")
        self.assertEqual(header, ["claim", "verdict", "rule", "case", "measure", "measured", "paper", "holds",
                                  "lo", "hi", "evident"])
        by_claim = {}
        for r in rows:
            by_claim.setdefault(r[0], []).append(r)
        self.assertGreaterEqual(len(by_claim), 10)
        for claim, lines in by_claim.items():
            cases = [r for r in lines if r[3]]
            holds = [r[7] == "yes" for r in cases]
            for r in cases:  # evident: holds, at least half the paper's effect, the interval apart from 0
                m, paper = float(r[5]), float(r[6]) if r[6] else None
                lo, hi = (float(r[8]), float(r[9])) if r[8] else (None, None)
                half = paper is None or (m * paper > 0 and abs(m) >= 0.5 * abs(paper))
                apart = lo is None or (lo > 0 and hi > 0) or (lo < 0 and hi < 0)
                self.assertEqual(r[10] == "yes", r[7] == "yes" and half and apart, r)
            evident = [r[10] == "yes" for r in cases]
            expected = ("not judged" if not holds else "not confirmed" if not any(holds)
                        else "confirmed only in part" if not all(holds)
                        else "confirmed" if all(evident) else "direction only")
            self.assertEqual({r[1] for r in lines}, {expected}, claim)
            self.assertIn("*" + claim + "*", self.report)  # each claim is in the report too

    def test_table2_on_the_three_maps(self):
        header, rows = self.csv("table2.csv")
        self.assertEqual(header[:5], ["map", "planner", "length_m", "length_ratio", "expanded"])
        seen = {(r[0], r[1]) for r in rows}
        for m in ("simple", "standard", "complex"):
            for p in ("astar", "jps", "bijps", "jps-improved", "jps-imp:prune", "jps-imp:weight", "jps-imp:none"):
                self.assertIn((m, p), seen)
        for r in rows:
            self.assertGreaterEqual(float(r[3]), 1.0 - 1e-9)  # never shorter than the optimum
            self.assertGreater(float(r[6]), 0.0)              # a time was measured
            if r[1] in ("astar", "jps"):
                self.assertAlmostEqual(float(r[3]), 1.0, delta=1e-9)
        header, rows = self.csv("table2_reductions.csv")
        self.assertEqual([r[0] for r in rows], ["simple", "standard", "complex"])
        self.assertEqual([float(r[4]) for r in rows], [33.33, 75.64, 73.68])  # the paper's, 12->8, 78->19, 57->15
        for part in ("Table 2: the paper's three maps", "Ablation", "Table 2 on the Moving AI sets",
                     "Against a Euclidean JPS, the paper's baseline"):
            self.assertIn(part, self.report)
        # The abstract's means, judged against both baselines, with the paper's figures.
        header, rows = self.csv("claims.csv")
        abstract = {r[3]: r for r in rows if r[0].startswith("On average over the three maps")}
        self.assertEqual(sorted(abstract), sorted(f"{m}, {b} JPS" for m in ("nodes", "time", "length")
                                                  for b in ("Euclidean", "octile")))
        self.assertEqual(abstract["nodes, Euclidean JPS"][6], "60.9")
        self.assertEqual(abstract["time, octile JPS"][6], "36.7")
        self.assertNotEqual(abstract["time, octile JPS"][8], "")  # the runs' interval
        # The B-spline both ways on every planner's path; the paper's "< 2% increase" on the interpolation.
        self.assertIn("### The B-spline on every planner's path", self.report)
        spline = [r for r in rows if r[0].startswith("The B-spline changes the path length")]
        self.assertEqual([r[3] for r in spline], ["simple", "standard", "complex"])
        for r in spline:
            self.assertGreaterEqual(float(r[5]), -1e-9)  # interpolating: never shorter than the polyline
        # The pruning's fallback rate per Moving AI set.
        fallback = [r for r in rows if r[0].startswith("Quadrant pruning keeps")]
        self.assertEqual(len(fallback), 8)
        for r in fallback:
            self.assertGreaterEqual(float(r[5]), 0.0)
            self.assertEqual(r[7] == "yes", float(r[5]) == 0.0)

    def test_the_weight_scale_sweep(self):
        """k from 0 to 1 on the three maps and the Moving AI sets: a point per k and set, the rule's
        pick printed, the picture drawn; the trend (k = 1 expands fewer nodes than k = 0 and keeps
        paths at least as long on the Moving AI mean; k = 0 is optimal on the three maps)."""
        header, rows = self.csv("weight_scale.csv")
        self.assertEqual(header, ["set", "k", "mean_ratio", "mean_expanded", "mean_us"])
        by = {}
        for r in rows:
            by.setdefault(r[0], []).append((float(r[1]), float(r[2]), float(r[3])))
        for s in ("simple", "standard", "complex", "all", "dao", "random40"):
            self.assertEqual([p[0] for p in by[s]], [i / 10 for i in range(11)], s)
        for s in ("simple", "standard", "complex"):
            self.assertAlmostEqual(by[s][0][1], 1.0, delta=1e-9)
        k0, k1 = by["all"][0], by["all"][-1]
        self.assertLess(k1[2], k0[2])
        self.assertGreaterEqual(k1[1], k0[1])
        for r in by["all"]:
            self.assertGreaterEqual(r[1], 1.0 - 1e-6)
        section = self.report.split("## The sine weight's scale k")[1].split("\n## ")[0]
        self.assertRegex(section, r"\*\*k = [0-9.]+\*\* here")
        self.assertIn("](weight_scale.png)", section)
        for ext in (".png", ".svg"):
            self.assertGreater(os.path.getsize(os.path.join(self.out, "weight_scale" + ext)), 1000)

    def test_figures_exist_and_are_in_the_report(self):
        for fig in ("fig5_simple_jps-improved", "fig6_standard_bijps", "fig7_complex_jps",
                    "traj_standard_dynamic_improved", "traj_complex_dynamic_improved",
                    "fig10_standard_dynamic"):
            for ext in (".png", ".svg"):
                self.assertTrue(os.path.getsize(os.path.join(self.out, fig + ext)) > 1000, fig + ext)
            self.assertIn(f"]({fig}.png)", self.report)
        for scenario in ("simple_dynamic", "standard_dynamic", "complex_dynamic"):
            for dwa in ("improved", "classic"):
                page = f"replay_{scenario}_{dwa}.html"
                with open(os.path.join(self.out, page)) as f:
                    self.assertIn("gridnavReplay", f.read())
                self.assertIn(f"]({page})", self.report)

    def test_dynamic_runs_beside_the_paper(self):
        header, rows = self.csv("dynamic_runs.csv")
        improved = {r[0]: r for r in rows if r[1] == "improved"}
        self.assertEqual(set(improved), {"simple_dynamic", "standard_dynamic", "complex_dynamic"})
        for r in improved.values():
            self.assertEqual(r[2:4], ["1", "0"])  # reached, no collision
        self.assertIn("*paper: standard_dynamic*", self.report)
        header, rows = self.csv("encounters.csv")
        self.assertTrue(any(r[0] == "standard_dynamic" and r[1] == "1" for r in rows))
        self.assertTrue(any(r[0] == "standard_dynamic" and r[1] == "2" for r in rows))

    def test_suites(self):
        header, rows = self.csv("suites.csv")
        self.assertEqual(header, ["suite", "dwa", "cases", "success_rate", "collision_rate", "detail"])
        by = {(r[0].split(" (")[0].split(",")[0], r[1]): r for r in rows if "held-out" not in r[0]}
        pct = lambda v: float(v.split("%")[0])  # noqa: E731  "97.0% [93.2, 98.7]"
        barn, barn_classic = by[("BARN", "improved")], by[("BARN", "classic")]
        self.assertEqual(barn[2], "300")
        self.assertEqual(pct(barn[3]), 100.0)  # the safety issue's target: BARN stays at 100%
        self.assertGreaterEqual(pct(barn[3]), pct(barn_classic[3]))
        self.assertEqual((pct(barn[4]), pct(barn_classic[4])), (0.0, 0.0))
        self.assertIn("odd: 100.0% of 150", barn[5])  # the held-out split
        mrpb = by[("MRPB", "improved")]
        self.assertEqual((mrpb[2], pct(mrpb[3]), pct(mrpb[4])), ("25", 100.0, 0.0))  # every case
        suites = set(by)
        # BARN, MRPB: 2 evaluations; dynamic: 20 (with the ablations) on 3 levels, and 2 held out
        self.assertEqual(len(rows), 2 + 2 + 20 * 3 + 2 * 3)
        for s in ("BARN", "MRPB", "dynamic"):
            self.assertIn((s, "improved"), suites)
            self.assertIn((s, "classic"), suites)
        self.assertEqual({r[2] for r in rows if r[0].startswith("dynamic")}, {"20"})  # --worlds 20

    def test_random_phases(self):
        header, rows = self.csv("phases.csv")
        self.assertEqual(header[:4], ["scenario", "dwa", "phases", "success_rate"])
        self.assertEqual(len(rows), 3 * 20)  # three scenarios, every evaluation
        self.assertEqual({r[2] for r in rows}, {"3"})
        self.assertIn("## The dynamic scenarios with 3 random mover phases", self.report)
        self.assertIn("*The hybrid navigator is safe among moving obstacles*", self.report)

    def test_bad_arguments(self):
        code, _, err = run("paper", "--runs", "0", "--out", self.out)
        self.assertEqual(code, 2)
        self.assertIn("--runs", err)
        code, _, err = run("paper", "--worlds", "0", "--out", self.out)
        self.assertEqual(code, 2)
        self.assertIn("--worlds", err)
        code, _, err = run("paper", "--experiments", os.path.join(self.out, "nowhere"), "--out", self.out)
        self.assertEqual(code, 2)
        self.assertIn("no scenarios/", err)


@unittest.skipUnless(os.path.isdir(os.path.join(SHARED, "barn")) or os.environ.get("CI"),
                     "no shared BARN data")
class BenchBarn(unittest.TestCase):
    """All 300 worlds and every MRPB case run in Paper (its suites section); here the command."""

    def test_evaluation_worlds(self):
        code, out, err = run("bench", "barn", "--data", os.path.join(SHARED, "barn"),
                             "--worlds", "eval", "--dwa", "improved", "--json")
        self.assertIn(code, (0, 1), err)
        rows = [json.loads(l) for l in out.splitlines()]
        self.assertEqual([(r["dwa"], r["worlds"]) for r in rows], [("improved", 50)])

    def test_the_jackal_footprint(self):
        # Issue 14: the Jackal's 0.508 x 0.430 m rectangle, checked as a polygon in DWA and in the
        # simulator: no collision; 47 of the 50 evaluation worlds reached (the other three time out;
        # README for all 300 worlds; 48 at k = 1, the sine weight's default before 2026-12-21).
        jackal = "{robot: {footprint: [[0.254, 0.215], [-0.254, 0.215], [-0.254, -0.215], [0.254, -0.215]]}}"
        code, out, err = run("bench", "barn", "--data", os.path.join(SHARED, "barn"), "--worlds", "eval",
                             "--dwa", "improved", "--dwa-set", jackal, "--json")
        self.assertIn(code, (0, 1), err)
        (row,) = [json.loads(l) for l in out.splitlines()]
        self.assertEqual((round(row["success_rate"] * 50), round(row["collision_rate"] * 50)), (47, 0))
        code, _, err = run("bench", "barn", "--data", os.path.join(SHARED, "barn"), "--worlds", "eval",
                           "--dwa-set", "{robot: {footprint: [[1, 1], [-1, -1], [1, -1], [-1, 1]]}}")
        self.assertEqual(code, 2)
        self.assertIn("--dwa-set:1: 'robot.footprint' is not a usable polygon", err)


class BenchBarnCostmap(unittest.TestCase):
    """Issue 14: with nav2's costmap (planner and DWA's clearance critic) the 50 evaluation worlds
    are all reached without a collision (README: 300 of 300 over all worlds), and the figures a
    costmap is judged by are printed."""

    def test_costmap_reaches_every_evaluation_world(self):
        code, out, err = run("bench", "barn", "--data", os.path.join(SHARED, "barn"), "--worlds", "eval",
                             "--dwa", "improved", "--navigator-set", "{planner: astar, costmap: true}", "--json")
        self.assertEqual(code, 0, err)
        (row,) = [json.loads(l) for l in out.splitlines()]
        self.assertEqual((round(row["success_rate"] * 50), round(row["collision_rate"] * 50)), (50, 0))
        self.assertGreater(row["mean_min_clearance"], 0.0)
        self.assertIn("mean_time_below_safe_s", row)


class BenchMrpbCostmap(unittest.TestCase):
    """Issue 14's pin: with nav2's costmap (its defaults: inflation 0.55 m, scaling 10 /m, travel
    multiplier 2) the robot spends at most half the time within 0.2 m of an obstacle that the
    default navigator spends (76.4 s a case, README), and reaches every case."""

    def test_costmap_halves_the_time_near_walls(self):
        code, out, err = run("bench", "mrpb", "--data", os.path.join(SHARED, "mrpb"), "--dwa", "improved",
                             "--navigator-set", "{planner: astar, costmap: true}", "--json")
        self.assertEqual(code, 0, err)
        cases = [json.loads(l) for l in out.splitlines()]
        self.assertEqual(len(cases), 25)
        self.assertTrue(all(c["success"] and not c["collision"] for c in cases))
        near = sum(c["time_below_safe_s"] for c in cases) / len(cases)
        self.assertLessEqual(near, 76.4 / 2, f"{near:.1f} s a case within 0.2 m")
        code, _, err = run("bench", "mrpb", "--data", os.path.join(SHARED, "mrpb"), "--navigator-set", "{costmap: 3}")
        self.assertEqual(code, 2)
        self.assertIn("--navigator-set", err)


class BenchDynamic(unittest.TestCase):
    def test_levels_rates_and_determinism(self):
        args = ("bench", "dynamic", "--count", "6", "--seed", "3", "--json")
        code, out, err = run(*args)
        self.assertIn(code, (0, 1), err)
        rows = [json.loads(l) for l in out.splitlines()]
        self.assertEqual([(r["dwa"], r["level"]) for r in rows],
                         [(d, l) for d in ("classic", "improved") for l in ("easy", "medium", "hard")])
        for r in rows:
            self.assertEqual(r["worlds"], 6)
            self.assertAlmostEqual(r["success_rate"] + r["collision_rate"] + r["timeout_rate"], 1.0)
        self.assertEqual([r["movers"] for r in rows[:3]], [5, 10, 15])
        # The same seed gives the same outcomes (wall-clock fields aside).
        _, again, _ = run(*args)
        timing = ("wall_s", "cycle_mean_us", "cycle_p99_us", "cycle_max_us")
        strip = lambda rs: [{k: v for k, v in r.items() if k not in timing} for r in rs]  # noqa: E731
        self.assertEqual(strip(rows), strip([json.loads(l) for l in again.splitlines()]))
        for r in rows:  # intervals hold the rate; collisions are split by who moved
            for k in ("success", "collision", "timeout"):
                self.assertLessEqual(r[k + "_ci"][0], r[k + "_rate"])
                self.assertGreaterEqual(r[k + "_ci"][1], r[k + "_rate"])
            self.assertEqual(r["collisions_moving"] + r["collisions_hit"], round(r["collision_rate"] * 6))
            self.assertLessEqual(r["cycle_mean_us"], r["cycle_p99_us"])
        self.assertIn("McNemar", rows[3]["paired"])
        code, _, err = run("bench", "dynamic", "--count", "0")
        self.assertEqual(code, 2)
        code, _, err = run("bench", "dynamic", "--count", "1", "--dwa-set", "{stand_time: -1}")
        self.assertEqual(code, 2)
        self.assertIn("stand_time", err)

    def test_pinned_sample(self):
        # 20 worlds a level (seed 1), the improved evaluation: the figures of the safety issue's
        # work, pinned so that a change shows (README: the full suite and its intervals).
        code, out, err = run("bench", "dynamic", "--count", "20", "--dwa", "improved", "--json")
        self.assertEqual(code, 0, err)
        rows = {r["level"]: r for r in map(json.loads, out.splitlines())}
        got = {k: (round(r["success_rate"] * 20), round(r["collision_rate"] * 20), r["collisions_moving"])
               for k, r in rows.items()}
        # (2026-12-17: the evasion's wider escape and the replayed forecasts moved the hard
        # sample from 18 to 14 reached; the tracker's manoeuvre restart from 14 to 15, its
        # collisions driving into a mover 4 -> 1; 2026-12-20: the evasion's manoeuvres and its
        # tie-break for rollouts that meet a mover, the contingency against unseen turns: hard 15
        # reached, collisions 4 -> 1, one easy world a timeout; 2026-12-21: the space-time
        # sub-goal, hard 17 reached, collisions 1 -> 2 (within this sample's noise: on the 600
        # held-out worlds 3.8% -> 2.8%), the easy timeout gone; later on 2026-12-21: the evasion's
        # off-course order, hard collisions 2 -> 1, none driving into a mover; 2026-12-22: the
        # evasion's way out and the longest escape, hard collisions 1 -> 3, all hits (this
        # sample's noise: on the 3,600 worlds of seeds 1-12, 42 -> 37 and driving into a mover
        # 13 -> 6); README for the 600-world figures)
        self.assertEqual(got, {"easy": (20, 0, 0), "medium": (20, 0, 0), "hard": (17, 3, 0)})


class Campaign(unittest.TestCase):
    """A suite spread over shards (GNU parallel, as the README shows), resumed, and merged."""

    DYNAMIC = ("bench", "dynamic", "--count", "6", "--seed", "3", "--jobs", "1")
    TIMING = ("wall_s", "threads", "cycle_mean_us", "cycle_p99_us", "cycle_max_us", "reached")

    def shards(self, d, args, n=2):
        files = [os.path.join(d, f"s{i}.jsonl") for i in range(1, n + 1)]
        if shutil.which("parallel"):
            p = subprocess.run(["parallel", "--halt", "now,fail=1", GRIDNAV, *args, "--shard", "{}/" + str(n),
                                "--jsonl", os.path.join(d, "s{}.jsonl"), ":::", *map(str, range(1, n + 1))],
                               capture_output=True, text=True, timeout=300)
            self.assertEqual(p.returncode, 0, p.stderr)
        else:  # scripts/deps.sh installs parallel; without it the same runs side by side
            procs = [subprocess.Popen([GRIDNAV, *args, "--shard", f"{i}/{n}", "--jsonl", f],
                                      stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
                     for i, f in enumerate(files, 1)]
            for q in procs:
                self.assertEqual(q.wait(timeout=300), 0)
        return files

    def test_two_shards_merge_to_the_unsharded_runs_summaries_byte_for_byte(self):
        with tempfile.TemporaryDirectory() as d:
            whole = os.path.join(d, "all.jsonl")
            code, out, err = run(*self.DYNAMIC, "--json", "--jsonl", whole)
            self.assertEqual(code, 0, err)
            single = [json.loads(l) for l in out.splitlines()]
            with open(whole) as f:
                records = [json.loads(l) for l in f]
            self.assertEqual(len(records), 2 * 3 * 6)
            self.assertEqual({r["seed"] for r in records}, {3})
            self.assertEqual(len({r["params"] for r in records}), 2)  # one digest an evaluation
            files = self.shards(d, self.DYNAMIC)
            for flags in ((), ("--json",)):
                a = run("bench", "merge", *flags, whole)
                b = run("bench", "merge", *flags, *files)
                self.assertEqual(a[0], 0, a[2])
                self.assertEqual(a[1], b[1])  # byte-identical
            merged = [json.loads(l) for l in run("bench", "merge", "--json", *files)[1].splitlines()]
            self.assertEqual(len(merged), len(single))
            for m, r in zip(merged, single):  # the numbers the unsharded run printed itself
                self.assertEqual((m["dwa"], m["group"]), (r["dwa"], r["level"]))
                for k, v in r.items():
                    if k not in self.TIMING and k in m:
                        self.assertEqual(m[k], v, k)
            self.assertIn("McNemar", merged[3]["paired"])
            code, out, _ = run("bench", "merge", "--timing", "--json", *files)
            self.assertIn("cycle_max_us", json.loads(out.splitlines()[0]))

    def test_a_resumed_run_makes_only_what_is_missing(self):
        with tempfile.TemporaryDirectory() as d:
            whole = os.path.join(d, "all.jsonl")
            self.assertEqual(run(*self.DYNAMIC, "--jsonl", whole)[0], 0)
            with open(whole) as f:
                lines = f.readlines()
            part = os.path.join(d, "part.jsonl")
            with open(part, "w") as f:  # interrupted: 20 records and half of the 21st
                f.write("".join(lines[:20]) + lines[20][:50])
            code, _, err = run(*self.DYNAMIC, "--jsonl", part, "--resume")
            self.assertEqual(code, 0, err)
            self.assertIn("20 records in", err)
            self.assertIn("this run's 16 episodes or queries", err)
            self.assertEqual(run("bench", "merge", part)[1], run("bench", "merge", whole)[1])
            code, _, err = run(*self.DYNAMIC, "--jsonl", part, "--resume")  # nothing left to run
            self.assertEqual(code, 0, err)
            with open(part) as f:
                self.assertEqual(len(f.readlines()), 36)

    def test_the_slurm_example_runs_as_an_array_task(self):
        script = os.path.join(DATA, "..", "..", "scripts", "slurm_campaign.sh")
        with tempfile.TemporaryDirectory() as d:
            env = dict(os.environ, SHARDS="2", COUNT="2", GRIDNAV=GRIDNAV)
            for task in ("1", "2"):
                p = subprocess.run(["bash", script], cwd=d, env=dict(env, SLURM_ARRAY_TASK_ID=task),
                                   capture_output=True, text=True, timeout=300)
                self.assertEqual(p.returncode, 0, p.stderr)
            whole = os.path.join(d, "all.jsonl")
            self.assertEqual(run("bench", "dynamic", "--count", "2", "--seed", "7", "--jsonl", whole)[0], 0)
            shards = [os.path.join(d, "campaign", f"shard-{i}.jsonl") for i in (1, 2)]
            self.assertEqual(run("bench", "merge", *shards)[1], run("bench", "merge", whole)[1])
            p = subprocess.run(["bash", script], cwd=d, env=env, capture_output=True, text=True)
            self.assertNotEqual(p.returncode, 0)  # not an array task
            self.assertIn("job array", p.stderr)

    def test_scen_queries_shard_and_merge_with_the_totals(self):
        with tempfile.TemporaryDirectory() as d:
            for name in ("arena", "arena2"):  # two .scen files: the merge adds the total a planner
                shutil.copy(ARENA, os.path.join(d, name + ".map"))
                with open(ARENA_SCEN) as f, open(os.path.join(d, name + ".map.scen"), "w") as g:
                    g.write(f.read().replace("arena.map", name + ".map"))
            scen = ("bench", "scen", d, "--planners", "astar,jps", "--every", "3")
            whole = os.path.join(d, "all.jsonl")
            code, out, err = run(*scen, "--json", "--jsonl", whole)
            self.assertEqual(code, 0, err)
            single = [json.loads(l) for l in out.splitlines()]
            with open(whole) as f:
                records = [json.loads(l) for l in f]
            self.assertEqual(len(records), 2 * 2 * math.ceil(len(scen_queries(ARENA_SCEN)) / 3))
            self.assertEqual(records[0]["query"]["status"], "optimal")
            files = self.shards(os.path.join(d), scen, n=3)
            self.assertEqual(run("bench", "merge", whole)[1], run("bench", "merge", *files)[1])
            merged = [json.loads(l) for l in run("bench", "merge", "--json", *files)[1].splitlines()]
            self.assertEqual([(m["scen"], m["planner"]) for m in merged],
                             [(r["scen"], r["planner"]) for r in single])  # the files', then "all"
            for m, r in zip(merged, single):
                for k, v in r.items():
                    if k not in ("mean_us", "p95_us"):
                        self.assertEqual(m[k], v, k)
            timed = json.loads(run("bench", "merge", "--json", "--timing", whole)[1].splitlines()[0])
            self.assertGreater(timed["mean_us"], 0.0)

    def test_smooth_paths_merge_to_the_runs_own_json_rows(self):
        with tempfile.TemporaryDirectory() as d:
            smooth = ("bench", "smooth", "--data", DATA, "--every", "2")
            whole = os.path.join(d, "all.jsonl")
            code, out, err = run(*smooth, "--json", "--jsonl", whole)
            self.assertEqual(code, 0, err)
            files = self.shards(d, smooth)
            self.assertEqual(run("bench", "merge", "--json", *files)[1], out)  # byte-identical
            with open(whole) as f:
                self.assertEqual(json.loads(f.readline())["suite"], "smooth-movingai")

    def test_bad_flags_and_records_are_named(self):
        with tempfile.TemporaryDirectory() as d:
            code, _, err = run("bench", "dynamic", "--count", "1", "--resume")
            self.assertEqual(code, 2)
            self.assertIn("resume needs a jsonl file", err)
            for bad in ("3/2", "0/1", "1", "x/2"):
                code, _, err = run("bench", "dynamic", "--count", "1", "--shard", bad)
                self.assertEqual(code, 2, bad)
                self.assertIn("--shard", err)
            rec = os.path.join(d, "r.jsonl")
            with open(rec, "w") as f:
                f.write('{"suite": "dynamic"}\n')
            code, _, err = run("bench", "merge", rec)
            self.assertEqual(code, 2)
            self.assertIn(f"{rec}:1: not a campaign record: no 'group'", err)
            good = os.path.join(d, "g.jsonl")
            self.assertEqual(run("bench", "dynamic", "--count", "1", "--dwa", "improved", "--jsonl", good)[0], 0)
            code, _, err = run("bench", "merge", good, good)
            self.assertEqual(code, 2)
            self.assertIn(f"comes twice ({good}:1 and {good}:1)", err)
            with open(good) as f:
                before = f.read()
            code, _, err = run("bench", "dynamic", "--count", "1", "--jsonl", good, "--dwa-set", "{stand_time: -1}")
            self.assertEqual(code, 2)
            with open(good) as f:  # a failed run leaves the old records
                self.assertEqual(f.read(), before)
            self.assertEqual(sorted(os.listdir(d)), ["g.jsonl", "r.jsonl"])

    @unittest.skipUnless(os.path.isdir(os.path.join(SHARED, "barn")), "no shared BARN data")
    def test_phases_and_barn_records(self):
        with tempfile.TemporaryDirectory() as d:
            phases = ("bench", "phases", os.path.join(DATA, "..", "..", "experiments", "scenarios",
                                                      "simple_dynamic.yaml"), "--phases", "4", "--jobs", "1")
            whole = os.path.join(d, "p.jsonl")
            self.assertEqual(run(*phases, "--jsonl", whole)[0], 0)
            files = self.shards(d, phases)
            self.assertEqual(run("bench", "merge", whole)[1], run("bench", "merge", *files)[1])
            barn = os.path.join(d, "b.jsonl")
            code, out, err = run("bench", "barn", "--data", os.path.join(SHARED, "barn"), "--worlds", "eval", "--dwa", "improved", "--shard", "1/5", "--json",
                                 "--jsonl", barn)
            self.assertIn(code, (0, 1), err)
            m = json.loads(run("bench", "merge", "--json", barn)[1])
            self.assertEqual(m["worlds"], 10)  # worlds 0, 30, ..., 270: every fifth of 0, 6, ..., 294
            self.assertEqual(m["tuning"]["worlds"] + m["held_out"]["worlds"], 10)
            self.assertAlmostEqual(m["score"], json.loads(out)["score"], places=12)


class Params(unittest.TestCase):
    """The DWA parameters' table, from the code."""

    def test_readme_holds_the_table(self):
        code, out, err = run("params", "--markdown")
        self.assertEqual(code, 0, err)
        self.assertIn("| `robot.v_max` | m/s | > 0 | 1 | 1 | 0.3 |", out)
        self.assertIn("| `normalization` |  | none, sum or minmax | sum |", out)
        with open(os.path.join(os.path.dirname(DATA), "..", "README.md")) as f:
            readme = f.read()
        start = readme.index("<!-- gridnav params --markdown -->\n") + len("<!-- gridnav params --markdown -->\n")
        end = readme.index("<!-- end of gridnav params -->")
        self.assertEqual(readme[start:end], out, "README's parameter table is stale: rerun gridnav params --markdown")

    def test_plain(self):
        code, out, _ = run("params")
        self.assertEqual(code, 0)
        self.assertEqual(len(out.splitlines()), 95)  # 35 navigator, 12 tracker, 8 robot and 40 other DWA rows


class BenchPhases(unittest.TestCase):
    """The paper's dynamic scenarios with random mover phases."""

    def test_pinned_sample(self):
        code, out, err = run("bench", "phases", "--phases", "10", "--experiments", EXPERIMENTS, "--json")
        self.assertEqual(code, 0, err)
        rows = [json.loads(l) for l in out.splitlines()]
        got = {(r["scenario"], r["dwa"]): (round(r["success_rate"] * 10), round(r["collision_rate"] * 10))
               for r in rows}
        # (2026-12-21: the sine weight's default k = 0.4 changes the routes: the classic evaluation
        # runs up mover 2's corridor on the complex map and is caught there in 8 of these 10 draws;
        # the improved one, leaving the mover's course, reaches them all; 2026-12-22: with the
        # paper preset's evasion_sidestep it is no longer hit in standard_dynamic's draw 6, README)
        self.assertEqual(got, {("simple_dynamic", "classic"): (10, 0), ("simple_dynamic", "improved"): (10, 0),
                               ("standard_dynamic", "classic"): (10, 0), ("standard_dynamic", "improved"): (10, 0),
                               ("complex_dynamic", "classic"): (2, 8), ("complex_dynamic", "improved"): (10, 0)})
        improved = [r for r in rows if r["dwa"] == "improved"]
        self.assertTrue(all("McNemar" in r["paired"] for r in improved))
        self.assertEqual([f for r in improved for f in r["failures"]], [])
        classic = [r for r in rows if r["dwa"] == "classic"]
        self.assertEqual([f for r in classic for f in r["failures"]],
                         [[i, "collision"] for i in (0, 1, 2, 5, 6, 7, 8, 9)])

    def test_traces_of_the_draws_not_reached(self):
        with tempfile.TemporaryDirectory() as d:
            # the classic evaluation: the improved one reaches all 10 draws
            code, out, err = run("bench", "phases", os.path.join(EXPERIMENTS, "scenarios", "complex_dynamic.yaml"), "--phases",
                                 "10", "--dwa", "classic", "--traces", d, "--json")
            self.assertEqual(code, 0, err)
            failures = json.loads(out.splitlines()[0])["failures"]
            names = sorted(os.listdir(d))
            self.assertEqual(names, sorted(f"complex_dynamic_{i}_classic.json" for i, _ in failures))
            self.assertTrue(names)
            with open(os.path.join(d, names[0])) as f:
                trace = json.load(f)
            self.assertEqual(trace["format"], "gridnav-trace-1")
            self.assertFalse(trace["result"]["success"])
            if trace["result"]["collision"]:
                self.assertTrue(trace["result"]["contacts"])

    def test_bad_arguments(self):
        code, _, err = run("bench", "phases", "--phases", "0")
        self.assertEqual(code, 2)
        code, _, err = run("bench", "phases", os.path.join(EXPERIMENTS, "nowhere.yaml"))
        self.assertEqual(code, 2)
        self.assertIn("nowhere.yaml", err)


@unittest.skipUnless(os.path.isdir(os.path.join(SHARED, "mrpb")) or os.environ.get("CI"),
                     "no shared MRPB data")
class BenchSmooth(unittest.TestCase):
    def test_fixture_data(self):
        # tests/data holds movingai/arena.* and no BARN stack: only the Moving AI suite runs.
        code, out, err = run("bench", "smooth", "--data", DATA, "--json")
        self.assertEqual(code, 0, err)
        rows = [json.loads(l) for l in out.splitlines()]
        self.assertEqual(rows[-1]["suite"], "movingai (all files)")
        self.assertEqual(rows[-1]["paths"], 160)
        self.assertEqual(rows[-1]["violations"], 0)
        self.assertLess(rows[-1]["median_increase"], 0.02)

    def test_no_data(self):
        code, _, err = run("bench", "smooth", "--data", "/nonexistent")
        self.assertEqual(code, 2)
        self.assertIn("no movingai/ or barn/", err)


class BenchScen(unittest.TestCase):
    def test_json_lines_per_planner(self):
        code, out, err = run("bench", "scen", ARENA_SCEN, "--json")
        self.assertEqual(code, 0, err)
        rows = [json.loads(l) for l in out.splitlines()]
        self.assertEqual([r["planner"] for r in rows],
                         ["dijkstra", "astar", "jps", "jps-improved", "bijps"])
        for r in rows:
            for key in ["planner", "queries", "optimal", "suboptimal", "failed", "max_ratio",
                        "mean_ratio", "mean_us", "p95_us", "mean_expanded"]:
                self.assertIn(key, r)
            self.assertEqual(r["queries"], 160)
            self.assertEqual(r["failed"], 0)
            if r["planner"] in ("dijkstra", "astar", "jps"):
                self.assertEqual(r["optimal"], 160)
                self.assertAlmostEqual(r["max_ratio"], 1.0, delta=1e-4)
            self.assertGreaterEqual(r["max_ratio"], r["mean_ratio"])
            self.assertGreaterEqual(r["p95_us"], 0.0)

    def test_exact_planners_against_astar(self):
        code, out, err = run("bench", "scen", ARENA_SCEN, "--planners", "astar,jps2-plus,subgoal")
        self.assertEqual(code, 0, err)
        for planner in ("jps2-plus", "subgoal"):
            self.assertIn(f"{planner} vs astar:", out)
        self.assertIn("subgoal: its subgoal graph built 1 time in", out)
        self.assertIn("jps2-plus: its jump table built 1 time in", out)
        rows = [l.split() for l in out.splitlines() if l.startswith(("jps2-plus ", "subgoal ")) and "vs" not in l]
        self.assertEqual([(r[1], r[2]) for r in rows], [("160", "160"), ("160", "160")])

    def test_a_directory_goes_on_after_a_bad_file(self):
        with tempfile.TemporaryDirectory() as d:
            for f in ("arena.map", "arena.map.scen"):
                with open(os.path.join(DATA, "movingai", f)) as src, open(os.path.join(d, f), "w") as dst:
                    dst.write(src.read())
            with open(os.path.join(d, "broken.map.scen"), "w") as f:
                f.write("version 1\nbad line\n")
            code, out, err = run("bench", "scen", d, "--planners", "jps", "--json")
            self.assertEqual(code, 2, err)
            self.assertIn("broken.map.scen:2", err)
            self.assertIn("1 of 2 files skipped", err)
            rows = [json.loads(l) for l in out.splitlines()]
            self.assertEqual([(r["scen"], r["queries"]) for r in rows], [("arena.map.scen", 160), ("all", 160)])

    def test_ablation_rows(self):
        code, out, err = run("bench", "scen", ARENA_SCEN, "--planners", "jps-improved",
                             "--ablation", "--json")
        self.assertEqual(code, 0, err)
        rows = [json.loads(l) for l in out.splitlines()]
        self.assertEqual([r["planner"] for r in rows],
                         ["jps-improved", "jps-imp:prune", "jps-imp:weight", "jps-imp:none"])
        self.assertTrue(all(r["failed"] == 0 for r in rows))

    def test_directory_and_table(self):
        code, out, err = run("bench", "scen", os.path.join(DATA, "movingai"), "--planners",
                             "astar,jps", "--every", "4")
        self.assertEqual(code, 0, err)
        self.assertIn("arena.map.scen (49 x 49, 160 queries)", out)
        self.assertIn("jps vs astar:", out)
        self.assertIn("peak memory:", out)

    def test_bad_scen(self):
        with tempfile.TemporaryDirectory() as d:
            s = os.path.join(d, "x.map.scen")
            with open(s, "w") as f:
                f.write("version 1\n0\tarena.map\t49\t49\t1\t11\t1\n")
            code, _, err = run("bench", "scen", s, "--map", ARENA)
            self.assertEqual(code, 2)
            self.assertIn(f"{s}:2: expected 9 columns", err)
            with open(s, "w") as f:
                f.write("version 1\n0\tarena.map\t40\t49\t1\t11\t1\t12\t1\n")
            code, _, err = run("bench", "scen", s, "--map", ARENA)
            self.assertEqual(code, 2)
            self.assertIn("query is for a 40 x 49 map", err)
            code, _, err = run("bench", "scen", s)
            self.assertEqual(code, 2)
            self.assertIn("cannot find its map", err)

    def test_a_wrong_optimum_in_the_file_is_named_apart_from_an_invalid_path(self):
        with tempfile.TemporaryDirectory() as d:
            s = os.path.join(d, "x.map.scen")
            q = scen_queries(ARENA_SCEN)[-1]
            with open(s, "w") as f:  # the last query twice: its true optimum, then twice it
                f.write("version 1\n" + "\t".join(q) + "\n" + "\t".join(q[:8] + [str(float(q[8]) * 2)]) + "\n")
            code, out, err = run("bench", "scen", s, "--map", ARENA, "--planners", "jps", "--json")
            self.assertEqual(code, 0, err)
            j = json.loads(out.splitlines()[0])
            self.assertEqual((j["optimal"], j["optimum_wrong"], j["invalid"]), (1, 1, 0))
            code, out, err = run("bench", "scen", s, "--map", ARENA, "--planners", "jps")
            self.assertIn("jps: 1 valid paths shorter than the file's optimum (the optimum in the file is wrong"
                          "; lines 3)", out)


class Outputs(unittest.TestCase):
    """A failed, interrupted or concurrent run never leaves a half-written output in place of a good one."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def path(self, name, content=None):
        p = os.path.join(self.dir, name)
        if content is not None:
            with open(p, "w") as f:
                f.write(content)
        return p

    def read(self, name):
        with open(os.path.join(self.dir, name)) as f:
            return f.read()

    def test_a_failed_render_leaves_the_old_picture(self):
        old = self.path("out.svg", "old picture")
        bad = self.path("bad.json", '{"format": "gridnav-trace", "world": ')
        code, _, err = run("render", bad, "-o", old)
        self.assertEqual(code, 2, err)
        self.assertEqual(self.read("out.svg"), "old picture")
        self.assertEqual(sorted(os.listdir(self.dir)), ["bad.json", "out.svg"])  # no temporary left

    def test_a_failed_bench_leaves_the_old_json_lines(self):
        old = self.path("rows.jsonl", "old rows\n")
        bad = self.path("bad.scen", "version 1\n0 arena.map 49 49 1 1 2 2 zz\n")
        code, _, err = run("bench", "scen", bad, "--map", ARENA, "--jsonl", old)
        self.assertEqual(code, 2, err)
        self.assertEqual(self.read("rows.jsonl"), "old rows\n")

    def test_a_picture_too_large_is_refused_before_it_is_drawn(self):
        trace = self.path("t.json")
        code, _, err = run("simulate", os.path.join(EXPERIMENTS, "scenarios", "u_trap.yaml"), "--trace", trace)
        self.assertEqual(code, 0, err)
        code, _, err = run("render", trace, "-o", self.path("big.png"), "--width", "20000")
        self.assertEqual(code, 2, err)
        self.assertIn("px; at most 50 million (a smaller --width)", err)
        self.assertFalse(os.path.exists(self.path("big.png")))

    def test_a_full_disk_is_an_error(self):
        with open("/dev/full", "w") as full:
            p = subprocess.run([GRIDNAV, "params", "--markdown"], stdout=full, stderr=subprocess.PIPE,
                               text=True, timeout=60)
        self.assertEqual(p.returncode, 3, p.stderr)
        self.assertIn("No space left on device", p.stderr)
        code, _, err = run("bench", "scen", ARENA_SCEN, "--planners", "jps", "--jsonl", "/dev/full")
        self.assertEqual(code, 3, err)
        self.assertIn("/dev/full", err)

    def test_paper_does_not_replace_a_directory_it_did_not_write(self):
        home = self.path("home")
        os.mkdir(home)
        self.path(os.path.join("home", "notes.txt"), "mine")
        code, _, err = run("paper", "--no-suites", "--out", home, "--experiments", EXPERIMENTS)
        self.assertEqual(code, 2, err)
        self.assertIn("holds no report.md; not replacing it", err)
        self.assertEqual(os.listdir(home), ["notes.txt"])


class MrpbInput(unittest.TestCase):
    @staticmethod
    def scene(d, start_x):
        scene = os.path.join(d, "move_base_benchmark", "map10cm", "room")
        os.makedirs(scene)
        with open(os.path.join(scene, "map.pgm"), "wb") as f:
            f.write(b"P5\n40 40\n255\n" + bytes([254]) * 1600)  # 4 x 4 m, all free
        with open(os.path.join(scene, "map.yaml"), "w") as f:
            f.write("image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\n"
                    "occupied_thresh: 0.65\nfree_thresh: 0.196\n")
        with open(os.path.join(scene, "config.txt"), "w") as f:
            f.write("# Test 1\n" + "".join(f'<arg name="{k}" default="{v}"/>\n' for k, v in [
                ("initial_pose_x", start_x), ("initial_pose_y", 2.0), ("initial_pose_a", 0.0),
                ("goal_pose_x", 3.0), ("goal_pose_y", 2.0), ("goal_pose_a", 0.0)]))

    def test_a_start_off_the_map_is_bad_input_not_a_collision(self):
        with tempfile.TemporaryDirectory() as d:
            self.scene(d, 9.0)
            code, out, err = run("bench", "mrpb", "--data", d, "--dwa", "improved", "--jobs", "1", timeout=120)
        self.assertEqual(code, 2, err)
        self.assertIn("config.txt: test 1: the start (9, 2) is inside an obstacle or off the map", err)

    def test_some_scenes_only_and_a_scene_that_is_not_there(self):
        with tempfile.TemporaryDirectory() as d:
            self.scene(d, 1.0)
            code, out, err = run("bench", "mrpb", "--data", d, "--scenes", "room", "--dwa", "improved", "--json",
                                 "--jobs", "1", timeout=120)
            self.assertEqual(code, 0, err)
            rows = [json.loads(line) for line in out.splitlines()]
            self.assertEqual([(r["scene"], r["test"], r["success"]) for r in rows], [("room", 1, True)])
            code, _, err = run("bench", "mrpb", "--data", d, "--scenes", "room,hall", "--jobs", "1")
        self.assertEqual(code, 2, err)
        self.assertIn("no MRPB scene 'hall' under", err)
        self.assertIn("(there are room)", err)

    def test_ros_parameter_files_applied_listed_and_refused(self):
        with tempfile.TemporaryDirectory() as d:
            self.scene(d, 1.0)
            params = os.path.join(d, "dwa.yaml")

            def bench_with(text):
                with open(params, "w") as f:
                    f.write(text)
                return run("bench", "mrpb", "--data", d, "--dwa", "improved", "--jobs", "1",
                           "--ros-params", params, timeout=120)

            code, out, err = bench_with("DWAPlannerROS:\n  max_vel_x: 0.4\n  occdist_scale: 0.02\n")
            self.assertEqual(code, 0, err)
            self.assertIn(f"read {params}:2: max_vel_x -> robot.v_max = 0.4", err)
            self.assertIn(f"ignored {params}:3: occdist_scale: scoring bias", err)
            self.assertIn("MRPB, improved+ros DWA: 1 of 1 cases reached", out)
            code, out, err = bench_with("DWAPlannerROS:\n  max_vel_x: [1, 2]\n")
            self.assertEqual(code, 2, err)
            self.assertIn(f"{params}:2:", err)
            self.assertIn("max_vel_x", err)


if __name__ == "__main__":
    unittest.main(verbosity=2)
