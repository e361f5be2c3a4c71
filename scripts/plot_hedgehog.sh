#!/usr/bin/env bash
# Plots a velocity hedgehog at a few key cells as PNG (gnuplot), like the report's Fig. 1.2:
# per cell, top, the hedgehog itself (a rod from the origin along every throw direction
# (phi, gamma), length vmax, in the cell's local frame: x outward radial, y tangential, z up);
# bottom, vmax as a heat map over phi x gamma. One column per cell, one colour scale.
#   scripts/plot_hedgehog.sh HEDGEHOG.tkb OUT.png [CELL ...]
# CELL is d,z [m] for the fixed kind (the nearest grid cell is used) or z for the mobile kind;
# default: d = 0.6 at z = 0.2, 0.6, 1.0 (fixed), z = 0.2, 0.6, 1.0 (mobile).
# Environment: BIN (tk-info, tk-dump) [build/bin]; PANELS=both|rods|map [both];
# VIEW=ROT_X,ROT_Z of the 3-D panels [72,300: from behind the robot, looking outward].
# Exit 2 bad command line, 3 bad or unreadable file, 4 gnuplot failed.
set -euo pipefail
. "$(dirname "$0")/plot_common.sh"
plot_usage 2 "$@"
me=$PLOT_ME
file=$1
png=$2
shift 2
BIN=${BIN:-build/bin}
PANELS=${PANELS:-both}
VIEW=${VIEW:-72,300}
die() { plot_die "$@"; }
case $PANELS in both|rods|map) ;; *) die 2 "PANELS must be both, rods or map (got '$PANELS')" ;; esac
[[ $VIEW =~ ^[0-9.]+,[0-9.]+$ ]] || die 2 "VIEW must be ROT_X,ROT_Z in degrees (got '$VIEW')"
for t in tk-info tk-dump; do [ -x "$BIN/$t" ] || die 2 "$BIN/$t: not found (set BIN)"; done
plot_png "$png"
plot_need_gnuplot
[ -r "$file" ] || die 3 "$file: cannot read"
tmp=$PLOT_TMP

# Header: kind and shapes. tk-info's own one-line error is passed on.
if ! "$BIN/tk-info" "$file" >"$tmp/info" 2>"$tmp/err"; then
  die 3 "$(head -1 "$tmp/err" | sed 's/^tk-info: //')"
fi
kindline=$(awk '$1 == "kind" { print $2; exit }' "$tmp/info")
[ "$kindline" = HEDGEHOG ] || die 3 "$file: is a ${kindline:-unknown} file, need a HEDGEHOG (hedgehog-build)"
kind=$(sed -n 's/^meta kind=//p' "$tmp/info")
shape() { sed -n "s/^array $1 [a-z0-9]* \[\([0-9, ]*\)\].*/\1/p" "$tmp/info" | tr -d ' '; }
vshape=$(shape vmax)
cshape=$(shape config)
[ -n "$vshape" ] || die 3 "$file: no vmax array"
[ "$vshape" = "$cshape" ] || die 3 "$file: vmax [$vshape] and config [$cshape] differ in shape"
IFS=, read -r -a dims <<<"$vshape"
case $kind in
  fixed)  nk=4 ;;
  mobile) nk=3 ;;
  *) die 3 "$file: unknown hedgehog kind '$kind'" ;;
