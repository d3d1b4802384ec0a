#!/usr/bin/env bash
# Runs clang-tidy (.clang-tidy) on every C++ source of the library, the tool, the module and the
# tests, with a build's compile_commands.json; fails on any diagnostic. Usage: scripts/tidy.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/release}
[ -f "$build/compile_commands.json" ] || { echo "no $build/compile_commands.json: configure first"; exit 2; }
out=$(mktemp)
trap 'rm -f "$out"' EXIT
git ls-files 'src/*.cpp' 'apps/*.cpp' 'python/src/*.cpp' 'tests/*.cpp' | grep -v '^tests/consumer/' |
  xargs -P "$(nproc)" -n 4 clang-tidy -p "$build" --quiet > "$out" 2>&1 || true
if grep -qE "(warning|error):" "$out"; then
  grep -E "(warning|error):" "$out" | sort -u
  exit 1
fi
echo "clang-tidy: no diagnostic"
