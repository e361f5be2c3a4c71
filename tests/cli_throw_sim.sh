#!/usr/bin/env bash
# throw-sim CLI: a planned throw (its target where the planner's point-mass flight lands it, a
# THROWSET row -> throw-traj -> TRAJECTORY) lands in its box; at 0.9 x the release speed it
# misses (exit 1); CSV header, JSON Lines, --trace, --trials with jitter (reproducible per seed);
# bad inputs: another robot's trajectory, a trajectory outside the joint limits, a box on the
# robot base, bad contact values -- one line and their exit statuses. A bottle flip from flip-solve
# (FLIPSET -> throw-traj -> throw-sim --flipset) stands upright; a FLIPSET that does not match the
# trajectories, or ball-scene options with --flipset, are refused.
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
  "$BIN/throw-sim" "$@" >"$T/out" 2>"$T/err"
  local got=$?
  [ "$got" -eq "$want" ] || fail "throw-sim $* exited $got, want $want ($(head -c 300 "$T/err"))"
}
one_line() {  # one_line WHAT EXPECTED_SUBSTRING
  [ "$(wc -l <"$T/err")" -eq 1 ] || fail "$1: stderr is not one line: $(cat "$T/err")"
  grep -q '^throw-sim: ' "$T/err" || fail "$1: stderr '$(cat "$T/err")' does not start with 'throw-sim: '"
  grep -qF -- "$2" "$T/err" || fail "$1: stderr '$(cat "$T/err")' lacks '$2'"
}
col() {  # col FILE NAME: the column NAME of the first data row
  awk -F, -v n="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == n) c = i; next } NR == 2 { print $c }' "$1"
}
export THROWKIT_SHARE=$SHARE
# a release state whose ball leaves the opening hand at once (test_sim's planned throw), planned
# with the joint limits only: 2.2 m/s, 0.94 m of flight
Q="0.1606 0.1445 0 -1.1045 0 2.6144 -0.2835"
DQ="0.6716 -1.9533 0 1.6669 0 0.6433 0"
qc=$(echo $Q | tr ' ' ,)
dqc=$(echo $DQ | tr ' ' ,)

# The planned release state (plan_* columns) from a first run into some box, then the target:
# where that state's parabola comes down 0.3 m below the release height.
"$BIN/throw-traj" --q "$qc" --dq "$dqc" --no-cartesian-limit -o "$T/t0.tkb" -q || fail "throw-traj --q"
"$BIN/throw-sim" -i "$T/t0.tkb" --target 1.5,0,0 -o "$T/p.csv" -q --timestep 0.01 2>/dev/null  # exit 1: a miss
target=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next }
  NR == 2 { x = $h["plan_x"]; y = $h["plan_y"]; z = $h["plan_z"]; vx = $h["plan_vx"]; vy = $h["plan_vy"]; vz = $h["plan_vz"]
            g = 9.81; t = (vz + sqrt(vz * vz + 2 * g * 0.3)) / g
            printf "%.9f %.9f %.9f", x + vx * t, y + vy * t, z - 0.3 }' "$T/p.csv")
[ -n "$target" ] || fail "no planned release state in $(head -c 300 "$T/p.csv")"
echo "$Q $DQ $target" | "$BIN/make_throwset" "$T/ts.tkb" || fail "make_throwset"
# this box stands where the arm starts: throw-traj refuses the row naming the two bodies; planned
# without the scene, MuJoCo sees the contact (below)
"$BIN/throw-traj" -i "$T/ts.tkb" --no-cartesian-limit -o "$T/refused.tkb" 2>"$T/err"
[ $? -eq 1 ] && grep -q "row 0: the arm's panda_link[0-9]#[0-9] within 0.02 m of box_wall_[xy][pn] at t = 0 s" "$T/err" ||
  fail "throw-traj into a box on the start pose: $(cat "$T/err")"
"$BIN/throw-traj" -i "$T/ts.tkb" --no-cartesian-limit --no-scene -o "$T/traj.tkb" -q || fail "throw-traj -i"

