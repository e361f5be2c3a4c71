#!/bin/bash
# A large hedgehog as a SLURM job array: task K of N builds shard K/N, a dependent job merges.
# Submit from the throwkit checkout (the job array starts in the submit directory):
#   N=16 DQ=0.15 scripts/hedgehog-slurm.sbatch          # submits the array and the merge
# or by hand:
#   jid=$(sbatch --parsable --array=1-16 --export=ALL,N=16 scripts/hedgehog-slurm.sbatch)
#   sbatch --dependency=afterok:$jid --export=ALL,N=16,MERGE=1 scripts/hedgehog-slurm.sbatch
# Variables (environment): N shards [16], DQ mesh step [0.15], PRESET grid preset
# [share/grids/hedgehog-fixed.grid], EXTRA more hedgehog-build options [none], OUT merged file
# [data/hedgehog-fixed-dq$DQ.tkb], SHARDDIR [data/shards], BIN [build/bin].
# The #SBATCH --array line below is a default for a plain `sbatch`; keep it equal to 1-$N.
#SBATCH --job-name=hedgehog
#SBATCH --array=1-16
#SBATCH --cpus-per-task=4
#SBATCH --mem-per-cpu=1G
#SBATCH --time=00:30:00
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail

N=${N:-16}
DQ=${DQ:-0.15}
PRESET=${PRESET:-share/grids/hedgehog-fixed.grid}
EXTRA=${EXTRA:-}
BIN=${BIN:-build/bin}
SHARDDIR=${SHARDDIR:-data/shards}
OUT=${OUT:-data/hedgehog-fixed-dq$DQ.tkb}
name=$(basename "$OUT" .tkb)
shard() { echo "$SHARDDIR/$name.$1-of-$N.tkb"; }

# Not inside SLURM: submit the array and the merge that waits for all of it (afterok).
if [ -z "${SLURM_JOB_ID:-}" ]; then
  mkdir -p "$SHARDDIR" "$(dirname "$OUT")"
  jid=$(sbatch --parsable --array=1-"$N" --export=ALL,N="$N",DQ="$DQ" "$0")
  jid=${jid%%;*}
  # --array=0: a one-task array, overriding the #SBATCH --array line for the merge job.
  mid=$(sbatch --parsable --job-name=hedgehog-merge --array=0 --cpus-per-task=1 \
        --dependency=afterok:"$jid" --export=ALL,N="$N",DQ="$DQ",MERGE=1 "$0")
  echo "submitted shards: job $jid (array 1-$N), merge: job ${mid%%;*} (after all succeed) -> $OUT"
  exit 0
fi

# Merge job: every shard must be there (hedgehog-build --merge also refuses missing or repeated ones).
if [ -n "${MERGE:-}" ]; then
  files=()
  for k in $(seq 1 "$N"); do files+=("$(shard "$k")"); done
  exec "$BIN/hedgehog-build" --quiet --merge "${files[@]}" -o "$OUT"
fi

# Array task K: shard K/N with the task's CPUs. The preset's options come first, so DQ and EXTRA win.
K=${SLURM_ARRAY_TASK_ID:?not an array task}
mapfile -t preset < <(grep -v '^[[:space:]]*#' "$PRESET" | tr -s ' \t' '\n' | grep -v '^$')
# shellcheck disable=SC2086  # EXTRA is a list of options
exec "$BIN/hedgehog-build" --quiet "${preset[@]}" --dq "$DQ" $EXTRA \
  --shard "$K/$N" --threads "${SLURM_CPUS_PER_TASK:-1}" -o "$(shard "$K")"
