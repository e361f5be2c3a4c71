#!/usr/bin/env bash
# The main job end to end on the shipped defaults (run by `make demo`): the BRT, the fixed-base
# velocity hedgehog of the shipped Panda, a verified throw into a sample box (hedgehog-query), the
# trajectory that reaches its release state and stops (throw-traj), that throw in MuJoCo
# (throw-sim), and a bottle flip replayed in the two-mass bottle simulator.
set -euo pipefail
BIN=${BIN:-build/bin}
OUT=${OUT:-demo-out}
mkdir -p "$OUT"

step() { printf '\n== %s\n' "$*"; }

step "brt-gen: backward reachable tube of landing states (gravity only, report §1.1)"
"$BIN/brt-gen" -o "$OUT/brt.tkb"
"$BIN/tk-info" "$OUT/brt.tkb"
echo "-- first BRT states"
"$BIN/tk-dump" "$OUT/brt.tkb" states --csv | sed -n 1,4p

step "hedgehog-build: fixed-base hedgehog of the Panda on the report's grid (Table 2.1, dq = 0.3)"
"$BIN/hedgehog-build" $(grep -v '^#' share/grids/hedgehog-fixed.grid) -o "$OUT/hedgehog.tkb"
"$BIN/tk-info" "$OUT/hedgehog.tkb" | grep -E '^(kind|  (vmax|configs|config|dq_max))|lp|cartesian' || true
echo "-- fastest release speed per cell (d, z [m], phi, gamma [rad], vmax [m/s]), highest first:"
"$BIN/tk-dump" "$OUT/hedgehog.tkb" vmax | sed -n 1p
"$BIN/tk-dump" "$OUT/hedgehog.tkb" vmax | tail -n +2 | sort -t, -k5,5 -g -r | sed -n 1,3p

step "hedgehog-query: a verified throw into a box at (1.0, 0.4, 0.0) m (report ch. 2-3)"
"$BIN/hedgehog-query" --hedgehog "$OUT/hedgehog.tkb" --brt "$OUT/brt.tkb" --target 1.0,0.4,0.0 --stoppable \
  --throwset "$OUT/throws.tkb" -o "$OUT/throw.csv"
# The chosen throw, one field per line: release configuration, joint velocity, verified landing error.
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[i] = $i; next }
         { for (i = 1; i <= NF; i++) printf "  %-14s %s\n", h[i], $i }' "$OUT/throw.csv"

step "throw-traj: from the ready pose to that release state and back to rest, within every limit"
"$BIN/throw-traj" -i "$OUT/throws.tkb" -o "$OUT/trajectory.tkb" --csv "$OUT/trajectory.csv"
echo "-- 1 kHz joint-position stream for a controller: $OUT/trajectory.csv ($(($(wc -l <"$OUT/trajectory.csv") - 1)) samples)"

step "throw-sim: that throw in MuJoCo (arm plays the trajectory back, fingers open, ball into a 0.25 m box)"
"$BIN/throw-sim" -i "$OUT/trajectory.tkb" -o "$OUT/sim.csv" --trace "$OUT/sim_trace.csv" || true
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[i] = $i; next }
         { for (i = 1; i <= NF; i++) if (h[i] ~ /^(release_lag|speed_ratio|land_error|first_hit|in_box)$/) printf "  %-14s %s\n", h[i], $i }' "$OUT/sim.csv"
if command -v gnuplot >/dev/null; then scripts/plot_sim.sh "$OUT/sim_trace.csv" "$OUT/sim_flight.png"; fi

step "flip-solve: a bottle flip from one Panda configuration (report ch. 4, Cartesian cap off as in its simulation)"
q=0,-1.7628,0,-0.6718,0,3.5825,0.785398
"$BIN/flip-solve" --q "$q" --no-cartesian-limit -o "$OUT/flip.csv" 2> "$OUT/flip.log"
cat "$OUT/flip.csv"
replay=$(sed -n 's/^flip-solve: replay: bottle-sim //p' "$OUT/flip.log")

step "bottle-sim: replaying that release with the two-mass bottle model (report §4.2)"
# shellcheck disable=SC2086  # the replay line is a list of options
"$BIN/bottle-sim" $replay --dt 1e-4

step "done: outputs in $OUT/"
