#!/usr/bin/env bash
# Measurements of sharded hedgehog builds (docs/BENCHMARKS.md, "Finer meshes, shards, Slurm").
#   scripts/bench_shards.sh slurm OUT_DIR DQ:N ...   # on a running Slurm (SLURM_CONF): per spec, a
#                                                    # 1-CPU-per-shard build through hedgehog-slurm.sh,
#                                                    # each shard under /usr/bin/time -v
#   scripts/bench_shards.sh sum DIR ...              # CPU (user+sys) summed over a run's shards,
#                                                    # peak RSS of the largest shard
#   scripts/bench_shards.sh coverage FILE.tkb ...    # filled cells, mean vmax
# On the private test cluster:
#   THROWKIT_SLURM_TEST=1 THROWKIT_SLURM_THEN="scripts/bench_shards.sh slurm /tmp/bench 0.15:4" \
#     tests/slurm_hedgehog.sh build/bin share
# Env: BIN [build/bin], MEM_PER_CPU [400M], SHARD_TIMEOUT [1800 s per run], PRESET [the
# recipe's, share/grids/hedgehog-fixed.grid; a file holding only "--kind fixed" gives
# hedgehog-build's own default grid].
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BIN=${BIN:-$root/build/bin}

case ${1:-} in
  slurm)
    out=$2; shift 2
    mkdir -p "$out"
    for spec in "$@"; do
      dq=${spec%%:*} n=${spec##*:}
      d=$out/s$dq-n$n
      rm -rf "$d"
      t0=$(date +%s.%N)
      sub=$(N=$n DQ=$dq CPUS=1 MEM_PER_CPU=${MEM_PER_CPU:-400M} TIME=00:30:00 BIN=$BIN SHARDDIR=$d/shards \
            OUT=$d/hh.tkb LOGDIR=$d/logs WRAP="/usr/bin/time -v" EXTRA="--max-memory 3G" \
            bash "$root/scripts/hedgehog-slurm.sh")
      mid=$(sed -nE 's/.*merge=([0-9]+).*/\1/p' <<<"$sub")
      end=$(($(date +%s) + ${SHARD_TIMEOUT:-1800}))
      while scontrol show job "$mid" 2>/dev/null | grep -qE 'JobState=(PENDING|RUNNING|CONFIGURING|COMPLETING)'; do
        [ "$(date +%s)" -lt "$end" ] || { echo "timeout waiting for merge job $mid" >&2; exit 1; }
        sleep 1
      done
      state=$(scontrol show job "$mid" | grep -oE 'JobState=[A-Z_]+')
      t1=$(date +%s.%N)
      printf 'dq %s, %s shards: %s, submit -> merged %.1f s wall\n' "$dq" "$n" "$state" "$(echo "$t1 - $t0" | bc)" |
        tee "$d/wall.txt"
    done
    ;;
  sum)
    shift
    for d in "$@"; do
      awk -v d="$d" '
        /User time/ {u += $4} /System time/ {s += $4}
        /Maximum resident/ {if ($6 > rm) rm = $6}
        /Elapsed \(wall/ {split($NF, t, ":"); w = t[1] * 60 + t[2]; if (w > wm) wm = w}
        /Command being timed/ {n++}
        END {printf "%s: %d shards, CPU user+sys %.2f s, slowest shard %.1f s wall, peak RSS per shard %.1f MiB\n",
                    d, n, u + s, wm, rm / 1024}' "$d"/logs/*-of-*.out
    done
    ;;
  coverage)
    shift
    for f in "$@"; do
      "$BIN/tk-dump" "$f" vmax --wide | awk -F, -v f="$f" '
        NR > 1 { for (i = 1; i <= NF; i++) { n++; s += $i; if ($i > 0) { c++; sc += $i } if ($i > m) m = $i } }
        END { printf "%s: %d of %d cells filled (%.2f %%), mean vmax %.4f m/s over all, %.4f over filled, max %.4f\n",
                     f, c, n, 100 * c / n, s / n, sc / c, m }'
    done
    ;;
  *) echo "usage: bench_shards.sh slurm OUT DQ:N... | sum DIR... | coverage FILE..." >&2; exit 2 ;;
esac
