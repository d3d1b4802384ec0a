#!/usr/bin/env bash
# Builds gridnav and runs every test: unit, property, data-suite, command-line, and the parser
# fuzzers (bounded time), closing with ctest's summary.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
jobs=$(nproc)
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz -j "$jobs"
cmake --preset release -DGRIDNAV_FUZZ_DIR="$PWD/build/fuzz" > /dev/null
cmake --build --preset release -j "$jobs"
ctest --preset release -j "$jobs"
