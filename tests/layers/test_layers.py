#!/usr/bin/python3
"""scripts/check_layers.py: the checkout follows the rule, and a library that includes or links
one it may not is caught (a fixture with one of each, made on purpose)."""
import pathlib
import subprocess
import sys
import tempfile

checker, root = sys.argv[1], sys.argv[2]

ok = subprocess.run([sys.executable, checker, root], capture_output=True, text=True)
assert ok.returncode == 0, "the checkout breaks the layering rule:\n" + ok.stderr

with tempfile.TemporaryDirectory() as d:
    fixture = pathlib.Path(d)
    (fixture / "src" / "io").mkdir(parents=True)
    (fixture / "src" / "io" / "bad.cpp").write_text('#include "gridnav/core/grid.hpp"\n'
                                                    '#include "gridnav/sim/world.hpp"\n')
    (fixture / "include" / "gridnav" / "plan").mkdir(parents=True)
    (fixture / "include" / "gridnav" / "plan" / "up.hpp").write_text("#include <gridnav/report/trace.hpp>\n")
    (fixture / "CMakeLists.txt").write_text("add_library(gridnav_io src/io/bad.cpp)\n"
                                            "target_link_libraries(gridnav_io PUBLIC gridnav_core\n"
                                            "                      gridnav_control)\n"
                                            "target_link_libraries(gridnav_report PRIVATE PkgConfig::CAIRO)\n")
    bad = subprocess.run([sys.executable, checker, str(fixture)], capture_output=True, text=True)
    assert bad.returncode == 1, bad
    for expected in ("src/io/bad.cpp:2: io includes sim", "include/gridnav/plan/up.hpp:1: plan includes report",
                     "CMakeLists.txt:2: gridnav_io links gridnav_control",
                     "CMakeLists.txt:4: gridnav_report links CAIRO", "4 layering violation(s)"):
        assert expected in bad.stderr, f"missing {expected!r} in:\n{bad.stderr}"
print("layers: the checkout passes, the fixture's 4 violations are caught")
