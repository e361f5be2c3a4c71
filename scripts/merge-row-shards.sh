# Sourced by the row-sharding scripts (flip-grid-shard.sh, query-shard.sh): their --merge.
#   merge_row_shards OUT.csv S1.csv ... SN.csv
# Keeps the first shard's header (every shard's must be equal) and concatenates the rows in the
# order given; writes OUT atomically (temp file + rename). Needs the caller's die() (exit 2).
merge_row_shards() {
  [ $# -ge 2 ] || die "--merge OUT.csv S1.csv ... (at least one shard)"
  local out=$1; shift
  local tmp="$out.tmp.$$" header f
  [ -r "$1" ] || die "cannot read shard $1"
  header=$(head -n 1 "$1")
  for f in "$@"; do
    [ -r "$f" ] || die "cannot read shard $f"
    [ "$(head -n 1 "$f")" = "$header" ] || die "$f: header differs from $1's"
  done
  trap 'rm -f "$tmp"' EXIT
  { echo "$header"; for f in "$@"; do tail -n +2 "$f"; done; } >"$tmp"
  mv "$tmp" "$out"
  trap - EXIT
}
