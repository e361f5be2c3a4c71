#!/usr/bin/env bash
# throw-sim on flip-solve's bottle flips (docs/BENCHMARKS.md, "throw-sim: bottle flips"): the
# report's grid (joints 2, 4, 6 every 0.1 rad, q7 = pi/4) without the Cartesian cap, as the report
# simulated its flips; throw-traj with the joint limits only; every feasible trajectory simulated
# with the bottle. Prints throw-sim's summary (the share that stands, the landing error), and
# how MuJoCo's verdict compares with bottle-sim's planar impact model on the same planned release
# state.
#   scripts/bench_flip_sim.sh [BIN_DIR [OUT_DIR]]
set -euo pipefail
BIN=${1:-build/bin}
OUT=${2:-$(mktemp -d)}
mkdir -p "$OUT"
PY=/usr/bin/python3

[ -s "$OUT/flips.tkb" ] || "$BIN/flip-solve" --grid 2,4,6 --grid-step 0.1 --base-q 0,0,0,0,0,0,0.785398 \
  --no-cartesian-limit --flipset "$OUT/flips.tkb" -o "$OUT/flips.csv" -q
[ -s "$OUT/ftraj.tkb" ] || "$BIN/throw-traj" -i "$OUT/flips.tkb" --no-cartesian-limit -o "$OUT/ftraj.tkb" -q 2>/dev/null || true
[ -s "$OUT/fsim.csv" ] || /usr/bin/time -f '%U' -o "$OUT/fsim.time" "$BIN/throw-sim" -i "$OUT/ftraj.tkb" \
  --flipset "$OUT/flips.tkb" --threads 1 -o "$OUT/fsim.csv" 2>"$OUT/fsim.err" || true
"$BIN/tk-dump" "$OUT/flips.tkb" release >"$OUT/release.csv"
echo "flips: $(($(wc -l <"$OUT/flips.csv") - 1)) feasible, $(($(wc -l <"$OUT/fsim.csv") - 1)) with a trajectory"
cat "$OUT/fsim.err"
echo "CPU: $(cat "$OUT/fsim.time") s for the batch (one thread)"
"$PY" - "$BIN" "$OUT" <<'PYEOF'
import csv, subprocess, sys
bin_dir, out = sys.argv[1], sys.argv[2]
release = list(csv.reader(open(f"{out}/release.csv")))[1:]
flips = list(csv.DictReader(open(f"{out}/flips.csv")))
rows = list(csv.DictReader(open(f"{out}/fsim.csv")))
table = {}
for r in rows:
    k = int(r["row"])
    rel, f = release[k], flips[k]
    state = f"{rel[0]},{rel[1]},{f['v_r']},{f['v_z']},{rel[2]},{f['omega']}"
    p = subprocess.run([f"{bin_dir}/bottle-sim", "--state", state, "--floor", "0", "-q"],
                       capture_output=True, text=True, check=True)
    model = list(csv.DictReader(p.stdout.splitlines()))[0]["outcome"]
    clean = r["hit_arm"] == "0" and r["first_hit"] == "ground"
    mj = "upright" if r["upright"] == "1" else "toppled"
    table[(clean, mj, model)] = table.get((clean, mj, model), 0) + 1
print("release clean (touched the ground, no arm contact after the release) | MuJoCo | impact model | flips")
for key in sorted(table):
    print(f"{key[0]} | {key[1]} | {key[2]} | {table[key]}")
PYEOF
