"""Hostile input, end to end (issue 13): every case a crafted file, parameter or output that once
crashed, hung, ate memory, gave an unclear answer or lost data. Each runs the real tool in a child
process bounded in time (TIMEOUT_S) and address space (LIMIT_BYTES), and must: exit with the
expected code, say what it says (the file, and the line or key where there is one), stay under
PEAK_BYTES of resident memory, never print a sanitizer's or the C++ runtime's last words, and leave
a file that was there before as it was.

usage: test_hostile.py GRIDNAV EXPERIMENTS_DIR [unittest arguments]
"""
import json
import os
import resource
import signal
import subprocess
import sys
import tempfile
import time
import unittest

GRIDNAV = sys.argv.pop(1)
EXPERIMENTS = os.path.abspath(sys.argv.pop(1))
OPEN_MAP = os.path.join(EXPERIMENTS, "maps", "open.txt")
SHARED = os.path.join(os.path.dirname(os.path.dirname(EXPERIMENTS)), "shared", "data")

TIMEOUT_S = 60           # a hang is a failure, not a slow test
PEAK_BYTES = 1 << 30     # resident memory of any rejected input
LIMIT_BYTES = 4 << 30    # address space: a runaway allocation fails instead of taking the machine
CRASH_WORDS = ("terminate called", "Segmentation fault", "AddressSanitizer", "runtime error:", "Aborted",
               "std::bad_alloc", "what():")


def limits():
    """The child's bounds: its address space, and no core file."""
    resource.setrlimit(resource.RLIMIT_AS, (LIMIT_BYTES, LIMIT_BYTES))
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))


def run_bounded(args, stdout=None):
    """(exit code, stderr, peak resident bytes, seconds) of gridnav ARGS in a bounded child."""

    with tempfile.TemporaryFile() as err, open(os.devnull, "w") as null:
        t0 = time.monotonic()
        p = subprocess.Popen([GRIDNAV, *args], stdout=stdout or null, stderr=err, preexec_fn=limits)
        while True:
            pid, status, usage = os.wait4(p.pid, os.WNOHANG)
            if pid:
                break
            if time.monotonic() - t0 > TIMEOUT_S:
                p.kill()
                os.wait4(p.pid, 0)
                raise AssertionError(f"gridnav {' '.join(args)}: no answer within {TIMEOUT_S} s (a hang)")
            time.sleep(0.02)
        p.returncode = os.waitstatus_to_exitcode(status)  # so Popen does not wait again
        seconds = time.monotonic() - t0
        err.seek(0)
        return p.returncode, err.read().decode("utf-8", "replace"), usage.ru_maxrss * 1024, seconds


