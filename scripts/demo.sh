#!/usr/bin/env bash
# The main job end to end on the shipped defaults (run by `make demo`).
set -euo pipefail
BIN=${BIN:-build/bin}
OUT=${OUT:-demo-out}
mkdir -p "$OUT"

echo "== brt-gen: backward reachable tube of landing states (gravity only)"
"$BIN/brt-gen" -o "$OUT/brt.tkb"
"$BIN/tk-info" "$OUT/brt.tkb"
echo "== first BRT states"
"$BIN/tk-dump" "$OUT/brt.tkb" states --csv | head -n 5
