#!/usr/bin/env bash
# scripts/sim-shard.sh: a throw-sim batch in N shards (split by throws, throw-sim --throws A:B),
# merged in order, equals the unsharded CSV byte for byte, for several N (also N above the number
# of throws: empty shards, header only), with trials that draw random timing errors (each
# (throw, trial) has its own stream) and a throw whose box is refused (skipped alike); bad uses
# exit 2.
# Usage: cli_sim_shard.sh BIN_DIR SHARE_DIR
set -u
bin=$(cd "$1" && pwd)
share=$(cd "$2" && pwd)
script=$share/../scripts/sim-shard.sh
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
export BIN=$bin THROWKIT_SHARE=$share

# One release state (cli_throw_sim's), five boxes: near its landing point, farther, and one on
# the robot base (skipped).
Q="0.1606 0.1445 0 -1.1045 0 2.6144 -0.2835"
DQ="0.6716 -1.9533 0 1.6669 0 0.6433 0"
for t in "1.25 0.33 -0.3" "1.2 0.3 -0.3" "0.05 0 0" "1.3 0.35 -0.3" "1.1 0.3 -0.5"; do echo "$Q $DQ $t"; done |
  "$bin/make_throwset" "$tmp/ts.tkb" || fail "make_throwset"
"$bin/throw-traj" -i "$tmp/ts.tkb" --no-cartesian-limit -q -o "$tmp/traj.tkb" || fail "throw-traj"
S=(--trials 2 --release-jitter 0.005 --seed 4 --timestep 0.002)
"$bin/throw-sim" -i "$tmp/traj.tkb" "${S[@]}" -q -o "$tmp/ref.csv" 2>/dev/null
rc=$?
[ $rc -eq 0 ] || [ $rc -eq 1 ] || fail "unsharded throw-sim exit $rc"
[ "$(sed 1d "$tmp/ref.csv" | wc -l)" -eq 8 ] || fail "want 8 rows (4 throws x 2 trials), got $(sed 1d "$tmp/ref.csv" | wc -l)"
for n in 1 2 3 7; do  # 5 throws: 7 shards leave some empty
  files=()
  for k in $(seq 1 $n); do
    bash "$script" "$k/$n" "$tmp/s$k.csv" "$tmp/traj.tkb" "${S[@]}" 2>/dev/null || fail "shard $k/$n failed"
    files+=("$tmp/s$k.csv")
  done
  bash "$script" --merge "$tmp/m$n.csv" "${files[@]}" || fail "merge of $n failed"
  cmp -s "$tmp/ref.csv" "$tmp/m$n.csv" || fail "$n merged shards differ from the unsharded CSV"
done
[ "$(wc -l <"$tmp/s1.csv")" -eq 1 ] || fail "an empty shard (1/7) is not its header alone"
ls "$tmp" | grep -q 'tmp\.' && fail "temp files left: $(ls "$tmp" | grep 'tmp\.')"
# Bad uses.
for bad in "0/3 $tmp/x.csv $tmp/traj.tkb" "4/3 $tmp/x.csv $tmp/traj.tkb" "1/2 $tmp/x.csv $tmp/traj.tkb --trace $tmp/t.csv" \
           "1/2 $tmp/x.csv $tmp/traj.tkb -o $tmp/y.csv" "1/2 $tmp/x.csv $tmp/traj.tkb --throw 1"; do
  # shellcheck disable=SC2086
  bash "$script" $bad 2>/dev/null
  [ $? -eq 2 ] || fail "'$bad' should exit 2"
done
bash "$script" 1/2 "$tmp/x.csv" "$tmp/missing.tkb" 2>/dev/null
[ $? -eq 3 ] || fail "a missing trajectory file should exit 3"
[ -e "$tmp/x.csv" ] && fail "a refused shard left its output"
# throw-sim --throws itself.
for bad in "--throws 3:2" "--throws 0:9" "--throws 2:2" "--throws 1" "--throws 0:1 --throw 0"; do
  # shellcheck disable=SC2086
  "$bin/throw-sim" -i "$tmp/traj.tkb" $bad -q -o "$tmp/y.csv" 2>/dev/null
  [ $? -eq 2 ] || fail "throw-sim $bad should exit 2"
done

[ $fails -eq 0 ] && echo "cli_sim_shard: all checks passed"
exit $((fails > 0))
