#!/usr/bin/env bash
# The main job: the paper's experiments end to end (`gridnav paper`): Table 2 on the paper's
# maps and on the Moving AI sets, Figures 5-10, the dynamic runs, the BARN, MRPB and dynamic
# suites -> out/paper/report.md with its CSV tables, PNG/SVG pictures and replay pages.
# Extra arguments go to `gridnav paper` (e.g. --runs 3, --no-suites).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
cmake --preset release > /dev/null
cmake --build --preset release -j "$(nproc)"
build/release/gridnav paper --out out/paper --data ../shared/data --ablation "$@"
