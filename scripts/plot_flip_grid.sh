#!/usr/bin/env bash
# Plots the feasible flips of a flip-solve grid run over three swept joints (gnuplot PNG):
# left, the feasible configurations in (qA, qB, qC) coloured by flight time; right, their
# projection on (qB, qC) coloured by qA.
#   scripts/plot_flip_grid.sh FLIPS.csv OUT.png [A B C]     (joints, 1-based; default 2 4 6)
# FLIPS.csv is flip-solve's CSV, e.g.
#   flip-solve --grid 2,4,6 --grid-step 0.1 --base-q 0,0,0,0,0,0,0.785398 --no-cartesian-limit > flips.csv
set -euo pipefail
if [ $# -lt 2 ] || [ "$1" = "-h" ] || [ "$1" = "--help" ]; then
  sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'
  [ $# -ge 2 ] || exit 2
  exit 0
fi
csv=$1
png=$2
a=${3:-2}
b=${4:-4}
c=${5:-6}
[ -r "$csv" ] || { echo "plot_flip_grid.sh: $csv: cannot read" >&2; exit 3; }
command -v gnuplot >/dev/null || { echo "plot_flip_grid.sh: gnuplot not found" >&2; exit 3; }
head -1 "$csv" | grep -q '^q1,' || { echo "plot_flip_grid.sh: $csv: not flip-solve CSV" >&2; exit 3; }
# flight_time is the column named so in the header.
ft=$(head -1 "$csv" | tr ',' '\n' | grep -n '^flight_time$' | cut -d: -f1)
rows=$(($(wc -l <"$csv") - 1))
tmp="$png.tmp.$$"
trap 'rm -f "$tmp"' EXIT
gnuplot <<GP
set terminal pngcairo size 1400,600 font ",11" noenhanced
set output "$tmp"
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
mv "$tmp" "$png"
trap - EXIT
echo "plot_flip_grid.sh: wrote $png ($rows flips)" >&2
