# Sourced by the row-sharding scripts (flip-grid-shard.sh, query-shard.sh, sim-shard.sh): what
# they share. Each needs the caller's die() (exit 2).
#   parse_shard K/N           sets K and N (1 <= K <= N)
#   shard_bounds COUNT        sets a and b: shard K of N takes items [floor((K-1)COUNT/N), floor(K*COUNT/N))
#   merge_row_shards OUT.csv S1.csv ... SN.csv
#                             keeps the first shard's header (every shard's must be equal) and
#                             concatenates the rows in the order given; writes OUT atomically
#                             (temp file + rename).
# and, from temp_file.sh, temp_file OUT (the tools' temp scheme).
. "$(dirname "${BASH_SOURCE[0]}")/temp_file.sh"
parse_shard() {
  [[ $1 =~ ^([1-9][0-9]*)/([1-9][0-9]*)$ ]] || die "shard '$1' is not K/N"
  K=${BASH_REMATCH[1]} N=${BASH_REMATCH[2]}
  [ "$K" -le "$N" ] || die "shard $K/$N: K > N"
}

shard_bounds() {
  a=$(( (K - 1) * $1 / N )) b=$(( K * $1 / N ))
}

merge_row_shards() {
  [ $# -ge 2 ] || die "--merge OUT.csv S1.csv ... (at least one shard)"
  local out=$1; shift
  local tmp header f
  [ -r "$1" ] || die "cannot read shard $1"
  header=$(head -n 1 "$1")
  for f in "$@"; do
    [ -r "$f" ] || die "cannot read shard $f"
    [ "$(head -n 1 "$f")" = "$header" ] || die "$f: header differs from $1's"
  done
  tmp=$(temp_file "$out") || exit 4
  trap 'rm -f "$tmp"' EXIT
  { echo "$header"; for f in "$@"; do tail -n +2 "$f"; done; } >"$tmp"
  mv "$tmp" "$out"
  trap - EXIT
}
