#!/usr/bin/env bash
# Benchmarks hedgehog-query on the 4,851 targets x, y in linspace(-2, 2, 21), z in linspace(-2, 1, 11)
# (docs/BENCHMARKS.md, "hedgehog-query"): coverage with every throw verified, the raw grid
# answers' landing error, expanded vs direct, gravity vs drag, time per target, each matcher's
# match step alone, and a one-target process against `tk-info --version`.
#   scripts/bench_query.sh [BIN_DIR [OUT_DIR]]     (OUT_DIR keeps the data and per-run CSVs)
set -euo pipefail
BIN=${1:-build/bin}
OUT=${2:-$(mktemp -d)}
mkdir -p "$OUT"
PY=/usr/bin/python3

[ -s "$OUT/targets.txt" ] || awk 'BEGIN { for (i = 0; i < 21; i++) for (j = 0; j < 21; j++) for (k = 0; k < 11; k++)
  printf "%.10g %.10g %.10g\n", -2 + 0.2 * i, -2 + 0.2 * j, -2 + 0.3 * k }' >"$OUT/targets.txt"
# The report's matchers are slow: their match step is timed on every 10th target (same set for all).
awk 'NR % 10 == 1' "$OUT/targets.txt" >"$OUT/targets_tenth.txt"
[ -s "$OUT/brt.tkb" ] || "$BIN/brt-gen" -q -o "$OUT/brt.tkb"
[ -s "$OUT/brt_drag.tkb" ] || "$BIN/brt-gen" -q --drag 0.1 -o "$OUT/brt_drag.tkb"
[ -s "$OUT/hh_cap.tkb" ] || "$BIN/hedgehog-build" -q -o "$OUT/hh_cap.tkb"
[ -s "$OUT/hh_nocap.tkb" ] || "$BIN/hedgehog-build" -q --no-cartesian-limit -o "$OUT/hh_nocap.tkb"
[ -s "$OUT/hm_nocap.tkb" ] || "$BIN/hedgehog-build" -q --kind mobile --no-cartesian-limit -o "$OUT/hm_nocap.tkb"

# run NAME FILE_OPTIONS... : one table row (reached, times from --stats, land_err distribution).
run() {
  local name=$1; shift
  local csv="$OUT/${name//[^A-Za-z0-9]/_}.csv"
  "$BIN/hedgehog-query" "$@" --targets "$OUT/targets.txt" --stats -q -o "$csv" 2>"$OUT/stats.txt" || true
  $PY - "$name" "$csv" "$OUT/stats.txt" <<'PYEOF'
import csv, re, sys
name, path, stats = sys.argv[1:4]
rows = list(csv.DictReader(open(path)))
ok = [r for r in rows if r["status"] in ("ok", "raw")]
targets = {(r["target_x"], r["target_y"], r["target_z"]) for r in ok}
err = sorted(float(r["land_err"]) for r in ok)
q = lambda p: err[min(len(err) - 1, int(p * len(err)))] if err else float("nan")
s = open(stats).read()
m = re.search(r"median ([0-9.]+) us per reached target, median ([0-9.]+) us per target, batch ([0-9.]+) s = ([0-9.]+) us per target; reached p90 ([0-9.]+)", s)
med, _, batch, per, p90 = m.groups() if m else ("?", "?", "?", "?", "?")
print(f"| {name} | {len(targets)} | {len(ok)} | {q(0.5):.2g} | {q(0.9):.2g} | {err[-1] if err else float('nan'):.2g} | {med} | {p90} | {per} |")
PYEOF
}

echo "| run | targets reached | throws | land_err p50 [m] | p90 [m] | max [m] | median us / reached target | p90 us / reached target | batch us / target |"
echo "|-----|----------------:|-------:|-----------------:|--------:|--------:|---------------------------:|------------------------:|------------------:|"
run "expanded, uncapped" --hedgehog "$OUT/hh_nocap.tkb" --brt "$OUT/brt.tkb"
run "expanded, capped (default build)" --hedgehog "$OUT/hh_cap.tkb" --brt "$OUT/brt.tkb"
run "raw grid answers, uncapped" --hedgehog "$OUT/hh_nocap.tkb" --brt "$OUT/brt.tkb" --raw
run "raw grid answers, capped" --hedgehog "$OUT/hh_cap.tkb" --brt "$OUT/brt.tkb" --raw
run "direct (mobile hedgehog), uncapped" --hedgehog "$OUT/hm_nocap.tkb" --brt "$OUT/brt.tkb" --method direct
run "expanded, uncapped, drag 0.1 BRT" --hedgehog "$OUT/hh_nocap.tkb" --brt "$OUT/brt_drag.tkb"
run "expanded, uncapped, --all --max-candidates 64" --hedgehog "$OUT/hh_nocap.tkb" --brt "$OUT/brt.tkb" --all --max-candidates 64
run "expanded, uncapped, --match iterative" --hedgehog "$OUT/hh_nocap.tkb" --brt "$OUT/brt.tkb" --match iterative

echo
echo "| matcher (match step alone, every cell, uncapped, every 10th target) | median us / target | batch us / target |"
echo "|---------|-------------------:|------------------:|"
: >"$OUT/matchers.tsv"
for m in iterative sorted vectorized indexed; do
  "$BIN/hedgehog-query" --hedgehog "$OUT/hh_nocap.tkb" --brt "$OUT/brt.tkb" --targets "$OUT/targets_tenth.txt" \
    --match "$m" --match-only 2>"$OUT/stats.txt" -q || true
  sed -nE "s/.*median [0-9.]+ us per reached target, median ([0-9.]+) us per target, batch [0-9.]+ s = ([0-9.]+) us.*/| $m | \1 | \2 |/p" "$OUT/stats.txt"
  sed -nE "s/.*batch [0-9.]+ s = ([0-9.]+) us.*/$m\t\1/p" "$OUT/stats.txt" >>"$OUT/matchers.tsv"
done
# The whole pipeline (match, throws, verification, selection), best-first indexed, for the plot.
"$BIN/hedgehog-query" --hedgehog "$OUT/hh_nocap.tkb" --brt "$OUT/brt.tkb" --targets "$OUT/targets.txt" \
  --stats -q -o /dev/null 2>"$OUT/stats.txt" || true
sed -nE "s/.*batch [0-9.]+ s = ([0-9.]+) us.*/whole-pipeline\t\1/p" "$OUT/stats.txt" >>"$OUT/matchers.tsv"

echo
# One target as one process, against the bare start of a tool linking the library.
t_one=0; t_ver=0; n=20
for _ in $(seq $n); do
  a=$(date +%s%N); "$BIN/hedgehog-query" --hedgehog "$OUT/hh_cap.tkb" --brt "$OUT/brt.tkb" --target 1,0.4,0 -q >/dev/null || true
  b=$(date +%s%N); "$BIN/tk-info" --version >/dev/null; c=$(date +%s%N)
  t_one=$((t_one + b - a)); t_ver=$((t_ver + c - b))
done
awk -v a=$t_one -v b=$t_ver -v n=$n 'BEGIN { printf "one target as one process: %.1f ms; tk-info --version: %.1f ms (mean of %d, side by side)\n", a / n / 1e6, b / n / 1e6, n }'
echo "files in $OUT" >&2
