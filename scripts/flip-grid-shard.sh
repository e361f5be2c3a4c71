#!/usr/bin/env bash
# flip-solve --grid in shards: the same shard/merge shape as hedgehog-build (docs/flip.md#in-shards).
#
#   flip-grid-shard.sh K/N OUT.csv FLIP_SOLVE_OPTIONS...     # shard K of N of the grid
#   flip-grid-shard.sh --merge OUT.csv S1.csv ... SN.csv     # the shards' rows, in order
#
# flip-solve has no --shard: a grid `--grid J1,J2,... --grid-step S --base-q Q` is split on its
# first (slowest) joint J1. Its values are q_min(J1) + k*S, k = 0..M-1, as flip-solve computes
# them; shard K takes k in [floor((K-1)M/N), floor(KM/N)) and, for each k in order, runs
# `flip-solve --grid J2,... --base-q Q_with_J1=value`. flip-solve's own order is J1 slowest, so the
# shards' rows concatenated in K order are the unsharded CSV, row for row (tested in
# tests/cli_flip_grid_shard.sh). --base-q is required (its values are used exactly); q_min(J1)
# is read from the URDF (--urdf/--robot, default share/robots/panda.urdf) as the J1-th revolute
# joint in file order, which is the chain order in the shipped URDFs (override: Q_MIN=...).
# Not for --flipset (no merge for FLIPSET files). Env: BIN [build/bin].
# Exit: 0 written (possibly a header only: no feasible flip in the shard), 2 bad command line,
# otherwise flip-solve's exit status. Output is written atomically (temp file + rename).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
BIN=${BIN:-$root/build/bin}
die() { echo "flip-grid-shard.sh: $*" >&2; exit 2; }

. "$here/merge-row-shards.sh"  # parse_shard, shard_bounds, merge_row_shards
if [ "${1:-}" = --merge ]; then
  shift
  merge_row_shards "$@"
  exit 0
fi

[ $# -ge 2 ] || die "usage: flip-grid-shard.sh K/N OUT.csv FLIP_SOLVE_OPTIONS... | --merge OUT.csv S1.csv ..."
shard=$1 out=$2; shift 2
parse_shard "$shard"

# Take --grid, --grid-step, --base-q and the robot out of the options; pass the rest on.
grid="" step=0.1 base="" urdf=$root/share/robots/panda.urdf rest=()
while [ $# -gt 0 ]; do
  opt=$1 val=""
  case $opt in
    --*=*) val=${opt#*=}; opt=${opt%%=*}; shift ;;
    --grid|--grid-step|--base-q|--urdf|--robot) [ $# -ge 2 ] || die "$opt needs a value"; val=$2; shift 2 ;;
    -o|--output|--flipset|--q) die "$opt is not for a sharded grid (the output is OUT.csv)" ;;
    *) rest+=("$opt"); shift; continue ;;
  esac
  case $opt in
    --grid) grid=$val ;;
    --grid-step) step=$val ;;
    --base-q) base=$val ;;
    --urdf|--robot) urdf=$val; rest+=("--urdf" "$val") ;;
    -o|--output|--flipset|--q) die "$opt is not for a sharded grid (the output is OUT.csv)" ;;
    *) rest+=("$opt=$val") ;;
  esac
done
[ -n "$grid" ] || die "--grid J1,J2,... is required"
[ -n "$base" ] || die "--base-q is required (its values are used exactly in every shard)"
IFS=, read -r -a joints <<<"$grid"
[ ${#joints[@]} -ge 2 ] || die "--grid needs at least 2 joints (the first one is split)"
IFS=, read -r -a bq <<<"$base"
j1=${joints[0]}
[[ $j1 =~ ^[1-9][0-9]*$ ]] && [ "$j1" -le ${#bq[@]} ] || die "--grid: joint '$j1' is not in 1..${#bq[@]}"
inner=$(IFS=,; echo "${joints[*]:1}")

# q_min and q_max of joint J1: the J1-th revolute (or continuous) joint's <limit> in the URDF.
read -r lo hi < <(awk -v want="$j1" '
  /<joint[^>]*type="(revolute|continuous)"/ { n++; injoint = (n == want) }
  injoint && /<limit/ {
    match($0, /lower="[^"]*"/); l = substr($0, RSTART + 7, RLENGTH - 8)
    match($0, /upper="[^"]*"/); u = substr($0, RSTART + 7, RLENGTH - 8)
    print l, u; exit }' "$urdf") || true
lo=${Q_MIN:-$lo} hi=${Q_MAX:-$hi}
[ -n "$lo" ] && [ -n "$hi" ] || die "cannot find joint $j1's limits in $urdf (set Q_MIN and Q_MAX)"
# The values exactly as flip_grid computes them (IEEE double: lo + k*step), printed round-trip.
mapfile -t values < <(awk -v lo="$lo" -v hi="$hi" -v s="$step" -v K="$K" -v N="$N" 'BEGIN {
  M = int((hi - lo) / s + 1e-9) + 1
  a = int((K - 1) * M / N); b = int(K * M / N)
  for (k = a; k < b; k++) printf "%.17g\n", lo + k * s }')

n=${#bq[@]}
header=$(for i in $(seq 1 "$n"); do printf 'q%d,' "$i"; done
         for i in $(seq 1 "$n"); do printf 'dq%d,' "$i"; done
         echo "v_r,v_z,omega,flight_time,land_x,land_z,peak_dq_ratio,cart_speed")
tmp=$(temp_file "$out") || exit 4
trap 'rm -f "$tmp"' EXIT
part=$(temp_file "$out") || exit 4
trap 'rm -f "$tmp" "$part"' EXIT
err=$(temp_file "$out") || exit 4
trap 'rm -f "$tmp" "$part" "$err"' EXIT
echo "$header" >"$tmp"
for v in "${values[@]}"; do
  q=("${bq[@]}")
  q[j1 - 1]=$v
  set +e
  "$BIN/flip-solve" "${rest[@]}" --grid "$inner" --grid-step "$step" --base-q "$(IFS=,; echo "${q[*]}")" \
    --quiet -o "$part" 2>"$err"
  rc=$?
  set -e
  if [ $rc -eq 0 ]; then
    [ "$(head -n 1 "$part")" = "$header" ] || die "flip-solve's header is not the expected one"
    tail -n +2 "$part" >>"$tmp"
  elif [ $rc -ne 1 ]; then  # 1 = no feasible flip at this value: no rows
    cat "$err" >&2
    exit $rc
  fi
done
rm -f "$part" "$err"
mv "$tmp" "$out"
trap - EXIT