esac
# A trailing K axis (--keep K > 1): plot the best (first) of each cell.
if [ ${#dims[@]} -eq $nk ]; then keep=1
elif [ ${#dims[@]} -eq $((nk + 1)) ]; then keep=${dims[$nk]}
else die 3 "$file: vmax has shape [$vshape], expected $nk key axes for kind=$kind"; fi

dump() {  # dump ARRAY -> $tmp/ARRAY (values, header dropped, one row per line)
  "$BIN/tk-dump" "$file" "$1" --csv --wide >"$tmp/$1.csv" 2>"$tmp/err" ||
    die 3 "$(head -1 "$tmp/err" | sed 's/^tk-dump: //')"
  tail -n +2 "$tmp/$1.csv" >"$tmp/$1"
}
for a in z phi gamma vmax config; do dump "$a"; done
if [ "$kind" = fixed ]; then dump d; nd=${dims[0]}; else printf '0\n' >"$tmp/d"; nd=1; fi
nz=${dims[$((nk - 3))]}; nphi=${dims[$((nk - 2))]}; ngam=${dims[$((nk - 1))]}
for a in z:$nz phi:$nphi gamma:$ngam d:$nd; do
  n=$(wc -l <"$tmp/${a%%:*}")
  [ "$n" -eq "${a#*:}" ] || die 3 "$file: array ${a%%:*} has $n values, vmax expects ${a#*:}"
done
# vmax/config as CSV: rows of the last axis (Gamma, or K when keep > 1).
rows=$(wc -l <"$tmp/vmax")
want=$((nd * nz * nphi)); [ "$keep" -gt 1 ] && want=$((want * ngam))
[ "$rows" -eq "$want" ] || die 3 "$file: vmax has $rows rows in CSV, expected $want"

# Cells: requested (d, z) -> nearest grid indices.
if [ $# -eq 0 ]; then
  if [ "$kind" = fixed ]; then set -- 0.6,0.2 0.6,0.6 0.6,1.0; else set -- 0.2 0.6 1.0; fi
fi
num='^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$'
nearest() {  # nearest FILE VALUE -> "index value"
  awk -v v="$2" '{ e = $1 - v; if (e < 0) e = -e; if (NR == 1 || e < b) { b = e; i = NR - 1; g = $1 } }
    END { printf "%d %.17g\n", i, g }' "$1"
}
cells=()
for c in "$@"; do
  if [ "$kind" = fixed ]; then
    [[ $c == *,* ]] || die 2 "cell '$c': expected d,z for a fixed-kind hedgehog"
    rd=${c%%,*}; rz=${c#*,}
  else
    if [[ $c == *,* ]]; then rd=${c%%,*}; rz=${c#*,}; echo "$me: cell '$c': mobile kind has no d, using z = $rz" >&2
    else rd=0; rz=$c; fi
  fi
  [[ $rd =~ $num && $rz =~ $num ]] || die 2 "cell '$c': not a number"
  read -r id gd <<<"$(nearest "$tmp/d" "$rd")"
  read -r iz gz <<<"$(nearest "$tmp/z" "$rz")"
  cells+=("$id $iz $gd $gz $rd $rz")
done
ncell=${#cells[@]}
[ "$ncell" -le 8 ] || die 2 "at most 8 cells (got $ncell)"

# Per cell a data file: phi_deg gamma_deg vmax ux uy uz (vmax NaN where empty), and a summary.
pi=3.14159265358979323846
vtop=0
for j in "${!cells[@]}"; do
  read -r id iz gd gz rd rz <<<"${cells[$j]}"
  base=$(( (id * nz + iz) * nphi ))
  awk -v base="$base" -v nphi="$nphi" -v ngam="$ngam" -v keep="$keep" -v pi="$pi" \
      -v out="$tmp/cell$j.dat" -F, '
    FILENAME == ARGV[1] { phi[FNR - 1] = $1; next }
    FILENAME == ARGV[2] { gam[FNR - 1] = $1; next }
    FILENAME == ARGV[3] { cf[FNR - 1] = $0; next }
    {
      r = FNR - 1
      if (keep == 1) { if (r < base || r >= base + nphi) next
                       split(cf[r], c, ","); for (g = 1; g <= ngam; g++) put(r - base, g - 1, $g, c[g]) }
      else { if (r < base * ngam || r >= (base + nphi) * ngam) next
             split(cf[r], c, ","); q = r - base * ngam; put(int(q / ngam), q % ngam, $1, c[1]) }
    }
    function put(p, g, v, cfg,   cp, sp, cg, sg) {
      cp = cos(phi[p]); sp = sin(phi[p]); cg = cos(gam[g]); sg = sin(gam[g])
      if (cfg + 0 < 0 || v + 0 <= 0) { nan++; v = "NaN" } else { full++; if (v > vmax) vmax = v; if (vmin == "" || v < vmin) vmin = v; sum += v }
      line[p, g] = sprintf("%.6f %.6f %s %.9f %.9f %.9f", phi[p] * 180 / pi, gam[g] * 180 / pi, v, cg * cp, cg * sp, sg)
    }
    END {
      # gnuplot "with image" wants x (phi) fastest inside a block of constant y (gamma).
      for (g = 0; g < ngam; g++) { for (p = 0; p < nphi; p++) print line[p, g] > out; print "" > out }
      printf "%d %d %.6g %.6g %.6g\n", full + 0, nan + 0, vmax + 0, (vmin == "" ? 0 : vmin), (full ? sum / full : 0)
    }' "$tmp/phi" "$tmp/gamma" "$tmp/config" "$tmp/vmax" >"$tmp/sum$j"
  read -r full empty cmax cmin _ <"$tmp/sum$j"
  vtop=$(awk -v a="$vtop" -v b="$cmax" 'BEGIN { print (b > a ? b : a) }')
  if [ "$kind" = fixed ]; then where="d = $(printf %.3g "$gd") m, z = $(printf %.3g "$gz") m"
  else where="z = $(printf %.3g "$gz") m"; fi
  if awk -v a="$rd" -v b="$gd" -v c="$rz" -v e="$gz" 'BEGIN { exit !((a - b) ^ 2 + (c - e) ^ 2 > 1e-12) }'; then
    echo "$me: cell $rd,$rz -> nearest grid cell $where" >&2
  fi
  if [ "$full" -eq 0 ]; then
    title="$where: empty (no configuration)"
    echo "$me: $where: empty cell (no configuration lands there)" >&2
  else
    title=$(printf '%s: vmax %.2f-%.2f m/s' "$where" "$cmin" "$cmax")
    [ "$empty" -gt 0 ] && title="$title, $empty empty dir."
  fi
  printf '%s\n' "$title" >"$tmp/title$j"
done
# Common scale: the largest vmax shown, rounded up to 0.5 m/s.
vr=$(awk -v v="$vtop" 'BEGIN { r = int(v * 2 + 0.999999) / 2; if (r <= 0) r = 1; print r }')

cap=$(sed -n 's/^meta cap=//p' "$tmp/info"); lp=$(sed -n 's/^meta lp=//p' "$tmp/info")
bin=$(sed -n 's/^meta bin=//p' "$tmp/info"); dq=$(sed -n 's/^meta dq=//p' "$tmp/info")
captxt="uncapped"; [ "$cap" != inf ] && [ -n "$cap" ] && captxt="capped at $cap m/s"
suptitle="$(basename "$file"): $kind kind, lp=$lp, $captxt, bin=$bin, dq=$(printf %.3g "$dq") rad"
# Heat-map ranges: the grid plus half a step either side [deg].
rng() { awk -v pi="$pi" '{ v[NR] = $1 * 180 / pi } END { h = (NR > 1 ? (v[2] - v[1]) / 2 : 1); printf "%.6f:%.6f", v[1] - h, v[NR] + h }' "$1"; }
prng=$(rng "$tmp/phi"); grng=$(rng "$tmp/gamma")
nrow=2; [ "$PANELS" = both ] || nrow=1
w=$((ncell * 520 + 40)); h=$((nrow * 470 + 60))

# Colours and ranges shared by every panel (gnuplot's reset clears them).
style() {
  cat <<GP
set palette defined (0 "#2c1e78", 0.35 "#2a78b4", 0.65 "#6cc24a", 1 "#f2d600")
set cbrange [0:$vr]
set datafile missing "NaN"
GP
}

{
  cat <<GP
set terminal pngcairo size $w,$h font ",10" noenhanced
set output "$tmp/out.png"
set multiplot layout $nrow,$ncell title "$suptitle" font ",12"
$(style)
GP
  if [ "$PANELS" != map ]; then
    for j in $(seq 0 $((ncell - 1))); do
      cat <<GP
reset
$(style)
set title "$(cat "$tmp/title$j")"
set view $VIEW, 1.45
set lmargin 7; set rmargin 1
set view equal xyz
set xrange [0:$vr]; set yrange [-$vr:$vr]; set zrange [0:$vr]
set xlabel "radial [m/s]"; set ylabel "tangential [m/s]"; set zlabel "up [m/s]" rotate parallel offset 2,0
set xtics 1; set ytics 1; set ztics 1
set ticslevel 0
set key off
unset colorbox
set arrow 1 from 0,0,0 to $vr,0,0 nohead dt 2 lc rgb "gray50"
set label 1 "phi = 0" at $vr,0,0 offset 0.5,0 tc rgb "gray40" font ",8"
GP
      if [ "$(cut -d' ' -f1 "$tmp/sum$j")" -eq 0 ]; then
        echo 'set label 2 "empty cell" at graph 0.5, graph 0.5 center font ",16" tc rgb "red"'
        echo 'set xrange [-0.25:1]; set yrange [-1:1]; set zrange [0:1]'
        printf 'splot "-" with points pt 7 ps 0.8 lc rgb "gray40" notitle\n0 0 0\ne\n'
      else
        cat <<GP
splot "$tmp/cell$j.dat" using (0):(0):(0):(\$3*\$4):(\$3*\$5):(\$3*\$6):3 with vectors nohead lw 1.6 lc palette, \
      "" using (\$3*\$4):(\$3*\$5):(\$3*\$6) with points pt 7 ps 0.45 lc rgb "#1a3cc8"
GP
      fi
    done
  fi
  if [ "$PANELS" != rods ]; then
    for j in $(seq 0 $((ncell - 1))); do
      cat <<GP
reset
$(style)
set title "$(cat "$tmp/title$j")"
set xlabel "yaw phi [deg] (0 = outward radial)"; set ylabel "pitch gamma [deg]"
set cblabel "vmax [m/s]"
set key off
set xrange [$prng]; set yrange [$grng]
set xtics 30; set ytics 10
set object 1 rectangle from graph 0,0 to graph 1,1 behind fc rgb "gray85" fs solid noborder
GP
      if [ "$(cut -d' ' -f1 "$tmp/sum$j")" -eq 0 ]; then
        echo 'set label 2 "empty cell" at graph 0.5, graph 0.5 center font ",16" tc rgb "red"'
      fi
      cat <<GP
plot "$tmp/cell$j.dat" using 1:2:3 with image
GP
    done
  fi
  echo 'unset multiplot'
} >"$tmp/plot.gp"

plot_render "$tmp/plot.gp" "$png"
echo "$me: wrote $png ($ncell cells, $kind kind, vmax up to $vtop m/s)" >&2
