#!/usr/bin/python3
"""scripts/check_function_size.py: the checkout keeps every function within the limit, and a
fixture with one function too long (and one of the kept tables gone) is caught."""
import pathlib
import subprocess
import sys
import tempfile

checker, root = sys.argv[1], sys.argv[2]

ok = subprocess.run([sys.executable, checker, root], capture_output=True, text=True)
assert ok.returncode == 0, "a function is too long:\n" + ok.stderr

with tempfile.TemporaryDirectory() as d:
    fixture = pathlib.Path(d)
    (fixture / "src" / "sim").mkdir(parents=True)
    body = "".join(f"  x += {i};\n" for i in range(81))
    short = "".join(f"  x += {i};\n" for i in range(79))
    (fixture / "src" / "sim" / "long.cpp").write_text(
        "namespace gridnav::sim {\n\n"
        f"int too_long(int x,\n             int y) {{\n{body}  return x + y;\n}}\n\n"
        f"int just_right(int x) {{\n{short[:-1]}\n  return x;\n}}\n\n"
        "}  // namespace gridnav::sim\n")
    (fixture / "apps").mkdir()
    bad = subprocess.run([sys.executable, checker, str(fixture)], capture_output=True, text=True)
    assert bad.returncode == 1, bad
    for expected in ("src/sim/long.cpp:3: too_long is 82 lines (at most 80)",
                     "src/control/dwa_params.cpp:dwa_param_table: kept as long on purpose but no longer is"):
        assert expected in bad.stderr, f"missing {expected!r} in:\n{bad.stderr}"
    assert "just_right" not in bad.stderr, bad.stderr
print("function size: the checkout passes, the fixture's long function is caught")
