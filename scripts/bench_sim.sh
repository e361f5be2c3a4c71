#!/usr/bin/env bash
# throw-sim on the verified, trajectory-feasible throws of the 4,851-target grid x, y in
# linspace(-2, 2, 21), z in linspace(-2, 1, 11), capped default data (docs/BENCHMARKS.md,
# "throw-sim"): share in the 0.25 m box, landing error, what the misses have in common; a 20 ms
# gripper delay uncompensated and compensated by --release-delay; the success rate against the
# release timing error (--release-jitter); CPU time per throw.
#   scripts/bench_sim.sh [BIN_DIR [OUT_DIR]]     (OUT_DIR keeps the data and every CSV; the
#   success-rate curve against the release timing error: OUT_DIR/sim_jitter.png)
set -euo pipefail
BIN=${1:-build/bin}
OUT=${2:-$(mktemp -d)}
mkdir -p "$OUT"
PY=/usr/bin/python3

[ -s "$OUT/targets.txt" ] || awk 'BEGIN { for (i = 0; i < 21; i++) for (j = 0; j < 21; j++) for (k = 0; k < 11; k++)
  printf "%.10g %.10g %.10g\n", -2 + 0.2 * i, -2 + 0.2 * j, -2 + 0.3 * k }' >"$OUT/targets.txt"
[ -s "$OUT/brt.tkb" ] || "$BIN/brt-gen" -q -o "$OUT/brt.tkb"
[ -s "$OUT/hh_cap.tkb" ] || "$BIN/hedgehog-build" -q -o "$OUT/hh_cap.tkb"
[ -s "$OUT/best_cap.tkb" ] || "$BIN/hedgehog-query" --hedgehog "$OUT/hh_cap.tkb" --brt "$OUT/brt.tkb" \
  --targets "$OUT/targets.txt" --throwset "$OUT/best_cap.tkb" -o "$OUT/best_cap.csv" 2>"$OUT/best_cap.query"
[ -s "$OUT/traj_cap.tkb" ] || "$BIN/throw-traj" -i "$OUT/best_cap.tkb" -o "$OUT/traj_cap.tkb" 2>"$OUT/traj_cap.err" || true

# sim NAME [OPTIONS...]: $OUT/NAME.csv, summary in NAME.err, CPU seconds in NAME.time (one
# thread); kept when it exists
sim() {
  local name=$1; shift
  [ -s "$OUT/$name.csv" ] && return 0
  /usr/bin/time -f '%U' -o "$OUT/$name.time" "$BIN/throw-sim" -i "$OUT/traj_cap.tkb" --threads 1 "$@" \
    -o "$OUT/$name.csv" 2>"$OUT/$name.err" || true
}
sim nominal
sim delay20 --gripper-delay 0.02
sim delay20_comp --gripper-delay 0.02 --release-delay 0.02
for s in 0.002 0.005 0.01 0.02 0.05; do sim "jitter$s" --trials 10 --release-jitter "$s" --seed 1; done
sim dt0.5ms --timestep 0.0005

$PY - "$OUT" <<'PYEOF'
import csv, math, statistics, sys
out = sys.argv[1]
def rows(name): return list(csv.DictReader(open(f"{out}/{name}.csv")))
def num(r, k): return float(r[k])
def q(v, p): v = sorted(v); return v[min(int(p * (len(v) - 1) + 0.5), len(v) - 1)] if v else math.nan
def cpu(name, n): return float(open(f"{out}/{name}.time").read().split()[0]) / n * 1e3

nom = rows("nominal")
n = len(nom)
print(f"throws simulated: {n}")
with open(f"{out}/jitter.dat", "w") as f:
    for s in ["0", "0.002", "0.005", "0.01", "0.02", "0.05"]:
        r = rows("nominal" if s == "0" else f"jitter{s}")
        f.write(f"{float(s) * 1e3} {100 * sum(int(x['in_box']) for x in r) / len(r)}\n")
print("| run | trials | in box | share | land_error p50 [m] | p90 [m] | CPU ms / trial |")
print("|---|---:|---:|---:|---:|---:|---:|")
for name in ["nominal", "delay20", "delay20_comp", "dt0.5ms"] + [f"jitter{s}" for s in ["0.002", "0.005", "0.01", "0.02", "0.05"]]:
    r = rows(name)
    e = [num(x, "land_error") for x in r if math.isfinite(num(x, "land_error"))]
    k = sum(int(x["in_box"]) for x in r)
    print(f"| {name} | {len(r)} | {k} | {100 * k / len(r):.1f} % | {q(e, 0.5):.4f} | {q(e, 0.9):.4f} | {cpu(name, len(r)):.1f} |")

hit = [x for x in nom if x["in_box"] == "1"]
miss = [x for x in nom if x["in_box"] == "0"]
def dist(group, k):
    v = [num(x, k) for x in group if math.isfinite(num(x, k))]
    return f"p10 {q(v, 0.1):.3g}, p50 {q(v, 0.5):.3g}, p90 {q(v, 0.9):.3g}"
print()
print("nominal, in the box vs missed:")
for k in ["land_error", "release_lag", "speed_ratio", "angle_err_deg", "finger_axis_z", "plan_dir_tcp_x", "plan_dir_tcp_z"]:
    print(f"  {k}: in box {dist(hit, k)}; missed {dist(miss, k)}")
clean = [x for x in nom if num(x, "release_lag") <= 0.005]
print(f"  released within 5 ms of the open command (no finger contact after): {len(clean)} throws, "
      f"{sum(int(x['in_box']) for x in clean)} in the box")
from collections import Counter
print("  first hit of the misses:", dict(Counter(x["first_hit"] for x in miss)))
PYEOF

if command -v gnuplot >/dev/null; then
  n=$(($(wc -l <"$OUT/nominal.csv") - 1))
  gnuplot <<GP
set terminal pngcairo size 800,500
set output "$OUT/sim_jitter.png"
set title "throw-sim: share of the $n feasible grid throws in the 0.25 m box"
set xlabel "release timing error, standard deviation of the open command [ms]"
set ylabel "in the box [%]"
set yrange [0:100]
set grid
plot "$OUT/jitter.dat" using 1:2 with linespoints lw 2 pt 7 title "10 trials per throw (0 ms: nominal, 1 trial)"
GP
  echo "bench_sim: $OUT/sim_jitter.png"
fi
