#!/usr/bin/env bash
# Plots the feasible flips of a flip-solve grid run over three swept joints (gnuplot PNG):
# left, the feasible configurations in (qA, qB, qC) coloured by flight time; right, their
# projection on (qB, qC) coloured by qA.
#   scripts/plot_flip_grid.sh FLIPS.csv OUT.png [A B C]     (joints, 1-based; default 2 4 6)
# FLIPS.csv is flip-solve's CSV, e.g.
#   flip-solve --grid 2,4,6 --grid-step 0.1 --base-q 0,0,0,0,0,0,0.785398 --no-cartesian-limit > flips.csv
# Exit 2 bad command line, 3 bad or unreadable input (or joints that were not swept), 4 gnuplot
# missing or failed.
set -euo pipefail
. "$(dirname "$0")/plot_common.sh"
plot_usage 2 "$@"
csv=$1
png=$2
a=${3:-2}
b=${4:-4}
c=${5:-6}
for j in "$a" "$b" "$c"; do [[ $j =~ ^[1-7]$ ]] || plot_die 2 "joint '$j': give joint numbers 1 to 7"; done
plot_png "$png"
plot_need_gnuplot
[ -r "$csv" ] || plot_die 3 "$csv: cannot read"
head -1 "$csv" | grep -q '^q1,' || plot_die 3 "$csv: not a flip-solve CSV"
[ "$(wc -l <"$csv")" -gt 1 ] || plot_die 3 "$csv: no flips to plot"
# A joint the grid did not sweep has one value: its axis would be a flat, empty plot.
for j in "$a" "$b" "$c"; do
  n=$(awk -F, -v j="$j" 'NR > 1 { v[$j] = 1 } END { print length(v) }' "$csv")
  [ "$n" -gt 1 ] || plot_die 3 "$csv: joint $j was not swept (one value): give the swept joints as A B C"
done
# flight_time is the column named so in the header.
ft=$(head -1 "$csv" | tr ',' '\n' | grep -n '^flight_time$' | cut -d: -f1)
rows=$(($(wc -l <"$csv") - 1))
cat >"$PLOT_TMP/plot.gp" <<GP
set terminal pngcairo size 1400,600 font ",11" noenhanced
set output "$PLOT_TMP/out.png"
set datafile separator ","
set key off
set multiplot layout 1,2 title "flip-solve: $rows feasible flips ($(basename "$csv"))"
set xlabel "q$a [rad]"; set ylabel "q$b [rad]"; set zlabel "q$c [rad]" rotate
set cblabel "flight time [s]"
set view 60, 35
splot "$csv" every ::1 using $a:$b:$c:$ft with points pt 7 ps 0.6 palette
set xlabel "q$b [rad]"; set ylabel "q$c [rad]"
set cblabel "q$a [rad]"
plot "$csv" every ::1 using $b:$c:$a with points pt 7 ps 0.8 palette
unset multiplot
GP
plot_render "$PLOT_TMP/plot.gp" "$png"
echo "$PLOT_ME: wrote $png ($rows flips)" >&2
