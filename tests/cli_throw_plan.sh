#!/usr/bin/env bash
# throw-plan CLI: the rows (columns, statuses, comma-free reasons), the TRAJECTORY it writes with
# the scene recorded and throw-sim on it with nothing else (in the box, no arm contact), the
# THROWSET and samples, an independent check of the samples (scripts/check_samples.py: FK from the
# URDF in NumPy, every joint and Cartesian limit, the arm's axes against the mount and the ground),
# identical results for any thread count, obstacles from a scene file, and the exit statuses of
# bad values and files.
set -u
BIN=$1
SHARE=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
run() {
  local want=$1
  shift
  "$BIN/throw-plan" "$@" >"$T/out" 2>"$T/err"
  local got=$?
  [ "$got" -eq "$want" ] || fail "throw-plan $* exited $got, want $want ($(head -c 300 "$T/err"))"
}
one_line() {  # one_line WHAT EXPECTED_START
  [ "$(wc -l <"$T/err")" -eq 1 ] || fail "$1: stderr is not one line: $(cat "$T/err")"
  grep -q "^throw-plan: $2" "$T/err" || fail "$1: stderr '$(cat "$T/err")', want 'throw-plan: $2...'"
}
col() {  # col FILE NAME ROW: column NAME of data row ROW (1-based)
  awk -F, -v n="$2" -v r="$3" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == n) c = i; next } NR == r + 1 { print $c }' "$1"
}
export THROWKIT_SHARE=$SHARE
"$BIN/brt-gen" -q -o "$T/brt.tkb" || fail "brt-gen"
"$BIN/hedgehog-build" -q -o "$T/hh.tkb" || fail "hedgehog-build"
H=(--hedgehog "$T/hh.tkb" --brt "$T/brt.tkb")

# Three boxes: one to plan, one on the pedestal (invalid), one out of reach.
printf '1 0.4 0\n0.1 0 -0.2\n6 0 0\n0.8 -0.6 -0.5\n' >"$T/targets.txt"
run 0 "${H[@]}" --targets "$T/targets.txt" -o "$T/plan.tkb" --throwset "$T/ts.tkb" --samples "$T/s.csv"
cp "$T/out" "$T/rows.csv"
want="target_x,target_y,target_z,status,reason,n_tried,rank,q1,q2,q3,q4,q5,q6,q7,dq1,dq2,dq3,dq4,dq5,dq6,dq7,ddq1,ddq2,ddq3,ddq4,ddq5,ddq6,ddq7,t_release,approach,braking,clearance,ball_clearance"
[ "$(head -1 "$T/rows.csv")" = "$want" ] || fail "header: $(head -1 "$T/rows.csv")"
[ "$(col "$T/rows.csv" status 1)" = ok ] || fail "box 1: $(sed -n 2p "$T/rows.csv")"
[ "$(col "$T/rows.csv" status 2)" = invalid ] || fail "box on the pedestal: $(sed -n 3p "$T/rows.csv")"
grep -q 'intersects the pedestal' "$T/rows.csv" || fail "box on the pedestal: no reason"
[ "$(col "$T/rows.csv" status 3)" = unreachable ] || fail "box out of reach: $(sed -n 4p "$T/rows.csv")"
[ "$(awk -F, 'NR > 1 { print NF }' "$T/rows.csv" | sort -u)" = 33 ] || fail "rows split into other than 33 fields (a comma in a reason?)"
awk -v t="$(col "$T/rows.csv" t_release 1)" 'BEGIN { r = t * 1000; exit !(r - int(r + 0.5) < 1e-9 && int(r + 0.5) - r < 1e-9) }' ||
  fail "release $(col "$T/rows.csv" t_release 1) s is not on a 1 kHz tick"
c1=$(col "$T/rows.csv" clearance 1)
awk -v c="$c1" 'BEGIN { exit !(c >= 0.02) }' || fail "reported clearance $c1 m below 0.02 m"
grep -q 'targets planned' "$T/err" || fail "no summary: $(cat "$T/err")"
"$BIN/tk-info" --get tool "$T/plan.tkb" | grep -qx throw-plan || fail "plan.tkb: tool"
"$BIN/tk-info" --get mount "$T/plan.tkb" | grep -qx pedestal || fail "plan.tkb: no mount recorded"
"$BIN/tk-info" --get ground_z "$T/plan.tkb" >/dev/null || fail "plan.tkb: no ground recorded"
"$BIN/tk-info" --get tool "$T/ts.tkb" | grep -qx throw-plan || fail "ts.tkb: tool"

