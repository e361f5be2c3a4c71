#!/usr/bin/env bash
# The FR3 through the tools that take a robot, by path (by name: cli_robot_names.sh):
# hedgehog-build (configurations inside the FR3's joint limits, vmax capped at its 3.0 m/s, not
# the Panda's 1.7; shards + merge equal an unsharded build), flip-solve on an FR3 grid, and the
# online half: hedgehog-query and throw-traj with the FR3.
# Usage: cli_fr3_pipeline.sh BIN_DIR SHARE_DIR
set -u
bin=$1
share=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
FR3=(--robot "$share/robots/fr3.urdf" --limits "$share/robots/fr3.limits")
G=(--dq 0.4 --d 0.2:0.1:0.9 --z 0.1:0.1:0.9 --phi -60:30:60deg --gamma 20:25:70deg -q)

"$bin/hedgehog-build" "${FR3[@]}" "${G[@]}" -o "$tmp/fr3.tkb" || fail "FR3 hedgehog build failed"
"$bin/hedgehog-build" "${G[@]}" -o "$tmp/panda.tkb" || fail "Panda hedgehog build failed"
"$bin/tk-info" "$tmp/fr3.tkb" >"$tmp/info" || fail "tk-info"
grep -q '^meta mesh_joints=fr3_joint2,fr3_joint3,fr3_joint4,fr3_joint5,fr3_joint6$' "$tmp/info" ||
  fail "FR3 mesh joints: $(grep mesh_joints "$tmp/info")"
# Every configuration inside the FR3's position limits (joint 6 >= 0.5445: q6 = 0 is outside).
"$bin/tk-dump" "$tmp/fr3.tkb" configs | awk -F, '
  BEGIN { split("-2.7437 -1.7837 -2.9007 -3.0421 -2.8065 0.5445 -3.0159", lo, " ")
          split("2.7437 1.7837 2.9007 -0.1518 2.8065 4.5169 3.0159", hi, " ") }
  NR > 1 { n++; for (i = 1; i <= 7; i++) if ($i < lo[i] - 1e-12 || $i > hi[i] + 1e-12) { bad++; break } }
  END { if (n < 10 || bad) { printf "configs %d, outside the FR3 limits %d\n", n, bad; exit 1 } }' ||
  fail "FR3 hedgehog configurations"
max() { "$bin/tk-dump" "$1" vmax --wide | awk -F, 'NR > 1 { for (i = 1; i <= NF; i++) if ($i > m) m = $i } END { print m + 0 }'; }
fr3_max=$(max "$tmp/fr3.tkb")
panda_max=$(max "$tmp/panda.tkb")
awk -v f="$fr3_max" -v p="$panda_max" 'BEGIN { exit !(f <= 3.0 && f > 1.7 && p <= 1.7) }' ||
  fail "vmax: FR3 $fr3_max (want in (1.7, 3.0]), Panda $panda_max (want <= 1.7)"
# Shards of the FR3 build merge to the unsharded arrays.
for k in 1 2 3; do "$bin/hedgehog-build" "${FR3[@]}" "${G[@]}" --shard $k/3 -o "$tmp/s$k.tkb" || fail "shard $k"; done
"$bin/hedgehog-build" -q --merge "$tmp/s3.tkb" "$tmp/s1.tkb" "$tmp/s2.tkb" -o "$tmp/m.tkb" || fail "merge"
for a in vmax config configs dq_max; do
  cmp -s <("$bin/tk-dump" "$tmp/fr3.tkb" $a) <("$bin/tk-dump" "$tmp/m.tkb" $a) || fail "FR3 merged $a differs"
done
# flip-solve on an FR3 grid: some flips, every row inside the FR3's limits.
"$bin/flip-solve" "${FR3[@]}" --grid 2,4,6 --grid-step 0.4 --base-q 0,0,0,-1.5,0,2,0.78539816339744828 \
  --no-cartesian-limit -q -o "$tmp/flips.csv" || fail "FR3 flip-solve grid failed"
rows=$(($(wc -l <"$tmp/flips.csv") - 1))
[ "$rows" -ge 5 ] || fail "FR3 flip-solve: $rows feasible flips"
awk -F, 'NR > 1 && ($6 < 0.5445 || $6 > 4.5169 || $4 > -0.1518 || $4 < -3.0421) { bad++ } END { exit bad > 0 }' \
  "$tmp/flips.csv" || fail "FR3 flips outside joint limits"

# The online half on the FR3: hedgehog-query (throws verified inside the FR3's joint limits)
# and throw-traj on its THROWSET; the Panda refused with the FR3 hedgehog.
"$bin/brt-gen" -q --land-vr 0.2:0.1:4 --land-vz -7:0.1:-0.5 -o "$tmp/brt.tkb" || fail "brt-gen"
printf '%s\n' "1 0.4 0" "1.4 -0.6 -0.3" "0.8 1 0.2" "-1.2 0.5 -0.5" "1.8 0 -1" "0 -1.5 0" >"$tmp/targets.txt"
"$bin/hedgehog-query" "${FR3[@]}" --hedgehog "$tmp/fr3.tkb" --brt "$tmp/brt.tkb" --targets "$tmp/targets.txt" \
  --stoppable -q -o "$tmp/throws.csv" --throwset "$tmp/throws.tkb" || fail "FR3 hedgehog-query found no throw"
