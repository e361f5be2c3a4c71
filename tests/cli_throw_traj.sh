#!/usr/bin/env bash
# throw-traj CLI: one release state and a THROWSET batch, the TRAJECTORY file and the CSV (header,
# release on a sample with the exact release state, at rest at the end, gripper lead), --select
# duration, a batch going on past a failing row, and the exit statuses of bad values and files.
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
  "$BIN/throw-traj" "$@" >"$T/out" 2>"$T/err"
  local got=$?
  [ "$got" -eq "$want" ] || fail "throw-traj $* exited $got, want $want ($(head -c 300 "$T/err"))"
}
one_line_error() {  # one_line_error WHAT EXPECTED_MESSAGE
  [ "$(wc -l <"$T/err")" -eq 1 ] || fail "$1: stderr is not one line: $(cat "$T/err")"
  [ "$(cat "$T/err")" = "throw-traj: $2" ] || fail "$1: stderr '$(cat "$T/err")', want 'throw-traj: $2'"
  [ ! -s "$T/out" ] || fail "$1: wrote to stdout"
}
export THROWKIT_SHARE=$SHARE
Q=0,0.2,0,-1.8,0,2.0,0.8
DQ=0,1.2,0,1.0,0,0.5,0

# One release state: file + CSV.
run 0 --q $Q --dq $DQ -o "$T/t.tkb" --csv "$T/t.csv" --release-delay 0.03
[ ! -s "$T/out" ] || fail "single: wrote to stdout"
grep -q 'row 0: approach' "$T/err" || fail "single: no summary line"
"$BIN/tk-info" "$T/t.tkb" >"$T/info" 2>&1 || fail "tk-info t.tkb"
grep -q 'TRAJECTORY' "$T/info" || fail "t.tkb is not a TRAJECTORY file: $(head -3 "$T/info")"
for k in robot_sha256 limits_sha256 rate command; do grep -q "$k" "$T/info" || fail "t.tkb: no metadata $k"; done
want="throw,t,q1,q2,q3,q4,q5,q6,q7,dq1,dq2,dq3,dq4,dq5,dq6,dq7,ddq1,ddq2,ddq3,ddq4,ddq5,ddq6,ddq7,gripper,phase"
[ "$(head -1 "$T/t.csv")" = "$want" ] || fail "CSV header: $(head -1 "$T/t.csv")"
# exactly one release sample, on the 1 kHz grid, with the release state; the gripper command 30
# samples before; every sample 1 ms apart; at rest at the end
awk -F, -v q="$Q" -v dq="$DQ" '
  NR == 1 { next }
  { n++; if (n > 1 && ($2 - prev > 0.0010000001 || $2 - prev < 0.0009999999)) { print "step at " $2; bad = 1 } prev = $2 }
  $24 == 1 && first_open == "" { first_open = n }
  $25 == "release" {
    rel++; rel_n = n
    split(q, Q, ","); split(dq, D, ",")
    for (i = 1; i <= 7; i++) {
      if ((($(2 + i) - Q[i])^2) > 1e-18) { print "q" i " " $(2 + i); bad = 1 }
      if ((($(9 + i) - D[i])^2) > 1e-18) { print "dq" i " " $(9 + i); bad = 1 }
    }
  }
  { last = $0 }
  END {
    if (rel != 1) { print "release samples: " rel; bad = 1 }
    if (rel_n - first_open != 30) { print "gripper lead " rel_n - first_open " samples"; bad = 1 }
    split(last, L, ","); for (i = 10; i <= 23; i++) if (L[i] != 0) { print "not at rest: col " i " " L[i]; bad = 1 }
    if (L[25] != "rest") { print "last phase " L[25]; bad = 1 }
    exit bad
  }' "$T/t.csv" >"$T/chk" || fail "CSV check: $(cat "$T/chk")"