# The release acceleration (a box whose throw needs one, for the hand to fall back from the ball):
# the THROWSET holds the row's ddq, throw-traj plans to that state from it and its release sample
# has that acceleration.
run 0 "${H[@]}" --target=-1.4,-0.6,-1.1 --throwset "$T/ts2.tkb" -q
cp "$T/out" "$T/rows2.csv"
awk -F, 'NR == 2 { for (i = 22; i <= 28; i++) if ($i + 0 != 0) nz = 1 } END { exit !nz }' "$T/rows2.csv" ||
  fail "no release acceleration where one is needed: $(sed -n 2p "$T/rows2.csv")"
"$BIN/tk-dump" "$T/ts2.tkb" throws >"$T/ts.csv" || fail "tk-dump ts2.tkb"
for i in 1 2 3 4 5 6 7; do
  a=$(col "$T/rows2.csv" ddq$i 1) b=$(col "$T/ts.csv" ddq$i 1)
  awk -v a="$a" -v b="$b" 'BEGIN { d = a - b; exit !(a != "" && b != "" && d < 1e-12 && d > -1e-12) }' ||
    fail "ddq$i: rows $a, THROWSET $b"
done
"$BIN/throw-traj" -i "$T/ts2.tkb" --row 0 --roll keep --samples "$T/tt.csv" -q 2>"$T/tt.err" || fail "throw-traj on the THROWSET: $(cat "$T/tt.err")"
for i in 1 2 3 4 5 6 7; do
  a=$(col "$T/rows2.csv" ddq$i 1)
  b=$(awk -F, -v n="ddq$i" 'NR == 1 { for (k = 1; k <= NF; k++) { if ($k == n) c = k; if ($k == "phase") p = k }; next } $p == "release" { print $c; exit }' "$T/tt.csv")
  awk -v a="$a" -v b="$b" 'BEGIN { d = a - b; exit !(b != "" && d < 1e-6 && d > -1e-6) }' ||
    fail "throw-traj's release sample: ddq$i $b, want $a"
done

# throw-sim needs nothing else: the recorded scene, in the box, the arm touching nothing.
"$BIN/throw-sim" -i "$T/plan.tkb" -o "$T/sim.csv" 2>"$T/sim.err" || fail "throw-sim on the plan: $(cat "$T/sim.err")"
grep -q 'the scene recorded in' "$T/sim.err" || fail "throw-sim did not use the recorded scene: $(cat "$T/sim.err")"
for r in 1 2; do
  [ "$(col "$T/sim.csv" in_box $r)" = 1 ] || fail "sim row $r not in the box"
  [ "$(col "$T/sim.csv" arm_contact $r)" = 0 ] || fail "sim row $r: arm contact $(col "$T/sim.csv" arm_contact_geom1 $r)"
done

# The samples, checked by an independent path.
if /usr/bin/python3 -c 'import numpy' 2>/dev/null; then
  g=$("$BIN/tk-info" --get ground_z "$T/plan.tkb")
  /usr/bin/python3 "$SHARE/../scripts/check_samples.py" "$T/s.csv" "$SHARE/robots/panda.urdf" "$SHARE/robots/panda.limits" \
    panda_link0 panda_grasptarget "$g" 0.5 0.5 >"$T/check" || fail "independent check: $(cat "$T/check")"
  grep -q '^check_samples: 2 passed, 0 failed$' "$T/check" || fail "independent check: $(cat "$T/check")"
else
  echo "cli_throw_plan: NumPy missing, the independent sample check skipped"
fi

# Identical rows for any thread count; JSON Lines with the same fields.
run 0 "${H[@]}" --targets "$T/targets.txt" --threads 1 -q
cmp -s "$T/out" "$T/rows.csv" || fail "--threads 1 gives other rows"
run 0 "${H[@]}" --targets "$T/targets.txt" --format jsonl -q
[ "$(wc -l <"$T/out")" -eq 4 ] || fail "jsonl: $(wc -l <"$T/out") lines"
grep -q '"status":"ok"' "$T/out" || fail "jsonl: no ok row"

