#!/usr/bin/env bash
# throw-sim batches in shards: the same shard/merge shape as flip-grid-shard.sh and query-shard.sh.
#
#   sim-shard.sh K/N OUT.csv TRAJECTORY.tkb THROW_SIM_OPTIONS...   # shard K of N of the throws
#   sim-shard.sh --merge OUT.csv S1.csv ... SN.csv                 # the shards' rows, in order
#
# Shard K simulates throws [floor((K-1)T/N), floor(KT/N)) of the file's T throws (throw-sim
# --throws A:B). Every (throw, trial) has its own random stream and the default ground is below
# the whole file's lowest box, so the shards' rows concatenated in K order are the unsharded CSV,
# row for row (tested in tests/cli_sim_shard.sh). CSV output only (no -o, --trace, --throw,
# --throws or --format: the output is OUT.csv). Env: BIN [build/bin].
# Exit: 0 written (also when no trial of the shard ended in the box: exit 1 of throw-sim is a
# normal result here; an empty shard writes the header only), 2 bad command line, otherwise
# throw-sim's exit status. Output is written atomically (temp file + rename).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
BIN=${BIN:-$root/build/bin}
die() { echo "sim-shard.sh: $*" >&2; exit 2; }

. "$here/merge-row-shards.sh"  # parse_shard, shard_bounds, merge_row_shards
if [ "${1:-}" = --merge ]; then
  shift
  merge_row_shards "$@"
  exit 0
fi

[ $# -ge 3 ] || die "usage: sim-shard.sh K/N OUT.csv TRAJECTORY.tkb THROW_SIM_OPTIONS... | --merge OUT.csv S1.csv ..."
shard=$1 out=$2 traj=$3; shift 3
parse_shard "$shard"
for a in "$@"; do
  case $a in
    -o|--output|--output=*|--trace|--trace=*|--throw|--throw=*|--throws|--throws=*|--format|--format=*|-i|--input|--input=*)
      die "$a is not for a sharded batch (throws come from TRAJECTORY.tkb by shard, rows go to OUT.csv)" ;;
  esac
done
T=$("$BIN/tk-info" --get count "$traj") || exit 3  # tk-info's own message names the problem
shard_bounds "$T"
tmp=$(temp_file "$out") || exit 4
trap 'rm -f "$tmp"' EXIT
set +e
if [ "$a" -eq "$b" ]; then
  # No throws here: one throwaway throw for the header, and the header alone.
  "$BIN/throw-sim" -i "$traj" "$@" --throws 0:1 -q -o "$tmp"
else
  "$BIN/throw-sim" -i "$traj" "$@" --throws "$a:$b" -q -o "$tmp"
fi
rc=$?
set -e
[ $rc -eq 0 ] || [ $rc -eq 1 ] || exit $rc
if [ "$a" -eq "$b" ]; then
  h=$(temp_file "$out") || exit 4
  trap 'rm -f "$tmp" "$h"' EXIT
  head -n 1 "$tmp" >"$h" && mv "$h" "$tmp"
fi
mv "$tmp" "$out"
trap - EXIT
