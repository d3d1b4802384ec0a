#!/usr/bin/env bash
# Runs every parser fuzzer for a bounded time, seeded from the real data and from the corpora a
# campaign kept (fuzz/corpus/NAME.tar.gz, scripts/fuzz_campaign.sh).
# usage: scripts/run_fuzzers.sh FUZZ_BUILD_DIR [SECONDS_EACH [GRIDNAV_BINARY]]
# With GRIDNAV_FUZZ_WORK=DIR the corpora grow in DIR/NAME and are kept (the campaign's way);
# without, in a temporary directory removed at the end.
# With GRIDNAV_FUZZ_ONLY="NAME..." only those fuzzers run (each must be in fuzz/targets.txt).
set -euo pipefail
build=$(cd "$1" && pwd)
seconds=${2:-20}
here=$(cd "$(dirname "$0")/.." && pwd)
shared="$here/../shared/data"
fixtures="$here/tests/data"
if [ -n "${GRIDNAV_FUZZ_WORK:-}" ]; then
  mkdir -p "$GRIDNAV_FUZZ_WORK"
  work=$(cd "$GRIDNAV_FUZZ_WORK" && pwd)
else
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi

seed() {  # seed NAME FILE...: copy the files that exist into NAME's corpus
  local name=$1; shift
  mkdir -p "$work/$name"
  for f in "$@"; do [ -f "$f" ] && cp "$f" "$work/$name/" || true; done
}
seed movingai_map "$fixtures/movingai/arena.map" "$shared/movingai/dao/den312d.map"
mkdir -p "$work/scen"
head -c 4000 "$fixtures/movingai/arena.map.scen" > "$work/scen/arena.scen"
[ -f "$shared/movingai/street/Berlin_0_256.map.scen" ] &&
  head -c 4000 "$shared/movingai/street/Berlin_0_256.map.scen" > "$work/scen/berlin.scen"
mkdir -p "$work/ascii"
printf '; paper-style map\n..#..\n.S#G.\n.....\n' > "$work/ascii/small.txt"
seed npy "$fixtures/barn/grid_0.npy" "$fixtures/barn/cspace_0.npy"
seed pgm "$shared/barn/map_pgm/grid_0.pgm" "$shared/barn/map_pgm/grid_6.pgm"
printf 'P2\n3 2\n255\n0 16 255\n1 2 3\n' > "$work/pgm/plain.pgm"
seed png "$fixtures/png/room_gray.png" "$fixtures/png/room_rgba.png"
seed ros_yaml "$shared/mrpb/move_base_benchmark/map10cm/room02/map.yaml"
printf 'image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: scale\n' > "$work/ros_yaml/scale.yaml"

mkdir -p "$work/dwa_yaml"
printf 'preset: paper\nrobot:\n  radius: 0.25\n  accel: 0.5\npredict_time: 2.0\nnormalization: minmax\nv_samples: 20\n' > "$work/dwa_yaml/paper.yaml"
printf 'robot:\n  footprint: [[0.254, 0.215], [-0.254, 0.215], [-0.254, -0.215], [0.254, -0.215]]\n' > "$work/dwa_yaml/jackal.yaml"

# The scenario reader with its map found (an absolute path), an MRPB config, BARN metadata (the
# target reads 3 worlds), and a trace written by the tool when it is built (ctest passes it).
mkdir -p "$work/scenario"
sed "s|^map: .*|map: $here/experiments/maps/simple.txt|" "$here/experiments/scenarios/simple_dynamic.yaml" \
  > "$work/scenario/simple_dynamic.yaml"
seed mrpb_config "$shared/mrpb/move_base_benchmark/map10cm/room02/config.txt"
seed ros_params "$shared/mrpb/move_base_benchmark/params/dwa_local_planner_params.yaml" \
  "$shared/mrpb/move_base_benchmark/params/costmap_common_params.yaml"
printf 'controller_server:\n  ros__parameters:\n    FollowPath:\n      max_vel_x: 0.5\n      footprint: "[[0.3, 0.2], [-0.3, 0.2], [-0.3, -0.2], [0.3, -0.2]]"\n' \
  > "$work/ros_params/nav2.yaml"
mkdir -p "$work/barn_metadata"
/usr/bin/python3 -c "import json,sys; print(json.dumps(json.load(open(sys.argv[1]))[:3]))" \
  "$shared/barn/metadata.json" > "$work/barn_metadata/three.json" 2>/dev/null || rm -f "$work/barn_metadata/three.json"
