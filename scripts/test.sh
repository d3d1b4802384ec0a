#!/usr/bin/env bash
# Builds gridnav and runs every test: unit, property, data-suite, command-line, the replay page
# in headless Chromium, and the parser fuzzers (bounded time), closing with ctest's summary.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
jobs=$(nproc)
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz -j "$jobs"
(cd tests/replay && npm ci --no-audit --no-fund --loglevel=error)
cmake --preset release -DGRIDNAV_FUZZ_DIR="$PWD/build/fuzz" -DGRIDNAV_REPLAY_TEST=ON > /dev/null
cmake --build --preset release -j "$jobs"
ctest --preset release -j "$jobs"
