#!/usr/bin/env bash
# hedgehog-query batches in shards: the same shard/merge shape as flip-grid-shard.sh.
#
#   query-shard.sh K/N OUT.csv TARGETS HEDGEHOG_QUERY_OPTIONS...   # shard K of N of the targets
#   query-shard.sh --merge OUT.csv S1.csv ... SN.csv               # the shards' rows, in order
#
# TARGETS (a file, as for --targets) is split by lines: shard K takes lines
# [floor((K-1)L/N), floor(KL/N)) of its L lines (blank and '#' lines included, so invalid lines
# keep their place). hedgehog-query plans each target on its own (no state carries over from the
# targets before it), so the shards' rows concatenated in K order are the unsharded CSV, row for
# row (tested in tests/cli_query_shard.sh). Line numbers in stderr messages are the shard's own.
# CSV output only (no --throwset, --format jsonl or -o: the output is OUT.csv). Env: BIN [build/bin].
# Exit: 0 written (also when no target of the shard was reached: exit 1 of hedgehog-query is a
# normal result here; an empty shard writes the header only), 2 bad command line, otherwise
# hedgehog-query's exit status. Output is written atomically (temp file + rename).
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
BIN=${BIN:-$root/build/bin}
die() { echo "query-shard.sh: $*" >&2; exit 2; }

. "$here/merge-row-shards.sh"  # parse_shard, shard_bounds, merge_row_shards
if [ "${1:-}" = --merge ]; then
  shift
  merge_row_shards "$@"
  exit 0
fi

[ $# -ge 3 ] || die "usage: query-shard.sh K/N OUT.csv TARGETS HEDGEHOG_QUERY_OPTIONS... | --merge OUT.csv S1.csv ..."
shard=$1 out=$2 targets=$3; shift 3
parse_shard "$shard"
[ -r "$targets" ] && [ ! -d "$targets" ] || die "cannot read targets file $targets"
for a in "$@"; do
  case $a in
    -o|--output|--output=*|--throwset|--throwset=*|--targets|--targets=*|--target|--target=*|--format|--format=*)
      die "$a is not for a sharded batch (targets come from TARGETS, rows go to OUT.csv)" ;;
  esac
done

L=$(awk 'END { print NR }' "$targets")
shard_bounds "$L"
tmp=$(temp_file "$out") || exit 4
trap 'rm -f "$tmp"' EXIT
part=$(temp_file "$out") || exit 4
trap 'rm -f "$tmp" "$part"' EXIT
# the other shards' lines blank (skipped), so a bad line's reason names its line of TARGETS
awk -v a="$a" -v b="$b" '{ print (NR > a && NR <= b) ? $0 : "" }' "$targets" >"$part"
empty=false
grep -qvE '^[[:space:]]*(#|$)' "$part" || empty=true
# No targets here (hedgehog-query refuses an empty batch): plan one throwaway target for the
# header and keep the header alone.
set +e
if $empty; then
  "$BIN/hedgehog-query" "$@" --target 0,0,0 -q -o "$tmp"
else
  "$BIN/hedgehog-query" "$@" --targets "$part" -q -o "$tmp"
fi
rc=$?
set -e
[ $rc -eq 0 ] || [ $rc -eq 1 ] || exit $rc
if $empty; then head -n 1 "$tmp" >"$part" && mv "$part" "$tmp"; fi
rm -f "$part"
mv "$tmp" "$out"
trap - EXIT