# Bad command-line values: exit 2, one line, nothing written.
run 2 --q $Q; one_line_error "--q without --dq" "--q needs --dq (see --help)"
run 2 --q 0,0,0 --dq 0,0,0; one_line_error "3 values" "--q: expected 7 comma-separated values, got 3"
run 2 --q $Q --dq $DQ --select fastest; one_line_error "--select" "--select: 'fastest' is not a selection (duration)"
run 2 --q $Q --dq $DQ --start 0,1.5,0,-2.5,0,3.5,0; one_line_error "start against the pedestal" "--start: the start pose puts panda_link6#0 within 0.02 m of pedestal"
run 2 --q $Q --dq $DQ --row 1; one_line_error "--row" "--row needs -i FILE (see --help)"
run 2 --q $Q --dq $DQ --ddq 0,0,0; one_line_error "--ddq 3 values" "--ddq: expected 7 comma-separated values, got 3"
run 2 --q $Q --dq $DQ --ddq 0,0,50,0,0,0,0
one_line_error "--ddq at the limit" "release joint acceleration ddq3 = 50 rad/s^2 is not below its limit 10 rad/s^2"
run 2 --q $Q --dq $DQ --start 0,-0.785,0,0.1,0,1.57,0.785 -o "$T/bad.tkb"
one_line_error "start" "start joint position q4 = 0.1 rad is outside its limits [-3.0718, -0.0698] rad"
[ ! -e "$T/bad.tkb" ] || fail "start outside: wrote a file"
run 2 --q 0,2.0,0,-1.8,0,2.0,0.8 --dq $DQ
one_line_error "release q" "release joint position q2 = 2 rad is outside its limits [-1.7628, 1.7628] rad"
run 2 --q $Q --dq 0,1.2,3.1,1.0,0,0.5,0
one_line_error "release dq" "release joint velocity dq3 = 3.1 rad/s exceeds its limit 2.175 rad/s"
run 2 --q $Q --dq $DQ --rate 0; one_line_error "--rate 0" "--rate: sample rate must be in [100, 100000] [Hz], got 0"
run 2 --q $Q --dq $DQ --release-delay -0.1; one_line_error "negative delay" "--release-delay: must be in [0, 10] s, got -0.1"
run 2 --q $Q --dq $DQ -o - --csv -; one_line_error "two stdouts" "-o and --csv cannot both be '-' (stdout)"
# No feasible stop: exit 1 naming the joint.
run 1 --q 2.85,0.2,0,-1.8,0,2.0,0.8 --dq 2.0,0,0,0,0,0,0 --no-cartesian-limit
grep -q 'no feasible stop: braking joint 1 ' "$T/err" || fail "no stop: $(cat "$T/err")"
# A file of another kind: exit 3.
"$BIN/make_sample_tkb" "$T/brt.tkb" || fail "make_sample_tkb"
run 3 -i "$T/brt.tkb"
grep -q 'need a THROWSET or FLIPSET file' "$T/err" || fail "BRT as input: $(cat "$T/err")"