# Into its box.
run 0 -i "$T/traj.tkb" -o "$T/s.csv" --trace "$T/trace.csv"
want="throw,row,trial,target_x,target_y,target_z,t_command,t_open,t_release_plan,t_release,release_lag,x,y,z,plan_x,plan_y,plan_z,vx,vy,vz,plan_vx,plan_vy,plan_vz,plan_dir_tcp_x,plan_dir_tcp_y,plan_dir_tcp_z,finger_axis_z,speed_ratio,angle_err_deg,wx,wy,wz,plan_wx,plan_wy,plan_wz,cross_x,cross_y,land_error,first_hit,rest_x,rest_y,rest_z,settled,in_box,breach,hit_arm,tilt_deg,upright,t_end,steps,arm_contact,arm_contact_t,arm_contact_geom1,arm_contact_geom2"
[ "$(head -1 "$T/s.csv")" = "$want" ] || fail "CSV header: $(head -1 "$T/s.csv")"
[ "$(col "$T/s.csv" in_box)" = 1 ] || fail "planned throw not in its box: $(cat "$T/s.csv")"
# this box stands where the arm starts (the throw goes back over the robot): MuJoCo sees the
# contact at t = 0, between the planner's link capsule and the wall
[ "$(col "$T/s.csv" arm_contact)" = 1 ] && [ "$(col "$T/s.csv" arm_contact_t)" = 0 ] &&
  [[ "$(col "$T/s.csv" arm_contact_geom1)" == panda_link*"#"* ]] && [[ "$(col "$T/s.csv" arm_contact_geom2)" == box_wall_* ]] ||
  fail "box on the start pose: no arm contact reported: $(cut -d, -f51- "$T/s.csv")"
grep -q 'the arm touched the scenery or itself' "$T/err" || fail "arm contact summary: $(cat "$T/err")"
# the first run's box, far away: no contact
[ "$(col "$T/p.csv" arm_contact)" = 0 ] || fail "a box far away: arm contact $(cut -d, -f51- "$T/p.csv")"
awk -v e="$(col "$T/s.csv" land_error)" 'BEGIN { exit !(e < 0.01) }' || fail "landing error $(col "$T/s.csv" land_error) m"
grep -q '1 of 1 trials in the box' "$T/err" || fail "summary: $(cat "$T/err")"
[ "$(head -1 "$T/trace.csv")" = "throw,trial,t,x,y,z,vx,vy,vz,held,plan_x,plan_y,plan_z" ] || fail "trace header"
[ "$(wc -l <"$T/trace.csv")" -gt 500 ] || fail "trace has $(wc -l <"$T/trace.csv") lines"
# SIMRESULT: the same rows as numbers, with the settings
run 0 -i "$T/traj.tkb" -o "$T/s.tkb" -q --friction 0.8,0.005,0.0001
"$BIN/tk-info" "$T/s.tkb" >"$T/info" 2>&1 || fail "tk-info s.tkb: $(cat "$T/info")"
grep -q SIMRESULT "$T/info" || fail "s.tkb is not a SIMRESULT: $(head -3 "$T/info")"
for k in robot_sha256 trajectory_sha256 timestep friction solref; do grep -q "$k" "$T/info" || fail "s.tkb: no metadata $k"; done
grep -q '0.8,0.005,0.0001' "$T/info" || fail "s.tkb: friction not recorded"
"$BIN/tk-dump" "$T/s.tkb" results --csv >"$T/d.csv" || fail "tk-dump results"
[ "$(head -1 "$T/d.csv")" = "$want" ] || fail "SIMRESULT columns: $(head -1 "$T/d.csv")"
[ "$(col "$T/d.csv" first_hit)" = 1 ] || fail "SIMRESULT first_hit code: $(col "$T/d.csv" first_hit)"
# JSON Lines
run 0 -i "$T/traj.tkb" --format jsonl -q
head -1 "$T/out" | grep -q '^{"throw":0,"row":0,"trial":0,' || fail "jsonl: $(head -c 200 "$T/out")"
grep -q '"in_box":1' "$T/out" || fail "jsonl in_box: $(head -c 300 "$T/out")"

# 0.9 x the release speed: short of the box, exit 1 (no trial in the box), rows still written.
run 1 -i "$T/traj.tkb" --speed-scale 0.9 -o "$T/slow.csv" -q
[ "$(col "$T/slow.csv" in_box)" = 0 ] || fail "0.9 x speed still in the box"

