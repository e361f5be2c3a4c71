#!/usr/bin/env bash
# θ(t) and θ̇(t) of the report's Fig. 4.6 pair (free release vs 1 N along x on node 1 for 20 ms).
#   scripts/plot_bottle_fig46.sh OUT.png [BIN_DIR]     (BIN_DIR: bottle-sim's folder, default build/bin)
# docs/img/bottle_fig46.png is made by: scripts/plot_bottle_fig46.sh docs/img/bottle_fig46.png
# Exit 2 bad command line, 3 bottle-sim missing or failed, 4 gnuplot missing or failed.
set -euo pipefail
. "$(dirname "$0")/plot_common.sh"
plot_usage 1 "$@"
here=$(cd "$(dirname "$0")/.." && pwd)
out=$1
bin=${2:-$here/build/bin}
plot_png "$out"
plot_need_gnuplot
[ -x "$bin/bottle-sim" ] || plot_die 3 "$bin/bottle-sim: not found (give BIN_DIR)"
tmp=$PLOT_TMP
state=0,0,0.1,2.0,-2.49,-5.0
"$bin/bottle-sim" --quiet --state "$state" --t-end 0.7 --trajectory "$tmp/free.csv" >/dev/null 2>"$tmp/err" ||
  plot_die 3 "bottle-sim failed: $(head -1 "$tmp/err")"
"$bin/bottle-sim" --quiet --state "$state" --t-end 0.7 --force 1,0 --force-duration 0.02 \
  --force-node 1 --trajectory "$tmp/push.csv" >/dev/null 2>"$tmp/err" || plot_die 3 "bottle-sim failed: $(head -1 "$tmp/err")"
cat >"$tmp/plot.gp" <<GP
set terminal pngcairo size 900,600 font ",11"
set output "$tmp/out.png"
set datafile separator ","
set key autotitle columnhead
set multiplot layout 2,1 title "Report Fig. 4.6 release (x=0, y=0, vx=0.1, vy=2.0, θ=-2.49, θ̇=-5.0), RK4 dt=1 ms"
set grid
set ylabel "θ [rad]"
plot "$tmp/free.csv" using 1:4 with lines lw 2 title "no force", \
     "$tmp/push.csv" using 1:4 with lines lw 2 title "Fx = 1 N on node 1 for 20 ms"
set xlabel "t [s]"
set ylabel "θ̇ [rad/s]"
set yrange [-7.5:-4.5]
set key right center
plot "$tmp/free.csv" using 1:7 with lines lw 2 title "no force", \
     "$tmp/push.csv" using 1:7 with lines lw 2 title "Fx = 1 N on node 1 for 20 ms"
unset multiplot
GP
plot_render "$tmp/plot.gp" "$out"
echo "$PLOT_ME: wrote $out" >&2