# An obstacle where the first plan's arm passes: another plan, or none, never the same one.
printf '# a slab over the box\n1 0.4 0.3 0.6 0.6 0.05 lid\n' >"$T/scene.txt"
run 0 "${H[@]}" --target 1,0.4,0 --target 0.8,-0.6,-0.5 --scene "$T/scene.txt" -q
[ "$(col "$T/out" status 1)" != ok ] || [ "$(col "$T/out" q1 1)" != "$(col "$T/rows.csv" q1 1)" ] ||
  fail "a lid over the box changed nothing"

# An obstacle away from the throw: recorded in the plan, built by throw-sim (its geom in the
# SIMRESULT's list), the throw still lands.
printf -- '-1 -1 0.5 0.25 0.25 1 post\n' >"$T/post.txt"
run 0 "${H[@]}" --target 1,0.4,0 --scene "$T/post.txt" -o "$T/post.tkb" -q
"$BIN/tk-info" --get obstacle_boxes "$T/post.tkb" | grep -qx 'post:-1,-1,0.5,0.25,0.25,1' || fail "obstacle not recorded: $("$BIN/tk-info" --get obstacle_boxes "$T/post.tkb")"
"$BIN/throw-sim" -i "$T/post.tkb" -o "$T/post_sim.tkb" -q || fail "throw-sim with an obstacle"
"$BIN/tk-info" --get geoms "$T/post_sim.tkb" | tr , '\n' | grep -qx obstacle_post || fail "throw-sim did not build the obstacle"

# A collision file: its shapes replace Franka's, recorded, and built by throw-sim under their names.
printf 'panda_link4 capsule 0 0 -0.06 0 0 0.06 0.07\npanda_link6 sphere 0 0 0 0.06\n' >"$T/arm.collision"
run 0 "${H[@]}" --target 1,0.4,0 --collision "$T/arm.collision" -o "$T/coll.tkb" -q
"$BIN/tk-info" --get collision "$T/coll.tkb" | grep -q 'arm.collision$' || fail "collision file not recorded"
"$BIN/throw-sim" -i "$T/coll.tkb" -o "$T/coll_sim.tkb" -q || fail "throw-sim with a collision file"
"$BIN/tk-info" --get geoms "$T/coll_sim.tkb" | tr , '\n' | grep -qx 'panda_link4#0' || fail "throw-sim did not build the file's shapes"
printf 'panda_link4 capsule 0 0 0 1\n' >"$T/bad.collision"
run 3 "${H[@]}" --target 1,0.4,0 --collision "$T/bad.collision"
one_line "collision file" ".*bad.collision: line 1"

# --limit-scale: a plan below the hedgehog's scale warns once (its speeds exceed the plan's) and
# records its scale in the TRAJECTORY and the THROWSET; a hedgehog built at 0.8 records it, and a
# plan with it runs at the smaller scale, kind by kind.
run 0 "${H[@]}" --target 1,0.4,0 --limit-scale 0.8 -o "$T/p08.tkb" --throwset "$T/p08_ts.tkb" --samples "$T/p08.csv"
[ "$(grep -c 'warning: .*hh.tkb was built at limit scale 1, its speeds exceed this run.s 0.8' "$T/err")" -eq 1 ] ||
  fail "plan at 0.8 with a hedgehog at 1: no one-line warning: $(cat "$T/err")"
[ "$("$BIN/tk-info" --get limit_scale "$T/p08.tkb")" = 0.8 ] || fail "plan at 0.8: TRAJECTORY limit_scale"
[ "$("$BIN/tk-info" --get limit_scale "$T/p08_ts.tkb")" = 0.8 ] || fail "plan at 0.8: THROWSET limit_scale"
awk -F, 'BEGIN { split("2.175 2.175 2.175 2.175 2.61 2.61 2.61", V, " "); split("15 7.5 10 12.5 15 20 20", A, " ") }
  NR == 1 { next }
  { for (i = 1; i <= 7; i++) {
      v = $(9 + i); a = $(16 + i); if (v < 0) v = -v; if (a < 0) a = -a
      if (v > 0.8 * V[i] * (1 + 1e-9) || a > 0.8 * A[i] * (1 + 1e-9)) { print "joint " i " at t " $2 ": " v ", " a; exit 1 } } }' \
  "$T/p08.csv" >"$T/chk" || fail "plan at 0.8: samples above 0.8 of the limits: $(cat "$T/chk")"
