#!/usr/bin/env bash
# Plots one throw of a throw-traj CSV (gnuplot PNG): q, dq and ddq of every joint over time, each
# divided by its limit so the limits are the lines at +-1 (q mapped to [-1, 1] between q_min and
# q_max); vertical lines at the gripper command and the release.
#   scripts/plot_trajectory.sh TRAJ.csv OUT.png [THROW] [URDF LIMITS]
# THROW is the CSV's `throw` value (default: the first); URDF and LIMITS default to the shipped
# Panda (share/robots/panda.urdf, panda.limits). TRAJ.csv is throw-traj's CSV, e.g.
#   throw-traj --q 0,0.2,0,-1.8,0,2.0,0.8 --dq 0,1.2,0,1.0,0,0.5,0 --release-delay 0.03 --csv traj.csv
# Exit 2 bad command line, 3 bad or unreadable input, 4 gnuplot missing or failed.
set -euo pipefail
. "$(dirname "$0")/plot_common.sh"
plot_usage 2 "$@"
csv=$1
png=$2
here=$(cd "$(dirname "$0")/.." && pwd)
urdf=${4:-$here/share/robots/panda.urdf}
limits=${5:-$here/share/robots/panda.limits}
plot_png "$png"
plot_need_gnuplot
for f in "$csv" "$urdf" "$limits"; do [ -r "$f" ] || plot_die 3 "$f: cannot read"; done
head -1 "$csv" | grep -q '^throw,t,q1,' || plot_die 3 "$csv: not a throw-traj CSV"
throw=${3:-$(sed -n 2p "$csv" | cut -d, -f1)}
# joint limits: the first 7 <limit> of the URDF (the arm joints, in chain order) and the profile
lims=$(grep -o '<limit [^>]*>' "$urdf" | head -7 | sed -E 's/.*lower="([^"]+)".*upper="([^"]+)".*velocity="([^"]+)".*/\1 \2 \3/')
acc=$(grep '^joint_acceleration_max' "$limits" | sed 's/.*=//; s/#.*//; s/,/ /g')
[ "$(echo "$lims" | wc -l)" -eq 7 ] && [ "$(echo $acc | wc -w)" -eq 7 ] ||
  plot_die 3 "$urdf, $limits: need 7 joint limits and 7 accelerations"
data=$PLOT_TMP/data
# normalised columns: t, q~1..7, dq~1..7, ddq~1..7, gripper, release flag
awk -F, -v th="$throw" -v lims="$lims" -v acc="$acc" '
  BEGIN { n = split(lims, L, /[ \n]+/); for (i = 1; i <= 7; i++) { lo[i] = L[3*i-2]; hi[i] = L[3*i-1]; v[i] = L[3*i] }
          m = split(acc, A, / +/); k = 0; for (i = 1; i <= m; i++) if (A[i] != "") a[++k] = A[i] }
  NR > 1 && $1 == th {
    printf "%s", $2
    for (i = 1; i <= 7; i++) printf " %.9g", (2 * $(2 + i) - lo[i] - hi[i]) / (hi[i] - lo[i])
    for (i = 1; i <= 7; i++) printf " %.9g", $(9 + i) / v[i]
    for (i = 1; i <= 7; i++) printf " %.9g", $(16 + i) / a[i]
    printf " %s %d\n", $24, $25 == "release"
  }' "$csv" >"$data"
[ -s "$data" ] || plot_die 3 "$csv: no rows of throw $throw"
t_rel=$(awk '$24 == 1 { print $1; exit }' "$data")
t_grip=$(awk '$23 == 1 { print $1; exit }' "$data")
cat >"$PLOT_TMP/plot.gp" <<GP
set terminal pngcairo size 1200,1000 font ",11" noenhanced
set output "$PLOT_TMP/out.png"
set multiplot layout 3,1 title "throw-traj: throw $throw of $(basename "$csv") (each quantity / its limit; limits at +-1)"
set key outside right
set grid
set yrange [-1.15:1.15]
set arrow 1 from $t_rel, graph 0 to $t_rel, graph 1 nohead lc rgb "black" dt 2
set arrow 2 from $t_grip, graph 0 to $t_grip, graph 1 nohead lc rgb "gray40" dt 3
set label 1 "release" at $t_rel, graph 1.04 center
set label 2 "gripper" at $t_grip, graph 1.04 right
lim = "1 with lines lc rgb 'red' dt 2 lw 2 title 'limit', -1 with lines lc rgb 'red' dt 2 lw 2 notitle"
set ylabel "q (q_min -> -1, q_max -> 1)"
plot for [i=1:7] "$data" using 1:(column(1 + i)) with lines lw 2 title sprintf("q%d", i), @lim
set ylabel "dq / dq_max"
plot for [i=1:7] "$data" using 1:(column(8 + i)) with lines lw 2 title sprintf("dq%d", i), @lim
set ylabel "ddq / ddq_max"
set xlabel "t [s]"
plot for [i=1:7] "$data" using 1:(column(15 + i)) with lines lw 2 title sprintf("ddq%d", i), @lim
unset multiplot
GP
plot_render "$PLOT_TMP/plot.gp" "$png"
echo "$PLOT_ME: wrote $png (throw $throw)" >&2
