#!/usr/bin/env bash
# An example Slurm job array: one campaign of `gridnav bench dynamic` in SHARDS shards, one array
# task a shard, each writing its records beside the others; merge them when all are done:
#
#   mkdir -p campaign                                    # Slurm opens its --output there first
#   sbatch --array=1-16 scripts/slurm_campaign.sh        # SHARDS defaults to the array's size
#   gridnav bench merge campaign/shard-{1..16}.jsonl     # the whole campaign's summaries
#
# A task that was cut off (time limit, preemption) is run again with the same command: --resume
# leaves out the episodes its file has. Change the suite line for another campaign (bench phases,
# bench barn, bench mrpb take the same --shard, --jsonl and --resume). COUNT (worlds a level, 1000)
# and SEED (7) set the campaign; GRIDNAV the binary (default: gridnav on PATH).
#SBATCH --job-name=gridnav-campaign
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
#SBATCH --output=campaign/slurm-%A_%a.out
set -euo pipefail
: "${SLURM_ARRAY_TASK_ID:?run it as a job array: sbatch --array=1-N $0}"
shards=${SHARDS:-${SLURM_ARRAY_TASK_COUNT:?set SHARDS}}
gridnav=${GRIDNAV:-gridnav}
mkdir -p campaign
exec "$gridnav" bench dynamic --count "${COUNT:-1000}" --seed "${SEED:-7}" --dwa both --jobs "${SLURM_CPUS_PER_TASK:-0}" \
  --shard "$SLURM_ARRAY_TASK_ID/$shards" --jsonl "campaign/shard-$SLURM_ARRAY_TASK_ID.jsonl" --resume
