#!/bin/sh
# `pip install .` as a Python user runs it: copies the checkout's files (no build tree), makes a
# fresh venv (with Debian's numpy through --system-site-packages), builds the wheel offline
# (--no-build-isolation: Debian's setuptools and wheel, not PyPI's) and installs it, then
# imports it from another directory and type-checks a user's script against its installed stubs.
# Usage: run.sh SOURCE_DIR WORK_DIR
set -eu
src=$1
work=$2
rm -rf "$work"
mkdir -p "$work/src" "$work/elsewhere"
(cd "$src" && git ls-files -co --exclude-standard -z | xargs -0 tar cf -) | (cd "$work/src" && tar xf -)
/usr/bin/python3 -m venv --system-site-packages "$work/venv"
py="$work/venv/bin/python"
export GRIDNAV_JOBS="${GRIDNAV_JOBS:-2}"
# `pip install .` builds a wheel (PEP 517) and installs it: the same two steps here, made once.
"$py" -m pip wheel --no-build-isolation --no-index --no-deps -w "$work/wheel" "$work/src" > "$work/wheel.log" 2>&1 ||
  { tail -40 "$work/wheel.log"; exit 1; }
version=$(sed -n 's/^project(gridnav VERSION \([0-9.]*\).*/\1/p' "$src/CMakeLists.txt")
ls "$work/wheel/gridnav-$version-"*.whl
"$py" -m zipfile -l "$work/wheel/gridnav-$version-"*.whl | grep -q "gridnav/_gridnav.pyi"
"$py" -m pip install --no-index "$work/wheel/gridnav-$version-"*.whl > "$work/pip.log" 2>&1 ||
  { tail -40 "$work/pip.log"; exit 1; }
cd "$work/elsewhere"
"$py" - "$work/venv" "$version" <<'PY'
import os, sys
import numpy as np
import gridnav
venv, version = sys.argv[1], sys.argv[2]
assert gridnav.__file__.startswith(venv), gridnav.__file__
assert gridnav.__version__ == version, (gridnav.__version__, version)
here = os.path.dirname(gridnav.__file__)
assert os.path.isfile(os.path.join(here, "py.typed")) and os.path.isfile(os.path.join(here, "_gridnav.pyi"))
r = gridnav.Planner("jps-improved", gridnav.Grid.from_numpy(np.zeros((20, 30), dtype=bool))).plan((0, 0), (29, 19))
assert r.ok
print(f"installed gridnav {gridnav.__version__} from {here}: plan {r.status}, {r.length:.2f} cells")
PY
cat > user.py <<'PY'
import gridnav

planner = gridnav.Planner("astar", gridnav.Grid(10, 10))
length: float = planner.plan((0, 0), (9, 9)).length
PY
MYPY_CACHE_DIR="$work/mypy-cache" /usr/bin/python3 -m mypy --strict --python-executable "$py" user.py