# Trials: reproducible per seed, another seed differs.
run 0 -i "$T/traj.tkb" --trials 3 --release-jitter 0.005 --seed 3 -o "$T/a.csv"
grep -q 'throw 0 (row 0): .* of 3 trials in the box' "$T/err" || fail "per-throw rate: $(cat "$T/err")"
"$BIN/throw-sim" -i "$T/traj.tkb" --trials 3 --release-jitter 0.005 --seed 3 -o "$T/b.csv" -q --threads 2
cmp -s "$T/a.csv" "$T/b.csv" || fail "same seed, other thread count: different rows"
"$BIN/throw-sim" -i "$T/traj.tkb" --trials 3 --release-jitter 0.005 --seed 4 -o "$T/c.csv" -q
cmp -s "$T/a.csv" "$T/c.csv" && fail "another seed: the same rows"

# --throw K alone gives the same rows (index, trials) as throw K within the whole file.
t2=$(echo "$target" | awk '{ printf "%.9f %.9f %.9f", $1 + 0.05, $2, $3 }')
printf '%s\n%s\n' "$Q $DQ $target" "$Q $DQ $t2" | "$BIN/make_throwset" "$T/ts2.tkb" || fail "make_throwset 2"
"$BIN/throw-traj" -i "$T/ts2.tkb" --no-cartesian-limit --no-scene -o "$T/traj2.tkb" -q || fail "throw-traj -i ts2"
"$BIN/throw-sim" -i "$T/traj2.tkb" --trials 2 --release-jitter 0.005 -q >"$T/all2.csv" || fail "throw-sim two throws"
"$BIN/throw-sim" -i "$T/traj2.tkb" --trials 2 --release-jitter 0.005 -q --throw 1 >"$T/one2.csv" || fail "throw-sim --throw 1"
[ "$(awk -F, '$1 == 1' "$T/all2.csv")" = "$(tail -n +2 "$T/one2.csv")" ] || fail "--throw 1 differs from throw 1 of the file"
[ "$(tail -n +2 "$T/one2.csv" | wc -l)" -eq 2 ] || fail "--throw 1: $(cat "$T/one2.csv")"

# Bad inputs.
sed 's/panda_joint1"/panda_joint1" /' "$SHARE/robots/panda.urdf" >"$T/other.urdf"
run 3 -i "$T/traj.tkb" --robot "$T/other.urdf" --limits "$SHARE/robots/panda.limits"
one_line "other robot" "$T/other.urdf: SHA-256"
# (a trajectory outside the joint limits of the same URDF: test_sim, the file cannot be forged here)
run 2 -i "$T/traj.tkb" --target 0.05,0,0
one_line "box on the base" "--box-size: box of outer size"
grep -q 'intersects the pedestal' "$T/err" || fail "box on base: $(cat "$T/err")"
# In a batch, a throw whose own box cannot stand is skipped with its reason; the others run.
{ echo "$Q $DQ $target"; echo "$Q $DQ 0.05 0 0"; } | "$BIN/make_throwset" "$T/ts2.tkb" || fail "make_throwset 2"
"$BIN/throw-traj" -i "$T/ts2.tkb" --no-cartesian-limit --no-scene -o "$T/traj2.tkb" -q || fail "throw-traj -i ts2"
run 0 -i "$T/traj2.tkb" -o "$T/s2.csv"
grep -q '^throw-sim: throw 1 (row 1): skipped: box of outer size 0.29 x 0.29 m at target (0.05, 0, 0) intersects the pedestal' "$T/err" ||
  fail "skipped throw: $(cat "$T/err")"
