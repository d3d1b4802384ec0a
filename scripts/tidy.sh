#!/usr/bin/env bash
# Runs clang-tidy (.clang-tidy) on every C++ source of the library, the tool, the module and the
# tests; fails on any diagnostic. Usage: scripts/tidy.sh
set -euo pipefail
cd "$(dirname "$0")/.."
# Its own configuration (no build needed): without the precompiled headers, which are GCC's.
build=build/tidy
cmake --preset release -B "$build" -DCMAKE_DISABLE_PRECOMPILE_HEADERS=ON > /dev/null
out=$(mktemp)
trap 'rm -f "$out"' EXIT
git ls-files 'src/*.cpp' 'apps/*.cpp' 'python/src/*.cpp' 'tests/*.cpp' | grep -v '^tests/consumer/' |
  xargs -P "$(nproc)" -n 4 clang-tidy -p "$build" --quiet > "$out" 2>&1 || true
if grep -qE "(warning|error):" "$out"; then
  grep -E "(warning|error):" "$out" | sort -u
  exit 1
fi
echo "clang-tidy: no diagnostic"
