#!/usr/bin/env bash
# Benchmarks hedgehog-build on the report's fixed-base grid (docs/BENCHMARKS.md, "hedgehog-build").
# Prints one markdown table row per run: wall and user CPU time, peak RSS, LP solves, file size.
#   scripts/bench_hedgehog.sh [BIN_DIR [OUT_DIR]]
set -euo pipefail
BIN=${1:-build/bin}
OUT=${2:-$(mktemp -d)}
mkdir -p "$OUT"
REP="--bin tolerance --tol 0.01 --sv-min 0.1 --no-cartesian-limit"

run() {  # run NAME THREADS OPTIONS...
  local name=$1 threads=$2
  shift 2
  local file="$OUT/${name//[^A-Za-z0-9.]/_}.t$threads.tkb"
  local stats
  stats=$( { /usr/bin/time -f '%e %U %M' "$BIN/hedgehog-build" --quiet --threads "$threads" "$@" -o "$file"; } 2>&1 )
  read -r wall user rss <<<"$(tail -n 1 <<<"$stats")"
  local solves used size
  solves=$("$BIN/tk-info" "$file" | sed -n 's/^meta lp_solves=//p')
  used=$("$BIN/tk-info" "$file" | sed -n 's/^meta used=//p')
  size=$(stat -c %s "$file")
  awk -v n="$name" -v t="$threads" -v w="$wall" -v u="$user" -v c="${used:-?}" -v s="${solves:-—}" \
      -v r="$rss" -v f="$size" 'BEGIN { printf "| %s | %s | %s | %s | %s | %s | %.0f MB | %.1f MB |\n",
                                          n, t, w, u, c, s, r / 1024, f / 1048576 }'
}

echo "| run | threads | wall [s] | user CPU [s] | configs used | LP solves | peak RSS | file |"
echo "|-----|--------:|---------:|-------------:|-------------:|----------:|---------:|-----:|"
for t in 1 2; do run "tolerance pinv" $t $REP --lp pinv; done
for t in 1 2; do run "tolerance full" $t $REP --lp full; done
for t in 1 2; do run "tolerance full, --sv-jacobian linear" $t $REP --lp full --sv-jacobian linear; done
for t in 1 2; do run "nearest full" $t --bin nearest --sv-min 0.1 --no-cartesian-limit --lp full; done
run "dq 0.15 tolerance full" 2 $REP --lp full --dq 0.15
echo "files in $OUT" >&2
