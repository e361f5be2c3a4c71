#!/usr/bin/env bash
# scripts/query-shard.sh: a hedgehog-query batch in N shards (split by target lines), merged in
# order, equals the unsharded CSV byte for byte, for several N (also N above the number of lines:
# empty shards, header only) and with invalid and comment lines; capped data (the rotation-capped
# LP, whose warm starts must not carry over between targets); bad uses exit 2.
# Usage: cli_query_shard.sh BIN_DIR SHARE_DIR
set -u
bin=$(cd "$1" && pwd)
share=$(cd "$2" && pwd)
script=$share/../scripts/query-shard.sh
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
export BIN=$bin

"$bin/brt-gen" -q --land-vr 0.2:0.1:3 --land-vz -6:0.1:-0.5 -o "$tmp/brt.tkb" || fail "brt-gen"
"$bin/hedgehog-build" -q --dq 0.4 -o "$tmp/hh.tkb" || fail "hedgehog-build"
awk 'BEGIN { for (i = 0; i < 3; i++) for (j = 0; j < 3; j++) for (k = 0; k < 3; k++)
  printf "%.10g %.10g %.10g\n", -1 + i, -1 + j, -0.6 + 0.6 * k }' >"$tmp/targets.txt"
{ echo "# a comment"; head -n 12 "$tmp/targets.txt"; echo "1,nope,0"; echo; tail -n +13 "$tmp/targets.txt"; } >"$tmp/t.txt"
Q=(--hedgehog "$tmp/hh.tkb" --brt "$tmp/brt.tkb" --stoppable)
"$bin/hedgehog-query" "${Q[@]}" --targets "$tmp/t.txt" -q -o "$tmp/ref.csv" 2>/dev/null
rc=$?
[ $rc -eq 0 ] || fail "unsharded hedgehog-query exit $rc"
ok=$(grep -c ',ok,' "$tmp/ref.csv")
[ "$ok" -ge 4 ] || fail "only $ok targets reached: too few to test an order"
grep -q ',invalid,' "$tmp/ref.csv" || fail "the invalid line has no row"
for n in 1 4 7 40; do  # 31 lines: 40 shards leave some empty
  files=()
  for k in $(seq 1 $n); do
    bash "$script" "$k/$n" "$tmp/s$k.csv" "$tmp/t.txt" "${Q[@]}" 2>/dev/null || fail "shard $k/$n failed"
    files+=("$tmp/s$k.csv")
  done
  bash "$script" --merge "$tmp/m$n.csv" "${files[@]}" || fail "merge of $n failed"
  cmp -s "$tmp/ref.csv" "$tmp/m$n.csv" || fail "$n merged shards differ from the unsharded CSV"
done
[ "$(wc -l <"$tmp/s1.csv")" -eq 1 ] || fail "an empty shard (1/40) is not its header alone"
ls "$tmp" | grep -q 'tmp\.\|part\.' && fail "temp files left: $(ls "$tmp" | grep 'tmp\.\|part\.')"
# Bad uses.
for bad in "0/3 $tmp/x.csv $tmp/t.txt" "4/3 $tmp/x.csv $tmp/t.txt" "1/2 $tmp/x.csv $tmp/missing.txt" \
           "1/2 $tmp/x.csv $tmp/t.txt --throwset $tmp/x.tkb" "1/2 $tmp/x.csv $tmp/t.txt -o $tmp/y.csv"; do
  # shellcheck disable=SC2086
  bash "$script" $bad "${Q[@]}" 2>/dev/null
  [ $? -eq 2 ] || fail "'$bad' should exit 2"
done
[ -e "$tmp/x.csv" ] && fail "a refused shard left its output"
bash "$script" --merge "$tmp/x.csv" "$tmp/missing.csv" 2>/dev/null
[ $? -eq 2 ] || fail "merge of a missing shard should exit 2"

[ $fails -eq 0 ] || { echo "$fails failure(s)"; exit 1; }
echo "cli_query_shard: OK ($ok of $(wc -l <"$tmp/targets.txt") targets reached; 1, 4, 7, 40 shards equal)"