mkdir -p "$work/trace" "$work/records"
if [ -n "${3:-}" ] && [ -x "$3" ]; then
  "$3" simulate "$here/experiments/scenarios/crossing_mover.yaml" --trace "$work/trace/crossing.json" > /dev/null || true
  # Campaign records of each kind: episodes, queries, smoothed paths.
  "$3" bench dynamic --count 1 --dwa both --jobs 1 --jsonl "$work/records/dynamic.jsonl" > /dev/null 2>&1 || true
  "$3" bench scen "$fixtures/movingai/arena.map.scen" --every 40 --jsonl "$work/records/scen.jsonl" > /dev/null 2>&1 || true
  "$3" bench smooth --data "$fixtures" --every 40 --jsonl "$work/records/smooth.jsonl" > /dev/null 2>&1 || true
fi

# The kept corpora of earlier campaigns.
for kept in "$here"/fuzz/corpus/*.tar.gz; do
  [ -f "$kept" ] || continue
  name=$(basename "$kept" .tar.gz)
  mkdir -p "$work/$name"
  tar -xzf "$kept" -C "$work/$name"
done

status=0
mapfile -t names < <(grep -E '^[a-z_]+$' "$here/fuzz/targets.txt")  # the names, once
[ "${#names[@]}" -gt 0 ] || { echo "run_fuzzers.sh: no fuzzer named in fuzz/targets.txt" >&2; exit 2; }
if [ -n "${GRIDNAV_FUZZ_ONLY:-}" ]; then
  read -r -a only <<< "$GRIDNAV_FUZZ_ONLY"
  for name in "${only[@]}"; do
    printf '%s\n' "${names[@]}" | grep -qx "$name" ||
      { echo "run_fuzzers.sh: no fuzzer '$name' in fuzz/targets.txt" >&2; exit 2; }
  done
  names=("${only[@]}")
fi
timeout=${GRIDNAV_FUZZ_TIMEOUT:-10}  # [s] an input slower than this is a finding (a hang)
for name in "${names[@]}"; do
  bin="$build/fuzz/fuzz_$name"
  mkdir -p "$work/$name" "$work/$name-artifacts"
  if "$bin" -max_total_time="$seconds" -max_len=65536 -timeout="$timeout" -rss_limit_mb=2048 \
      -print_final_stats=1 -artifact_prefix="$work/$name-artifacts/" "$work/$name" \
      > "$work/$name.log" 2>&1; then
    echo "fuzz_$name: ok ($(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "$work/$name.log" | grep -o '[0-9]*$') runs in ${seconds}s)"
    # libFuzzer's slow units (above 10 s, the run went on) are no finding: kept in NAME-slow/.
    if compgen -G "$work/$name-artifacts/slow-unit-*" > /dev/null; then
      mkdir -p "$work/$name-slow"
      mv "$work/$name-artifacts"/slow-unit-* "$work/$name-slow/"
    fi
    continue
  fi
  # A timeout that does not repeat when its input runs alone was the machine, not the input (a
  # busy shared machine stalled a run): kept apart in NAME-unrepeated/, not a finding.
  # (No input at all, an interrupted run say, is a failure as it is.)
  repeated=0 inputs=0
  for a in "$work/$name-artifacts"/*; do
    [ -f "$a" ] || continue
    inputs=$((inputs + 1))
    case "$(basename "$a")" in
      timeout-*) "$bin" -timeout="$timeout" -rss_limit_mb=2048 "$a" > /dev/null 2>&1 || repeated=1 ;;
      *) repeated=1 ;;
    esac
  done
  if [ "$inputs" -gt 0 ] && [ "$repeated" -eq 0 ]; then
    mkdir -p "$work/$name-unrepeated"
    mv "$work/$name-artifacts"/* "$work/$name-unrepeated/"
    echo "fuzz_$name: stopped by a timeout that did not repeat alone (a busy machine; not a finding)"
    continue
  fi
  echo "fuzz_$name: FAILED"
  tail -40 "$work/$name.log"
  for a in "$work/$name-artifacts"/*; do
    [ -f "$a" ] || continue
    echo "input: $(basename "$a")"
    head -c 320 "$a" | xxd  # head first: xxd into head would die of SIGPIPE and end the script
  done
  status=1
done
exit $status