# A THROWSET batch: two targets with two candidates each, and one row that cannot stop.
cat >"$T/rows.txt" <<ROWS
0 0.2 0 -1.8 0 2.0 0.8   0 1.2 0 1.0 0 0.5 0      1.0 0.0 0.0
0 0.3 0 -1.7 0 2.1 0.8   0 0.6 0 0.5 0 0.3 0      1.0 0.0 0.0
0.5 0.1 0 -2.0 0 2.2 0.8 0.4 0.8 0 0.8 0 0.2 0    1.5 0.5 0.0
2.85 0.2 0 -1.8 0 2.0 0.8 2.0 0 0 0 0 0 0         1.5 0.5 0.0
0.4 0.1 0 -2.0 0 2.2 0.8 0.2 0.4 0 0.4 0 0.1 0    1.5 0.5 0.0
ROWS
"$BIN/make_throwset" "$T/ts.tkb" <"$T/rows.txt" || fail "make_throwset"
run 0 -i "$T/ts.tkb" -o "$T/all.tkb" --csv "$T/all.csv"
grep -q '^throw-traj: row 3: no feasible stop: braking joint 1 ' "$T/err" || fail "batch: row 3 not reported: $(cat "$T/err")"
grep -q '4 trajectories of 5 release states (1 infeasible, 0 of them blocked by the scene, 4 with the hand rolled, 0 drifting into the palm)' "$T/err" || fail "batch summary: $(tail -1 "$T/err")"
# --roll: THROWSET rows get joint 7 turned at release (auto), and only joint 7; keep plans to q as given
release_q() {  # release_q CSV THROW: q1..q7 of that throw's release sample
  awk -F, -v k="$2" '$1 == k && $25 == "release" { print $3, $4, $5, $6, $7, $8, $9 }' "$1"
}
r0=$(release_q "$T/all.csv" 0)
[ "$(echo "$r0" | cut -d' ' -f1-6)" = "0 0.2 0 -1.8 0 2" ] || fail "rolled release: joints 1-6 moved: $r0"
[ "$(echo "$r0" | cut -d' ' -f7)" != "0.8" ] || fail "rolled release: joint 7 not turned: $r0"
run 0 -i "$T/ts.tkb" --roll keep --csv "$T/keep.csv"
grep -q '4 trajectories of 5 release states (1 infeasible, 0 of them blocked by the scene, 0 with the hand rolled, 0 drifting into the palm)' "$T/err" || fail "--roll keep: $(tail -1 "$T/err")"
[ "$(release_q "$T/keep.csv" 0)" = "0 0.2 0 -1.8 0 2 0.8" ] || fail "--roll keep: release $(release_q "$T/keep.csv" 0)"
run 0 --q $Q --dq $DQ --roll drift --csv "$T/drift.csv" -q
[ "$(release_q "$T/drift.csv" 0)" = "$r0" ] || fail "--q --roll drift: $(release_q "$T/drift.csv" 0), THROWSET row 0 $r0"
run 2 --q $Q --dq $DQ --roll sideways
one_line_error "--roll sideways" "--roll: 'sideways' is not auto, drift or keep"
[ "$(cut -d, -f1 "$T/all.csv" | sed 1d | sort -u | tr '\n' ' ')" = "0 1 2 4 " ] || fail "batch CSV throws: $(cut -d, -f1 "$T/all.csv" | sed 1d | sort -u | tr '\n' ' ')"
"$BIN/tk-info" "$T/all.tkb" >"$T/info" 2>&1 || fail "tk-info all.tkb"
grep -q 'count.*4' "$T/info" || fail "all.tkb count: $(grep count "$T/info")"
run 0 -i "$T/ts.tkb" --select duration --csv "$T/sel.csv"
grep -q '2 trajectories of 5 release states (1 infeasible, 0 of them blocked by the scene, 4 with the hand rolled, 0 drifting into the palm), shortest approach per target' "$T/err" ||
  fail "select: $(tail -1 "$T/err")"
[ "$(cut -d, -f1 "$T/sel.csv" | sed 1d | sort -u | wc -l)" -eq 2 ] || fail "select: CSV throws"
run 0 -i "$T/ts.tkb" --row 2 -q --csv "$T/r2.csv"
[ ! -s "$T/err" ] || fail "--quiet wrote: $(cat "$T/err")"
[ "$(cut -d, -f1 "$T/r2.csv" | sed 1d | sort -u)" = "2" ] || fail "--row 2"
run 2 -i "$T/ts.tkb" --row 9; one_line_error "--row 9" "row 9 is past the last row (5 rows)"
# Another robot's (or chain's) release states are refused, naming both.
"$BIN/make_throwset" "$T/other.tkb" robot=other.urdf robot_sha256=$(printf '0%.0s' $(seq 64)) <"$T/rows.txt" ||
  fail "make_throwset other"
# Without --robot the file's robot is taken: here one that is nowhere.
run 3 -i "$T/other.tkb"
grep -q "made for the robot 'other.urdf' (SHA-256 000000000000...), which is neither there nor shipped: give it with --robot" "$T/err" ||
  fail "a THROWSET of a robot that is nowhere: $(cat "$T/err")"