"$BIN/tk-info" --get limit_scale "$T/plan.tkb" >/dev/null 2>&1 && fail "plan at 1: limit_scale recorded (absent = 1)"
"$BIN/hedgehog-build" -q --limit-scale 0.8 -o "$T/hh08.tkb" || fail "hedgehog-build --limit-scale 0.8"
[ "$("$BIN/tk-info" --get limit_scale "$T/hh08.tkb")" = 0.8 ] || fail "hedgehog at 0.8: limit_scale"
awk -v a="$("$BIN/tk-info" --get cap "$T/hh08.tkb")" 'BEGIN { exit !(a > 1.359 && a < 1.361) }' ||
  fail "hedgehog at 0.8: cap $("$BIN/tk-info" --get cap "$T/hh08.tkb"), want 0.8 x 1.7"
run 0 --hedgehog "$T/hh08.tkb" --brt "$T/brt.tkb" --target 1,0.4,0 -o "$T/h08.tkb"
! grep -q warning "$T/err" || fail "plan at 1 with a hedgehog at 0.8 warns: $(cat "$T/err")"
[ "$("$BIN/tk-info" --get limit_scale "$T/h08.tkb")" = 0.8 ] || fail "plan with a hedgehog at 0.8: not at its scale"
run 0 --hedgehog "$T/hh08.tkb" --brt "$T/brt.tkb" --target 1,0.4,0 -o "$T/h08j.tkb" --limit-scale jerk=0.5
[ "$("$BIN/tk-info" --get limit_scale "$T/h08j.tkb")" = "velocity=0.8,acceleration=0.8,jerk=0.5,cartesian=1" ] ||
  fail "plan jerk=0.5 with a hedgehog at 0.8: $("$BIN/tk-info" --get limit_scale "$T/h08j.tkb")"
! grep -q warning "$T/err" || fail "jerk=0.5 with a hedgehog at 0.8 warns: $(cat "$T/err")"
for bad in 0 -1 1.01 nan velocity=2 speed=0.5; do
  run 2 "${H[@]}" --target 1,0.4,0 --limit-scale "$bad"
  one_line "--limit-scale $bad" "--limit-scale: "
done
"$BIN/throw-plan" --help | grep -q -- '--limit-scale S' || fail "--help has no --limit-scale"

# Nothing planned: exit 1, the rows still written, no TRAJECTORY.
run 1 "${H[@]}" --target 6,0,0 -o "$T/none.tkb"
[ ! -e "$T/none.tkb" ] || fail "exit 1 left a TRAJECTORY"
grep -q ',unreachable,' "$T/out" || fail "exit 1: no unreachable row"

# Bad values (exit 2) and files (exit 3).
run 2 "${H[@]}" --target 1,nan,0
one_line "NaN target" "--target"
run 2 "${H[@]}" --target 1e9,0,0
one_line "absurd target" "--target: a coordinate beyond 1 km"
run 2 "${H[@]}" --target 1,0.4,0 --clearance -1
one_line "clearance" "--clearance"
run 2 "${H[@]}" --target 1,0.4,0 --select fastest
one_line "select" "--select"
run 2 "${H[@]}" --target 1,0.4,0 --release-accel maybe
one_line "release-accel" "--release-accel: 'maybe' is not one of condition, full, off"
run 2 "${H[@]}" --target 1,0.4,0 --table-size 1,1
one_line "table size without a table" "--table-size: needs --mount table"
printf '1 0 0 0.1 0.1\n' >"$T/bad_scene.txt"
run 3 "${H[@]}" --target 1,0.4,0 --scene "$T/bad_scene.txt"
one_line "scene file" ".*bad_scene.txt: line 1"
printf '0 0 0.2 1 1 1 swallow\n' >"$T/big_scene.txt"
run 2 "${H[@]}" --target 1,0.4,0 --scene "$T/big_scene.txt"
one_line "an obstacle on the base" "--scene: obstacle 'swallow' swallows the robot base"
run 3 "${H[@]}" --target 1,0.4,0 --robot fr3
one_line "another robot" ".*SHA-256"
run 3 --hedgehog "$T/brt.tkb" --brt "$T/brt.tkb" --target 1,0.4,0
one_line "a BRT as hedgehog" ""
run 2 "${H[@]}" --target 1,0.4,0 --start 0,0,0,0,0,0,0
one_line "start outside the limits" ""
run 2 "${H[@]}" --target 1,0.4,0 --start 0,1.5,0,-2.5,0,3.5,0
one_line "start against the pedestal" "--start: the start pose puts panda_link6#0 within 0.02 m of pedestal"

[ $fails -eq 0 ] || { echo "$fails failure(s)"; exit 1; }
echo "cli_throw_plan: OK"
