#!/usr/bin/env bash
# The main job (for now, until the navigator and the paper's report exist): every planner on
# every Moving AI scenario of ../shared/data/movingai, compared with the optimal lengths.
# Writes out/movingai.txt (tables) and out/movingai.jsonl (one object per planner per file).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
cmake --preset release > /dev/null
cmake --build --preset release -j "$(nproc)"
mkdir -p out
data=../shared/data/movingai
build/release/gridnav bench scen "$data" --jsonl out/movingai.jsonl | tee out/movingai.txt
echo "written: out/movingai.txt, out/movingai.jsonl"