class Hostile(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def file(self, name, content):
        p = os.path.join(self.dir, name)
        os.makedirs(os.path.dirname(p), exist_ok=True)
        with open(p, "wb" if isinstance(content, bytes) else "w") as f:
            f.write(content)
        return p

    def scenario(self, name="s.yaml", **keys):
        """A scenario on the open map (start (1, 4), goal (11, 4)), with KEYS over it; a value
        that is a str is written as it stands (YAML), so a key can be given any text."""
        base = {"map": OPEN_MAP, "resolution": "0.2", "start": "[1.0, 4.0, 0.0]", "goal": "[11.0, 4.0]",
                "time_limit": "60", "dwa": "{preset: improved}"}
        base.update(keys)
        return self.file(name, "".join(f"{k}: {v}\n" for k, v in base.items() if v is not None))

    def refused(self, args, *says, code=2, keep=None):
        """Runs ARGS and checks the answer: CODE, every text of SAYS in stderr, bounded memory,
        no crash; KEEP: a path whose content must be what it was."""
        kept = None
        if keep:
            with open(keep, "rb") as f:
                kept = f.read()
        got, err, peak, seconds = run_bounded(args)
        what = f"gridnav {' '.join(args)}\n{err}"
        self.assertEqual(got, code, what)
        for s in says:
            self.assertIn(s, err, what)
        for w in CRASH_WORDS:
            self.assertNotIn(w, err, what)
        self.assertLess(peak, PEAK_BYTES, f"{what}\npeak {peak / 2**20:.0f} MB")
        if keep:
            with open(keep, "rb") as f:
                self.assertEqual(f.read(), kept, f"{what}\n{keep} changed")
        return err

    # ---- files that are not what they claim to be ----

    def test_a_fifo_map_is_refused_at_once(self):
        fifo = os.path.join(self.dir, "map.txt")
        os.mkfifo(fifo)
        self.refused(["plan", "--map", fifo, "--start", "1,1", "--goal", "2,2"], fifo, "not a regular file")

    def test_a_device_map_is_refused_unread(self):
        self.refused(["plan", "--map", "/dev/zero", "--start", "1,1", "--goal", "2,2"], "/dev/zero",
                     "not a regular file")

    def test_a_directory_map_is_refused(self):
        d = os.path.join(self.dir, "maps.map")
        os.mkdir(d)
        self.refused(["plan", "--map", d, "--start", "1,1", "--goal", "2,2"], d)

    def test_an_empty_map(self):
        m = self.file("empty.map", "")
        self.refused(["plan", "--map", m, "--start", "1,1", "--goal", "2,2"], m)

    def test_a_huge_header_is_refused_before_it_is_allocated(self):
        cases = [
            ("huge.map", "type octile\nheight 1000000000\nwidth 1000000000\nmap\n", "height"),
            ("huge.pgm", b"P5\n100000 100000\n255\n", "100000"),
            ("huge.npy", None, "outside 1..32768"),
        ]
        for name, content, says in cases:
            if content is None:
                header = "{'descr': '|u1', 'fortran_order': False, 'shape': (1000000, 1000000), }"
                header += " " * (63 - (10 + len(header)) % 64) + "\n"
                content = b"\x93NUMPY\x01\x00" + len(header).to_bytes(2, "little") + header.encode() + b"\0" * 64
            m = self.file(name, content)
            with self.subTest(name):
                self.refused(["plan", "--map", m, "--start", "1,1", "--goal", "2,2", "--resolution", "0.1"],
                             m, says)

    def test_a_file_too_large_is_refused_unread(self):
        s = os.path.join(self.dir, "big.yaml")
        with open(s, "wb") as f:
            f.truncate(3 << 30)  # 3 GB of holes: read, it would take the memory limit
        self.refused(["simulate", s], s, "larger than")

    def test_binary_garbage_as_a_scenario(self):
        s = self.file("garbage.yaml", bytes(range(256)) * 64)
        self.refused(["simulate", s], s)

    def test_json_nested_beyond_any_stack(self):
        deep = self.file("deep.json", '{"format": "gridnav-trace-1", "world": ' + "[" * 100000 + "]" * 100000 + "}")
        out = self.file("out.html", "the old page")
        self.refused(["render", deep, "-o", out], deep, keep=out)

    def test_a_trace_whose_format_is_no_string(self):
        # The trace fuzzer's first hour (2026-12-22): the JSON library's type_error escaped.
        for name, text in [("object.json", '{"format": {"o": 0.0}}'), ("number.json", '{"format": 1}')]:
            with self.subTest(name):
                t = self.file(name, text)
                out = self.file("out.html", "the old page")
                self.refused(["render", t, "-o", out], t, "not a gridnav trace", keep=out)

    def test_yaml_nested_beyond_any_stack(self):
        s = self.file("deep.yaml", "movers: " + "[" * 100000 + "]" * 100000 + "\n")
        self.refused(["simulate", s], s)

    def test_a_50_kb_line_in_an_mrpb_config(self):
        scene = os.path.join(self.dir, "mrpb", "move_base_benchmark", "map10cm", "room")
        self.file(os.path.join(scene, "map.pgm"), b"P5\n40 40\n255\n" + bytes([254]) * 1600)
        self.file(os.path.join(scene, "map.yaml"), "image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n"
                  "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n")
        config = self.file(os.path.join(scene, "config.txt"), "# Test 1\n<arg name=\"" + "x" * 50000 + "\n")
        self.refused(["bench", "mrpb", "--data", os.path.join(self.dir, "mrpb"), "--dwa", "improved",
                      "--jobs", "1"], config, "no test case")  # not a suite of 0 cases, reported as run

    # ---- parameters whose work would be unbounded, or whose value is no number ----

    def test_parameters_that_imply_unbounded_work(self):
        cases = [
            ({"navigator": "{sample_spacing: 1e-300}"}, "sample_spacing"),
            ({"dwa": "{preset: improved, dt: 1e-300}"}, "predict_time / dt"),
            ({"dwa": "{preset: improved, predict_time: 1e-300}"}, "'predict_time'"),
            ({"dwa": "{preset: improved, v_res: 1e-9}"}, "v_res"),
            ({"dwa": "{preset: improved, v_res: 1e-300}"}, "v_res"),
            ({"dwa": "{preset: improved, omega_res: 1e-300}"}, "omega_res"),
            ({"time_limit": "1e9"}, "time_limit"),
            ({"resolution": "1e300"}, "resolution"),
            ({"resolution": "1e-300"}, "the start is inside an obstacle or the map edge"),  # a map of 1e-298 m
        ]
        for keys, says in cases:
            with self.subTest(keys):
                s = self.scenario(**keys)
                self.refused(["simulate", s], s, says)

    def test_numbers_that_are_not_numbers(self):
        cases = [
            ({"dwa": "{preset: improved, v_max: .nan}"}, "v_max"),
            ({"dwa": "{preset: improved, d_safe: -1}"}, "d_safe"),
            ({"dwa": "{preset: improved, accel: .inf}"}, "accel"),
            ({"seed": "1e20"}, "'seed' must be an integer"),
            ({"start": "[.nan, 4.0, 0.0]"}, "start"),
            ({"goal": "[11.0, 1e308]"}, "goal"),
        ]
        for keys, says in cases:
            with self.subTest(keys):
                s = self.scenario(**keys)
                self.refused(["simulate", s], s, says)

    def test_movers_that_cannot_move(self):
        mover = "[{shape: disc, radius: 0.3, speed: %s, waypoints: %s, phase: %s}]"
        track = "[[6.0, 0.5], [6.0, 7.5]]"
        cases = [
            (mover % ("0", track, "0"), "speed"),
            (mover % ("-0.5", track, "0"), "speed"),
            (mover % ("0.5", "[]", "0"), "waypoints"),
            (mover % ("0.5", "[[6.0, 0.5]]", "0"), "waypoints"),
            (mover % ("0.5", "[[6.0, 0.5], [6.0, 0.5]]", "0"), "route has zero length"),
            (mover % ("0.5", "[[1e308, 0.5], [-1e308, 7.5]]", "0"), "waypoint must be finite"),
            (mover % ("0.5", track, "soon"), "phase"),
        ]
        for movers, says in cases:
            with self.subTest(movers):
                s = self.scenario(movers=movers)
                self.refused(["simulate", s], s, says)

    def test_sensor_noise_below_zero(self):
        s = self.scenario(sensor_noise="-0.1")
        self.refused(["simulate", s], s, "sensor_noise")

    def test_command_line_numbers(self):
        cases = [
            (["plan", "--map", OPEN_MAP, "--start", "1,1", "--goal", "5,5", "--smooth", "--smooth-spacing", "1e-300"],
             "sampled every 1e-300 m"),
            (["plan", "--map", OPEN_MAP, "--start", "1,1", "--goal", "5,5", "--radius", "nan"], "radius"),
            (["bench", "dynamic", "--count", "-1"], "count"),
        ]
        for args, says in cases:
            with self.subTest(args):
                self.refused(args, says)

    def test_too_many_threads(self):
        self.refused(["bench", "dynamic", "--count", "1", "--jobs", "100000"], "--jobs")

    # ---- answers that must be true ----

    def test_a_goal_walled_in_is_no_path_not_a_timeout(self):
        # A 5 x 5 box of wall round the goal, 2 m wide inside, on the known map.
        rows = ["." * 30 for _ in range(20)]
        for r in range(7, 18):
            for c in (19, 29):
                rows[r] = rows[r][:c] + "#" + rows[r][c + 1:]
        rows[7] = rows[7][:19] + "#" * 11
        rows[17] = rows[17][:19] + "#" * 11
        walled = self.file("walled.txt", "\n".join(rows) + "\n")
        s = self.scenario(map=walled, start="[1.0, 2.0, 0.0]", goal="[4.8, 2.4]", time_limit="200")
        with open(os.path.join(self.dir, "out.json"), "w") as out:
            got, err, peak, seconds = run_bounded(["simulate", s, "--json"], stdout=out)
        with open(os.path.join(self.dir, "out.json")) as f:
            text = f.read()
        self.assertEqual(got, 1, err + text)
        self.assertIn("no_path", text + err)
        self.assertLess(seconds, 30.0)

    def test_a_goal_nearer_a_wall_than_the_robot_is_wide(self):
        rows = ["." * 30 for _ in range(20)]
        rows[10] = "." * 15 + "#" + "." * 14  # a cell at (3.0-3.2, 1.8-2.0): the goal 0.05 m above it
        m = self.file("pillar.txt", "\n".join(rows) + "\n")
        s = self.scenario(map=m, start="[1.0, 1.0, 0.0]", goal="[3.1, 2.05]", dwa="{preset: improved, robot: {radius: 0.4}}")
        self.refused(["simulate", s], s, "the goal is closer to an obstacle than the robot's radius")

    # ---- outputs: a failed run leaves what was there ----

    def test_a_failed_run_keeps_every_old_output(self):
        bad = self.file("bad.yaml", "map: nowhere.txt\n")
        for flag, name in (("--trace", "t.json"), ("--html", "p.html"), ("--png", "p.png")):
            old = self.file(name, "the old " + name)
            with self.subTest(flag):
                self.refused(["simulate", bad, flag, old], bad, keep=old)

    def test_an_output_in_a_missing_directory(self):
        s = self.scenario()
        where = os.path.join(self.dir, "no", "such", "t.json")
        self.refused(["simulate", s, "--trace", where], where, code=3)

    def test_a_full_disk(self):
        s = self.scenario()
        self.refused(["simulate", s, "--trace", "/dev/full"], "/dev/full", code=3)
        with open("/dev/full", "w") as full:
            got, err, _, _ = run_bounded(["plan", "--map", OPEN_MAP, "--start", "1,1", "--goal", "5,5", "--json"],
                                         stdout=full)
        self.assertEqual(got, 3, err)
        self.assertIn("No space left on device", err)

    def test_a_run_stopped_by_a_signal_keeps_the_old_trace(self):
        # The paper's complex dynamic scenario (about 3 s of computing), stopped mid-way.
        s = os.path.join(EXPERIMENTS, "scenarios", "complex_dynamic.yaml")
        old = self.file("t.json", "the old trace")
        p = subprocess.Popen([GRIDNAV, "simulate", s, "--trace", old], stdout=subprocess.DEVNULL,
                             stderr=subprocess.PIPE, text=True)
        time.sleep(1.0)
        p.send_signal(signal.SIGTERM)
        _, err = p.communicate(timeout=TIMEOUT_S)
        if p.returncode == 0:
            self.skipTest("the episode ended before the signal")  # a machine far faster than ours
        self.assertEqual(p.returncode, 128 + signal.SIGTERM, err)
        with open(old) as f:
            self.assertEqual(f.read(), "the old trace")
        self.assertEqual(os.listdir(self.dir), ["t.json"])  # no temporary left

    # ---- a report interrupted, a second run into the same directory ----

    def test_paper_interrupted_or_doubled_leaves_the_last_report_whole(self):
        if not os.path.isdir(os.path.join(SHARED, "movingai")):
            self.skipTest("no shared Moving AI data beside the checkout")
        report = os.path.join(self.dir, "paper")
        self.file(os.path.join("paper", "report.md"), "the last report")

        def paper():
            return subprocess.Popen([GRIDNAV, "paper", "--no-suites", "--runs", "1", "--every", "2000",
                                     "--phases", "2", "--out", report, "--experiments", EXPERIMENTS, "--data",
                                     SHARED], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                    preexec_fn=limits)

        first = paper()
        staging = os.path.join(self.dir, f"paper.partial-{first.pid}")
        for _ in range(600):
            if os.path.exists(staging) or first.poll() is not None:
                break
            time.sleep(0.05)
        second = paper()  # into the same directory meanwhile: refused
        _, err = second.communicate(timeout=TIMEOUT_S)
        self.assertEqual(second.returncode, 3, err)
        self.assertIn("another run is writing into it", err)
        time.sleep(1.0)
        first.send_signal(signal.SIGTERM)
        _, err = first.communicate(timeout=TIMEOUT_S)
        self.assertEqual(first.returncode, 128 + signal.SIGTERM, err)
        self.assertIn("interrupted", err)
        for w in CRASH_WORDS:
            self.assertNotIn(w, err)
        with open(os.path.join(report, "report.md")) as f:
            self.assertEqual(f.read(), "the last report")
        self.assertEqual(os.listdir(report), ["report.md"])
        self.assertEqual(os.listdir(self.dir), ["paper"])  # no staging directory or lock left

    # ---- a BARN directory with bad fields or metadata ----

    @staticmethod
    def save_npy(path, fields):
        # A uint8 (n, h, w) array in NumPy's .npy format, written by hand: the interpreter that
        # runs this test may have no numpy.
        n, h, w = len(fields), len(fields[0]), len(fields[0][0])
        header = "{'descr': '|u1', 'fortran_order': False, 'shape': (%d, %d, %d), }" % (n, h, w)
        header += " " * (63 - (10 + len(header)) % 64) + "\n"
        with open(path, "wb") as f:
            f.write(b"\x93NUMPY\x01\x00" + len(header).to_bytes(2, "little") + header.encode("latin1"))
            f.write(bytes(v for field in fields for row in field for v in row))

    def barn_dir(self, fields, meta):
        d = tempfile.mkdtemp(dir=self.dir)
        self.save_npy(os.path.join(d, "all_300_grids.npy"), fields)
        with open(os.path.join(d, "metadata.json"), "w") as f:
            f.write(meta if isinstance(meta, str) else json.dumps(meta))
        return d

    @staticmethod
    def barn_world(**over):
        w = {"path_start_rc": [26, 0], "path_goal_rc": [18, 29], "path_len_m": 13.4}
        w.update(over)
        return w

    def test_good_barn_fields_run(self):
        d = self.barn_dir([[[0] * 30] * 30] * 2, [self.barn_world(), self.barn_world()])
        with tempfile.TemporaryFile(mode="w+") as out:
            code, err, peak, _ = run_bounded(["bench", "barn", "--data", d, "--jobs", "2", "--dwa", "improved"],
                                             stdout=out)
            out.seek(0)
            text = out.read()
        self.assertIn(code, (0, 1), err)
        self.assertIn("2 worlds", text + err)
        self.assertLess(peak, PEAK_BYTES)

    def test_bad_barn_fields_and_metadata_are_named(self):
        empty = [[[0] * 30] * 30] * 2
        w = self.barn_world
        cases = [
            ([[[0] * 2] * 2], [w()], "field 0 is 2 x 2; BARN's are 30 x 30"),
            (empty, [w()], "expected a list of 2 objects"),
            (empty, [w(), w(path_len_m="13.4")], "world 1: 'path_len_m' must be a number > 0"),
            (empty, [w(path_goal_rc=[18, 30]), w()], "world 0: 'path_goal_rc' must be [row, column], integers in 0..29"),
            (empty, "[{\"path_start_rc\": [26, 0],\n oops}]", "metadata.json:2: invalid JSON"),
            (empty, "[{\"path_len_m\": 12e739}]", "invalid JSON: [json.exception.out_of_range.406]"),  # fuzzer
        ]
        for fields, meta, message in cases:
            d = self.barn_dir(fields, meta)
            self.refused(["bench", "barn", "--data", d, "--jobs", "2", "--dwa", "improved"], message)


if __name__ == "__main__":
    unittest.main(verbosity=2)