run 3 -i "$T/other.tkb" --robot panda
grep -q "differs from the 0000000000000000... of the robot $T/other.tkb was made for ('other.urdf')" "$T/err" ||
  fail "another robot's THROWSET: $(cat "$T/err")"
"$BIN/make_throwset" "$T/chain.tkb" base=panda_link0 tip=panda_link8 <"$T/rows.txt" || fail "make_throwset chain"
run 3 -i "$T/chain.tkb" --tip panda_grasptarget
grep -q "made for the chain panda_link0 -> panda_link8, the robot given has panda_link0 -> panda_grasptarget" "$T/err" ||
  fail "another chain's THROWSET: $(cat "$T/err")"
run 1 -i "$T/ts.tkb" --row 3 -o "$T/none.tkb"
grep -q '^throw-traj: row 3: no feasible stop' "$T/err" || fail "row 3 alone: $(cat "$T/err")"
[ ! -e "$T/none.tkb" ] || fail "row 3 alone: wrote a file"

# A FLIPSET (flip-solve's) is read too: its rows plan (0) or are infeasible (1), never a file error.
if [ -x "$BIN/flip-solve" ]; then
  "$BIN/flip-solve" --q 0,-1.7628,0,-0.6718,0,3.5825,0.785398 --no-cartesian-limit --flipset "$T/f.tkb" \
    --quiet >/dev/null 2>&1 || fail "flip-solve --flipset"
  "$BIN/throw-traj" -i "$T/f.tkb" --no-cartesian-limit >"$T/out" 2>"$T/err"
  st=$?
  { [ $st -eq 0 ] || [ $st -eq 1 ]; } || fail "FLIPSET input: exit $st ($(cat "$T/err"))"
  ! grep -q "FLIPSET\|no column" "$T/err" || fail "FLIPSET input: $(cat "$T/err")"
fi

# --samples (the name --csv is an alias of) with --format jsonl: the CSV's rows and names.
run 0 --q $Q --dq $DQ --samples "$T/s.jsonl" --format jsonl --release-delay 0.03 -q
/usr/bin/python3 "$(dirname "$0")/jsonl_matches_csv.py" "$T/s.jsonl" "$T/t.csv" || fail "throw-traj --format jsonl differs from its CSV"
run 0 --q $Q --dq $DQ --samples "$T/s.csv" --release-delay 0.03 -q
cmp -s "$T/s.csv" "$T/t.csv" || fail "--samples differs from --csv"
run 2 --q $Q --dq $DQ --format jsonl
one_line_error "--format without --samples" "--format: has no effect without --samples FILE"

# --limit-scale: derated limits. At 0.5 every joint sample and every proved Cartesian peak is within
# half the Panda's limits, the file records limit_scale, and the motion takes longer than at 1.
DQH=0,0.6,0,0.5,0,0.25,0
run 0 --q $Q --dq $DQH -o "$T/full.tkb" --csv "$T/full.csv" -q
run 0 --q $Q --dq $DQH -o "$T/half.tkb" --csv "$T/half.csv" --limit-scale 0.5 -q
[ "$("$BIN/tk-info" --get limit_scale "$T/half.tkb")" = "0.5" ] || fail "--limit-scale 0.5: limit_scale not recorded"
"$BIN/tk-info" --get limit_scale "$T/full.tkb" >/dev/null 2>&1 && fail "scale 1: limit_scale recorded (absent = 1)"
awk -F, 'BEGIN { split("2.175 2.175 2.175 2.175 2.61 2.61 2.61", V, " "); split("15 7.5 10 12.5 15 20 20", A, " ") }
  NR == 1 { next }
  { for (i = 1; i <= 7; i++) {
      v = $(9 + i); a = $(16 + i); if (v < 0) v = -v; if (a < 0) a = -a
      if (v > 0.5 * V[i] * (1 + 1e-9)) { print "dq" i " " v " at t " $2; bad = 1; exit 1 }
      if (a > 0.5 * A[i] * (1 + 1e-9)) { print "ddq" i " " a " at t " $2; bad = 1; exit 1 } } }
  END { exit bad }' "$T/half.csv" >"$T/chk" || fail "--limit-scale 0.5 samples above half the limits: $(cat "$T/chk")"
