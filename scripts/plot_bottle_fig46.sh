#!/usr/bin/env bash
# θ(t) and θ̇(t) of the report's Fig. 4.6 pair (free release vs 1 N along x on node 1 for 20 ms).
# Usage: scripts/plot_bottle_fig46.sh [BIN_DIR [OUT.png]]   (defaults: build/bin, docs/img/bottle_fig46.png)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$here/build/bin}
out=${2:-$here/docs/img/bottle_fig46.png}
command -v gnuplot >/dev/null || { echo "plot_bottle_fig46.sh: gnuplot not found" >&2; exit 3; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
state=0,0,0.1,2.0,-2.49,-5.0
"$bin/bottle-sim" --quiet --state "$state" --t-end 0.7 --trajectory "$tmp/free.csv" >/dev/null
"$bin/bottle-sim" --quiet --state "$state" --t-end 0.7 --force 1,0 --force-duration 0.02 \
  --force-node 1 --trajectory "$tmp/push.csv" >/dev/null
mkdir -p "$(dirname "$out")"
gnuplot <<GP
set terminal pngcairo size 900,600 font ",11"
set output "$out"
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
echo "wrote $out" >&2
