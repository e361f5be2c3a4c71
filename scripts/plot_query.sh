#!/usr/bin/env bash
# Plots hedgehog-query results as PNG (gnuplot) from a scripts/bench_query.sh output folder:
#   OUT/query_reach.png    targets reached per (x, y) over the 11 box heights, direct (mobile
#                          hedgehog, report §2.1) beside expanded (fixed-base, §2.2), as the
#                          report's Fig. 2.2;
#   OUT/query_matchers.png time of the match step per target for each matcher, and the whole
#                          pipeline, as the report's Fig. 3.3.
#   scripts/plot_query.sh BENCH_DIR [OUT_DIR]      (OUT_DIR defaults to BENCH_DIR)
# Exit 2 bad command line, 3 missing or unreadable bench files, 4 gnuplot failed.
set -euo pipefail
. "$(dirname "$0")/plot_common.sh"
plot_usage 1 "$@"
dir=$1
out=${2:-$1}
die() { plot_die "$@"; }
[ -d "$out" ] && [ -w "$out" ] || die 2 "$out: not a writable folder"
plot_need_gnuplot
exp="$dir/expanded__uncapped.csv"
dir_csv="$dir/direct__mobile_hedgehog___uncapped.csv"
times="$dir/matchers.tsv"
for f in "$exp" "$dir_csv" "$times"; do [ -r "$f" ] || die 3 "$f: cannot read (run scripts/bench_query.sh BIN $dir first)"; done
tmp=$PLOT_TMP

# Heights reached per (x, y): count the ok rows of each column of targets.
reach() {
  awk -F, 'NR > 1 { k = $1 " " $2; n[k] += ($4 == "ok") } END { for (k in n) print k, n[k] }' "$1" | sort -g -k1,1 -k2,2 |
    awk 'NR > 1 && $1 != last { print "" } { print; last = $1 }' >"$2"
}
reach "$dir_csv" "$tmp/direct.dat"
reach "$exp" "$tmp/expanded.dat"
nd=$(awk -F, 'NR > 1 && $4 == "ok"' "$dir_csv" | wc -l)
ne=$(awk -F, 'NR > 1 && $4 == "ok"' "$exp" | wc -l)

cat >"$tmp/reach.gp" <<GP
set terminal pngcairo size 1200,560 font ",11"
set output "$tmp/out.png"
set multiplot layout 1,2 title "Box heights reached (of 11, z = -2 ... 1 m) per box position, every throw verified"
set view map
set size ratio -1
set xlabel "x [m]"; set ylabel "y [m]"
set cbrange [0:11]; set cblabel "heights reached"
set palette defined (0 "#f7f7f7", 3 "#fdae61", 7 "#66bd63", 11 "#1a9850")
set xrange [-2.1:2.1]; set yrange [-2.1:2.1]
set title "direct (report 2.1): $nd targets"
plot "$tmp/direct.dat" using 1:2:3 with image notitle
set title "expanded (report 2.2): $ne targets"
plot "$tmp/expanded.dat" using 1:2:3 with image notitle
unset multiplot
GP
plot_render "$tmp/reach.gp" "$out/query_reach.png"

cat >"$tmp/matchers.gp" <<GP
set terminal pngcairo size 900,500 font ",11"
set output "$tmp/out.png"
set title "hedgehog-query on 4,851 targets (uncapped default hedgehog): time per target"
set style data histograms
set style fill solid 0.8 border -1
set boxwidth 0.7
set logscale y
set ylabel "microseconds per target (log)"
set grid ytics
set xtics nomirror
plot "$times" using 2:xtic(1) notitle lc rgb "#3182bd", "" using 0:2:(sprintf("%.0f", \$2)) with labels offset 0,1 notitle
GP
plot_render "$tmp/matchers.gp" "$out/query_matchers.png"
echo "$PLOT_ME: wrote $out/query_reach.png and $out/query_matchers.png" >&2
