#!/usr/bin/env bash
# A longer fuzzing campaign than the test command's 15 s a target, resumable: every target runs
# SECONDS_EACH (default 3600) from the corpus kept in fuzz/corpus/NAME.tar.gz (plus the real
# files run_fuzzers.sh seeds with), the grown corpus is minimized (libFuzzer -merge=1) and kept
# there again, and one line a target is appended to fuzz/CAMPAIGNS.md: date, seconds,
# executions, coverage (libFuzzer's cov and ft), corpus files, findings. A finding stops
# nothing: its input is kept in fuzz/findings/ and the script exits 1 at the end.
# Named targets only (the rest of fuzz/targets.txt is left for another day): the hour a target of
# all 13 is 13 hours of one core, so a campaign can be spread over days, a few targets at a time.
# usage: scripts/fuzz_campaign.sh [SECONDS_EACH [NAME...]]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-3600}
case "$seconds" in '' | *[!0-9]*) echo "fuzz_campaign.sh: SECONDS_EACH must be a whole number" >&2; exit 2 ;; esac
shift $(($# > 0 ? 1 : 0))
export GRIDNAV_FUZZ_ONLY="$*"
cd "$here"
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz -j "$(nproc)" > /dev/null
cmake --preset release > /dev/null
cmake --build --preset release -j "$(nproc)" --target gridnav > /dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
# An hour on a shared machine meets stalls of more than the test command's 10 s.
GRIDNAV_FUZZ_TIMEOUT=${GRIDNAV_FUZZ_TIMEOUT:-30} GRIDNAV_FUZZ_WORK="$work/grow" scripts/run_fuzzers.sh build/fuzz "$seconds" build/release/gridnav \
  > "$work/run.txt" 2>&1 || status=1
cat "$work/run.txt"
mkdir -p fuzz/corpus fuzz/findings
[ -f fuzz/CAMPAIGNS.md ] || printf '%s\n\n%s\n%s\n' "# Fuzzing campaigns (scripts/fuzz_campaign.sh)" \
  "| date | target | seconds | executions | cov | ft | corpus files | findings |" \
  "|---|---|---|---|---|---|---|---|" > fuzz/CAMPAIGNS.md
for log in "$work"/grow/*.log; do
  name=$(basename "$log" .log)
  bin="build/fuzz/fuzz/fuzz_$name"
  [ -x "$bin" ] || continue
  # Minimize: the inputs that keep the coverage, into a fresh directory.
  rm -rf "$work/min"
  mkdir -p "$work/min"
  "$bin" -merge=1 -max_len=65536 -timeout=10 -rss_limit_mb=2048 "$work/min" "$work/grow/$name" > "$work/merge.log" 2>&1
  tar -czf "fuzz/corpus/$name.tar.gz.new" -C "$work/min" . && mv "fuzz/corpus/$name.tar.gz.new" "fuzz/corpus/$name.tar.gz"
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1 || true)
  # The seconds it ran: all of them, or (stopped by a finding) its executions at its rate.
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1 || true)
  ran=$seconds
  # (find fails on a directory that was never made, NAME-unrepeated/ most runs: no finding then)
  stopped=$({ find "$work/grow/$name-artifacts" "$work/grow/$name-unrepeated" -type f 2> /dev/null || true; } | wc -l)
  [ "$stopped" -gt 0 ] && [ "${rate:-0}" -gt 0 ] && ran=$((execs / rate))
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || true)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || true)
  files=$(find "$work/min" -type f | wc -l)
  findings=$({ find "$work/grow/$name-artifacts" -type f 2> /dev/null || true; } | wc -l)
  [ "$findings" -eq 0 ] || cp "$work/grow/$name-artifacts"/* fuzz/findings/
  echo "| $(date -u +%F) | $name | $ran | ${execs:-?} | ${cov:-?} | ${ft:-?} | $files | $findings |" >> fuzz/CAMPAIGNS.md
done
tail -n +4 fuzz/CAMPAIGNS.md | tail -20
exit $status