grep -q '1 of 1 trials in the box .*, 1 throws skipped (box refused)' "$T/err" || fail "skip summary: $(tail -1 "$T/err")"
[ "$(cut -d, -f1 "$T/s2.csv" | sed 1d | tr '\n' ' ')" = "0 " ] || fail "skipped throw has rows: $(cut -d, -f1 "$T/s2.csv")"
run 1 -i "$T/traj2.tkb" --throw 1 -q -o "$T/s3.csv"
one_line "every box refused" "nothing simulated: every throw's box was refused (1), the first: box of outer size"
[ "$(wc -l <"$T/s3.csv")" -eq 1 ] || fail "every box refused: want the header alone, got $(cat "$T/s3.csv")"
run 2 -i "$T/traj.tkb" --ground-z 0.1
one_line "ground above the base" "--ground-z: ground height must not be above the robot base"
run 2 -i "$T/traj.tkb" --ground-z -0.1 --target 1,0,0
one_line "ground above the floor" "--ground-z: box of outer size 0.29 x 0.29 m at target (1, 0, 0) reaches below the ground"
run 2 -i "$T/traj.tkb" --box-wall 0
one_line "no wall" "--box-wall: box wall thickness must be > 0 [m], got 0"
run 2 -i "$T/traj.tkb" --box-floor -1
one_line "no floor" "--box-floor: box floor thickness must be > 0 [m], got -1"
run 2 -i "$T/traj.tkb" --timestep 0
one_line "timestep" "--timestep: time step must be in [1e-5, 0.01] [s], got 0"
run 2 -i "$T/traj.tkb" --solref 0.02
one_line "solref" "--solref: "
run 2 -i "$T/traj.tkb" --radius 0.05
one_line "radius" "--radius: object radius must be < the gripper's opening"
run 2 -i "$T/traj.tkb" --trials 0
run 2 -i "$T/traj.tkb" --throw 5
one_line "throw index" "--throw: throw 5 is past the last throw (1 throws)"
run 3 -i "$T/t0.tkb"
one_line "no target" "has no target"
run 3 -i "$T/ts.tkb"
run 2
one_line "no input" "give the trajectory file with -i FILE"

# A bottle flip of the report's grid (joint limits only, as the report simulated its flips).
FQ=0,-1.5628,0,-2.2718,0,2.8825,0.785398
"$BIN/flip-solve" --q "$FQ" --no-cartesian-limit --flipset "$T/f.tkb" -q >/dev/null 2>&1 || fail "flip-solve"
"$BIN/throw-traj" -i "$T/f.tkb" --no-cartesian-limit -o "$T/ftraj.tkb" -q || fail "throw-traj FLIPSET"
run 0 -i "$T/ftraj.tkb" --flipset "$T/f.tkb" -o "$T/f.csv"
[ "$(col "$T/f.csv" upright)" = 1 ] || fail "the flip does not stand: $(cat "$T/f.csv")"
[ "$(col "$T/f.csv" first_hit)" = ground ] || fail "the flip's first contact: $(col "$T/f.csv" first_hit)"
awk -v e="$(col "$T/f.csv" land_error)" 'BEGIN { exit !(e < 0.01) }' || fail "flip landing error $(col "$T/f.csv" land_error) m"
grep -q '1 of 1 trials upright' "$T/err" || fail "flip summary: $(cat "$T/err")"
[ -z "$(col "$T/s.csv" upright)" ] || fail "a ball row has an upright value"
run 2 -i "$T/ftraj.tkb" --flipset "$T/f.tkb" --box-size 0.3,0.3,0.1
one_line "--flipset with --box-size" "--box-size: a bottle flip (--flipset) has no box"
run 2 -i "$T/traj.tkb" --upright-tol 5deg
one_line "--upright-tol without a flip" "only a bottle flip (--flipset)"
run 3 -i "$T/ftraj.tkb" --flipset "$T/ts.tkb"
one_line "--flipset of a THROWSET" "need a FLIPSET file"
"$BIN/flip-solve" --q 0,-1.5628,0,-2.4718,0,3.3825,0.785398 --no-cartesian-limit --flipset "$T/f2.tkb" -q >/dev/null 2>&1 ||
  fail "flip-solve 2"
run 3 -i "$T/ftraj.tkb" --flipset "$T/f2.tkb"
one_line "another FLIPSET" "it was not planned from this FLIPSET"
run 3 -i "$T/ftraj.tkb" --flipset "$T/missing.tkb"
one_line "missing FLIPSET" "missing.tkb"
head -c 1000 "$T/f.tkb" >"$T/ftrunc.tkb"
run 3 -i "$T/ftraj.tkb" --flipset "$T/ftrunc.tkb"
one_line "truncated FLIPSET" "truncated"
run 2 -i "$T/ftraj.tkb" --flipset "$T/f.tkb" -o "$T/f.tkb"
one_line "-o over the FLIPSET" "is the --flipset input"

[ "$fails" -eq 0 ] && echo "cli_throw_sim: all checks passed"
exit $((fails > 0))
