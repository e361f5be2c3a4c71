#!/usr/bin/env bash
# Planned vs simulated flight of one throw from a throw-sim --trace CSV, as a PNG side view:
# height against the horizontal distance along the planned throw, for the hand while it holds the
# ball, the ball once free (MuJoCo) and the planner's point-mass parabola. OBJECT=bottle in the
# environment labels a --flipset trace (its points are the bottle's centre of mass).
#   scripts/plot_sim.sh TRACE.csv OUT.png [THROW [TRIAL]]     (default: throw 0, trial 0)
# Exit 2 bad command line, 3 bad or unreadable trace, 4 gnuplot missing or failed.
set -euo pipefail
. "$(dirname "$0")/plot_common.sh"
plot_usage 2 "$@"
trace=$1
png=$2
throw=${3:-0}
if [ "${OBJECT:-ball}" = bottle ]; then
  held="bottle's centre of mass, held" free="bottle's centre of mass, MuJoCo" planned="planned centre-of-mass flight"
else
  held="ball held by the hand" free="ball, MuJoCo" planned="planned point-mass flight"
fi
trial=${4:-0}
[[ $throw =~ ^[0-9]+$ && $trial =~ ^[0-9]+$ ]] || plot_die 2 "THROW and TRIAL must be whole numbers (got '$throw', '$trial')"
plot_png "$png"
plot_need_gnuplot
[ -r "$trace" ] || plot_die 3 "$trace: cannot read"
head -1 "$trace" | grep -q '^throw,trial,t,x,y,z,vx,vy,vz,held,plan_x' || plot_die 3 "$trace: not a throw-sim --trace CSV"
tmp=$PLOT_TMP
# columns: throw,trial,t,x,y,z,vx,vy,vz,held,plan_x,plan_y,plan_z
awk -F, -v th="$throw" -v tr="$trial" -v dir="$tmp" '
  NR == 1 || $1 != th || $2 != tr { next }
  { n++; t[n] = $3; x[n] = $4; y[n] = $5; z[n] = $6; held[n] = $10; px[n] = $11; py[n] = $12; pz[n] = $13
    if (first == "" && px[n] != "nan") first = n }
  END {
    if (n == 0) { print "no rows of this throw and trial in the trace" > "/dev/stderr"; exit 3 }
    if (first == "") { print "no planned release in the trace" > "/dev/stderr"; exit 3 }
    # the horizontal direction of the planned flight: its first and a later point
    last = first; for (i = first; i <= n; i++) if (pz[i] != "nan") last = i
    ux = px[last] - px[first]; uy = py[last] - py[first]; l = sqrt(ux * ux + uy * uy); if (l == 0) { ux = 1; uy = 0; l = 1 }
    ux /= l; uy /= l
    for (i = 1; i <= n; i++) {
      s = (x[i] - px[first]) * ux + (y[i] - py[first]) * uy
      print s, z[i] > (held[i] == 1 ? dir "/hand.dat" : dir "/ball.dat")
      if (pz[i] != "nan" && pz[i] > z[n] - 0.05) print (px[i] - px[first]) * ux + (py[i] - py[first]) * uy, pz[i] > dir "/plan.dat"
    }
  }' "$trace" 2>"$tmp/err" || plot_die 3 "$trace: throw $throw, trial $trial: $(cat "$tmp/err")"
touch "$tmp/hand.dat" "$tmp/ball.dat" "$tmp/plan.dat"
cat >"$tmp/plot.gp" <<GP
set terminal pngcairo size 900,600
set output "$tmp/out.png"
set title "throw $throw, trial $trial: planned vs simulated flight"
set xlabel "horizontal distance along the planned throw from the planned release [m]"
set ylabel "height z [m]"
set size ratio -1
set key top right
set grid
plot "$tmp/hand.dat" using 1:2 with lines lw 2 lc rgb "#888888" title "$held", \
     "$tmp/ball.dat" using 1:2 with lines lw 2 lc rgb "#1f77b4" title "$free", \
     "$tmp/plan.dat" using 1:2 with lines lw 2 dt 2 lc rgb "#d62728" title "$planned"
GP
plot_render "$tmp/plot.gp" "$png"
echo "$PLOT_ME: wrote $png" >&2
