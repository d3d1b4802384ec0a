#!/usr/bin/env bash
# Builds gridnav and runs every test, closing with ctest's summary:
#  1. the C++ layout check (clang-format);
#  2. the release build: unit, property and data-suite tests, the command line (the paper's job
#     shortened), the replay page in headless Chromium, the Python module and its example, the
#     CMake package with a consumer project, and the parser fuzzers (bounded time);
#  3. the sanitize build: the library and every unit test under ASan + UBSan.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/check_format.sh
jobs=$(nproc)
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz -j "$jobs"
(cd tests/replay && npm ci --no-audit --no-fund --loglevel=error)
cmake --preset release -DGRIDNAV_FUZZ_DIR="$PWD/build/fuzz" -DGRIDNAV_REPLAY_TEST=ON > /dev/null
cmake --build --preset release -j "$jobs"
release=0
ctest --preset release -j "$jobs" --timeout 900 || release=$?
cmake --preset sanitize > /dev/null
cmake --build --preset sanitize -j "$jobs"
echo "== the unit tests again under AddressSanitizer + UBSan (build/sanitize) =="
ctest --preset sanitize -j "$jobs" --timeout 600
[ "$release" -eq 0 ] || echo "the release tests FAILED (ctest exit $release): see their summary above"
exit "$release"
