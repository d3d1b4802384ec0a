#!/bin/sh
# Installs the build tree into a fresh prefix, then configures, builds and runs the consumer
# project against it with find_package(gridnav CONFIG). Usage: run.sh BUILD_DIR WORK_DIR
set -eu
build=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
cmake --install "$build" --prefix "$work/prefix" > "$work.install.log" 2>&1 || { cat "$work.install.log"; exit 1; }
test -x "$work/prefix/bin/gridnav"
"$work/prefix/bin/gridnav" --version
cmake -S "$here" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$work/build"
"$work/build/consumer"
# The installed Python module imports from the prefix alone.
PYTHONPATH="$work/prefix/lib/python3/dist-packages" /usr/bin/python3 -c \
  "import gridnav; g = gridnav.Grid(5, 5); print('installed python module:', gridnav.__file__, g)"