reached=$(grep -c ',ok,' "$tmp/throws.csv")
[ "$reached" -ge 2 ] || fail "FR3 hedgehog-query: $reached of 6 targets reached"
awk -F, 'NR > 1 && $4 == "ok" {
  split("-2.7437 -1.7837 -2.9007 -3.0421 -2.8065 0.5445 -3.0159", lo, " ")
  split("2.7437 1.7837 2.9007 -0.1518 2.8065 4.5169 3.0159", hi, " ")
  for (i = 1; i <= 7; i++) if ($(5 + i) < lo[i] - 1e-9 || $(5 + i) > hi[i] + 1e-9) bad++
  if ($27 > 1e-6 || $29 > 1 + 1e-9) bad++ }
  END { exit bad > 0 }' "$tmp/throws.csv" || fail "FR3 throws outside its limits or not verified"
"$bin/throw-traj" --robot fr3 -i "$tmp/throws.tkb" -q -o "$tmp/traj.tkb" 2>"$tmp/traj.err"
rc=$?
traj_rc=$rc
[ $rc -eq 0 ] || [ $rc -eq 1 ] || fail "FR3 throw-traj exit $rc: $(head -c 300 "$tmp/traj.err")"
if [ $rc -eq 0 ]; then  # throw-sim takes the FR3 from the trajectory file
  "$bin/throw-sim" -i "$tmp/traj.tkb" --throw 0 -q -o "$tmp/sim.csv" 2>"$tmp/sim.err"
  rc=$?
  [ $rc -eq 0 ] || [ $rc -eq 1 ] || fail "FR3 throw-sim without --robot: exit $rc, $(cat "$tmp/sim.err")"
fi
# without --robot throw-traj takes the FR3 from the THROWSET: the same trajectories; the Panda refused
"$bin/throw-traj" -i "$tmp/throws.tkb" -q -o "$tmp/traj_auto.tkb" 2>"$tmp/traj_auto.err"
rc=$?
[ $rc -eq $traj_rc ] && cmp -s "$tmp/traj.err" "$tmp/traj_auto.err" ||
  fail "FR3 throw-traj without --robot: exit $rc, $(head -c 300 "$tmp/traj_auto.err"); with it: exit $traj_rc"
if [ $traj_rc -eq 0 ]; then
  "$bin/tk-dump" "$tmp/traj.tkb" pieces >"$tmp/p1.csv"
  "$bin/tk-dump" "$tmp/traj_auto.tkb" pieces >"$tmp/p2.csv"
  cmp -s "$tmp/p1.csv" "$tmp/p2.csv" || fail "FR3 throw-traj: the robot from the THROWSET gives other trajectories"
fi
"$bin/throw-traj" --robot panda -i "$tmp/throws.tkb" -q -o "$tmp/traj_p.tkb" 2>"$tmp/err"
rc=$?
[ $rc -eq 3 ] && grep -q 'SHA-256' "$tmp/err" || fail "throw-traj, the Panda with an FR3 THROWSET: exit $rc, $(cat "$tmp/err")"
# without --robot the query takes the robot the hedgehog was built for: the same rows as with it
"$bin/hedgehog-query" --hedgehog "$tmp/fr3.tkb" --brt "$tmp/brt.tkb" --targets "$tmp/targets.txt" -q \
  -o "$tmp/throws_auto.csv" || fail "FR3 hedgehog-query without --robot found no throw"
cmp -s "$tmp/throws.csv" "$tmp/throws_auto.csv" || fail "FR3 hedgehog-query: the robot from the hedgehog gives other rows"
"$bin/hedgehog-query" --robot panda --hedgehog "$tmp/fr3.tkb" --brt "$tmp/brt.tkb" --target 1,0.4,0 -q >/dev/null 2>"$tmp/err"
rc=$?
[ $rc -eq 3 ] && grep -q 'SHA-256' "$tmp/err" || fail "the Panda with an FR3 hedgehog: exit $rc, $(cat "$tmp/err")"
"$bin/hedgehog-query" --base panda_link0 --tip panda_grasptarget --hedgehog "$tmp/fr3.tkb" --brt "$tmp/brt.tkb" \
  --target 1,0.4,0 -q >/dev/null 2>"$tmp/err"
rc=$?
[ $rc -eq 3 ] && grep -q "unknown link 'panda_link0'" "$tmp/err" || fail "the Panda's chain with an FR3 hedgehog: exit $rc, $(cat "$tmp/err")"

[ $fails -eq 0 ] || { echo "$fails failure(s)"; exit 1; }
echo "cli_fr3_pipeline: OK (FR3 vmax max $fr3_max m/s, Panda $panda_max m/s, $rows FR3 flips, $reached of 6 FR3 query targets)"