"$BIN/tk-dump" "$T/half.tkb" throws >"$T/half_throws.csv" 2>"$T/err" || fail "tk-dump half.tkb: $(cat "$T/err")"
"$BIN/tk-dump" "$T/full.tkb" throws >"$T/full_throws.csv" 2>"$T/err" || fail "tk-dump full.tkb: $(cat "$T/err")"
col() {  # col FILE NAME: the value of column NAME in the first data row
  awk -F, -v n="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == n) c = i; next } NR == 2 { print $c }' "$1"
}
awk -v v="$(col "$T/half_throws.csv" peak_v)" -v a="$(col "$T/half_throws.csv" peak_a)" \
    -v j="$(col "$T/half_throws.csv" peak_j)" -v w="$(col "$T/half_throws.csv" peak_w)" \
    -v dw="$(col "$T/half_throws.csv" peak_dw)" -v ddw="$(col "$T/half_throws.csv" peak_ddw)" \
    'BEGIN { s = 1 + 1e-9; exit !(v != "" && v <= 0.85 * s && a <= 6.5 * s && j <= 3250 * s && w <= 1.25 * s && dw <= 12.5 * s && ddw <= 6250 * s) }' ||
  fail "--limit-scale 0.5: Cartesian peaks above half the limits: $(head -2 "$T/half_throws.csv")"
awk -v h="$(col "$T/half_throws.csv" approach)" -v f="$(col "$T/full_throws.csv" approach)" \
    -v hb="$(col "$T/half_throws.csv" braking)" -v fb="$(col "$T/full_throws.csv" braking)" \
    'BEGIN { exit !(h > f && hb > fb) }' || fail "--limit-scale 0.5 is not slower than 1: approach $(col "$T/half_throws.csv" approach) vs $(col "$T/full_throws.csv" approach)"
# per kind: only the accelerations and jerks derated, recorded as such
run 0 --q $Q --dq $DQH -o "$T/aj.tkb" --limit-scale acceleration=0.5,jerk=0.5 -q
[ "$("$BIN/tk-info" --get limit_scale "$T/aj.tkb")" = "velocity=1,acceleration=0.5,jerk=0.5,cartesian=1" ] ||
  fail "per-kind limit_scale: $("$BIN/tk-info" --get limit_scale "$T/aj.tkb")"
# the release state above the derated joint speeds is refused like one above the limits
run 2 --q $Q --dq $DQ --limit-scale 0.5
grep -q 'exceeds its limit 1.0875 rad/s' "$T/err" || fail "release above the derated speed: $(cat "$T/err")"
# bad values: exit 2 naming the flag, nothing written
for bad in 0 -0.5 1.5 nan inf speed=0.5 velocity=0 jerk= velocity=0.5,velocity=0.5 ''; do
  run 2 --q $Q --dq $DQH --limit-scale "$bad" -o "$T/bad.tkb"
  grep -q '^throw-traj: --limit-scale: ' "$T/err" || fail "--limit-scale '$bad': $(cat "$T/err")"
  [ "$(wc -l <"$T/err")" -eq 1 ] || fail "--limit-scale '$bad': stderr not one line"
  [ ! -e "$T/bad.tkb" ] || fail "--limit-scale '$bad': wrote a file"
done
"$BIN/throw-traj" --help | grep -q -- '--limit-scale S' || fail "--help has no --limit-scale"
"$BIN/throw-traj" --help | grep -q '\[1: every limit at 100 %\]' || fail "--help has no --limit-scale default"

[ "$fails" -eq 0 ] && echo "cli_throw_traj: all passed"
exit $((fails > 0))
