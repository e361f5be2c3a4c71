#!/usr/bin/env bash
# The main job end to end on the shipped defaults (run by `make demo`): the BRT, the fixed-base
# velocity hedgehog of the shipped Panda, a throw the arm executes into a box (throw-plan: the
# query's verified throws become trajectories within every limit, clear of the pedestal, the
# ground, the box and the arm itself), that throw in MuJoCo (throw-sim, with the scene throw-plan
# recorded), the report's building blocks one by one (hedgehog-query, throw-traj), and a bottle
# flip replayed in the two-mass bottle simulator.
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

step "hedgehog-build: fixed-base hedgehog of the Panda (the report's grid, release speeds the arm can stop from)"
"$BIN/hedgehog-build" -o "$OUT/hedgehog.tkb"
"$BIN/tk-info" "$OUT/hedgehog.tkb" | grep -E '^(kind|  (vmax|configs|config|dq_max))|lp|cartesian|speed_limits' || true
echo "-- fastest release speeds (d, z [m], phi, gamma [rad], k-th configuration of the cell, vmax [m/s]), highest first:"
"$BIN/tk-dump" "$OUT/hedgehog.tkb" vmax | sed -n 1p
"$BIN/tk-dump" "$OUT/hedgehog.tkb" vmax | tail -n +2 | sort -t, -k6,6 -g -r | sed -n 1,3p

step "throw-plan: a throw the arm executes into a box at (1.0, 0.4, 0.0) m, clear of the pedestal and itself"
"$BIN/throw-plan" --hedgehog "$OUT/hedgehog.tkb" --brt "$OUT/brt.tkb" --target 1.0,0.4,0.0 --target 0.8,-0.6,-0.5 \
  --target 0.1,0,-0.2 -o "$OUT/plan.tkb" --samples "$OUT/plan.csv" --rows "$OUT/plan_rows.csv"
# The rows, a few fields each: the status, why not, which candidate, the release and the durations.
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[h[i] = $i] = i; next }
         { printf "  (%s, %s, %s): %s %s  tried %s, rank %s, release at %s s, approach %s s, braking %s s, clearance %s m\n",
                  $1, $2, $3, $4, $5, $6, $7, $h["t_release"], $h["approach"], $h["braking"], $h["clearance"] }' "$OUT/plan_rows.csv"
echo "-- 1 kHz joint stream for a controller: $OUT/plan.csv ($(($(wc -l <"$OUT/plan.csv") - 1)) samples)"

step "throw-sim: those throws in MuJoCo (the recorded scene: pedestal, ground, box; the arm collides)"
"$BIN/throw-sim" -i "$OUT/plan.tkb" -o "$OUT/sim.csv" --trace "$OUT/sim_trace.csv" || true
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[i] = $i; next }
         { printf "  throw %s:", NR - 2; for (i = 1; i <= NF; i++) if (h[i] ~ /^(land_error|first_hit|in_box|arm_contact)$/) printf " %s %s", h[i], $i; print "" }' "$OUT/sim.csv"
if command -v gnuplot >/dev/null; then scripts/plot_sim.sh "$OUT/sim_trace.csv" "$OUT/sim_flight.png"; fi

step "the building blocks: hedgehog-query (report ch. 2-3) and throw-traj, one verified throw"
"$BIN/hedgehog-query" --hedgehog "$OUT/hedgehog.tkb" --brt "$OUT/brt.tkb" --target 1.0,0.4,0.0 \
  --throwset "$OUT/throws.tkb" -o "$OUT/throw.csv"
"$BIN/throw-traj" -i "$OUT/throws.tkb" -o "$OUT/trajectory.tkb" --csv "$OUT/trajectory.csv" || true

step "flip-solve: a bottle flip from one Panda configuration (report ch. 4, Cartesian cap off as in its simulation)"
q=0,-1.7628,0,-0.6718,0,3.5825,0.785398
"$BIN/flip-solve" --q "$q" --no-cartesian-limit -o "$OUT/flip.csv" 2> "$OUT/flip.log"
cat "$OUT/flip.csv"
replay=$(sed -n 's/^flip-solve: replay: bottle-sim //p' "$OUT/flip.log")

step "bottle-sim: replaying that release with the two-mass bottle model (report §4.2)"
# shellcheck disable=SC2086  # the replay line is a list of options
"$BIN/bottle-sim" $replay --dt 1e-4

step "done: outputs in $OUT/"
