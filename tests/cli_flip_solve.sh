#!/usr/bin/env bash
# flip-solve CLI: help/version, exit statuses, CSV header and a re-check of a row, -o / --flipset.
set -u
BIN=$1
SHARE=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
# run EXPECTED_STATUS ARGS...: stdout -> $T/out, stderr -> $T/err
run() {
  local want=$1
  shift
  "$BIN/flip-solve" "$@" >"$T/out" 2>"$T/err"
  local got=$?
  [ "$got" -eq "$want" ] || fail "flip-solve $* exited $got, want $want ($(head -c 300 "$T/err"))"
}
one_line_error() {
  [ "$(wc -l <"$T/err")" -eq 1 ] || fail "$1: stderr is not one line: $(cat "$T/err")"
  grep -q '^flip-solve: ' "$T/err" || fail "$1: stderr does not start with 'flip-solve: '"
  [ ! -s "$T/out" ] || fail "$1: wrote to stdout"
}
export THROWKIT_SHARE=$SHARE
FEAS=0,-1.7628,0,-0.6718,0,3.5825,0.785398  # feasible without the Cartesian limit

run 0 --help
grep -q '^Usage: flip-solve' "$T/out" || fail "--help: no usage on stdout"
grep -q 'Example:' "$T/out" || fail "--help: no example"
grep -q -- '--no-cartesian-limit' "$T/out" || fail "--help: option missing"
run 0 --version
grep -q 'throwkit' "$T/out" || fail "--version"

# Usage errors: exit 2, one line.
run 2; one_line_error "no configuration"
run 2 --q 0,0,0,-1,0,1; one_line_error "6 joints"
run 2 --q 0,nan,0,-1,0,1,0; one_line_error "nan"
run 2 --q "$FEAS" --grid 2; one_line_error "both --q and --grid"
run 2 --q "$FEAS" --lp simplex; one_line_error "bad --lp"
run 2 --q "$FEAS" --bogus; one_line_error "unknown option"
run 2 --grid 2,9; one_line_error "grid joint 9"
run 2 --grid 2 --grid-step 0; one_line_error "grid step 0"
# A configuration outside the joint limits is a wrong command-line value: exit 2.
run 2 --q 0,0,0,0,0,1,0; one_line_error "q4 out of limits"
grep -q 'q4' "$T/err" || fail "out-of-limit message does not name q4"
# Bad input file: exit 3.
run 3 --q "$FEAS" --urdf "$T/missing.urdf"; one_line_error "missing urdf"
# Bad robot model and limits profile files: exit 3, one line naming the file, nothing written.
# bad_file PATTERN ARGS...: exit 3, the message names the file, no -o / --flipset output.
bad_file() {
  local pattern=$1; shift
  run 3 --q "$FEAS" --no-cartesian-limit -o "$T/bad.csv" --flipset "$T/bad.tkb" "$@"; one_line_error "$*"
  grep -q "^flip-solve: $pattern" "$T/err" || fail "$*: message '$(cat "$T/err")' lacks '$pattern'"
  [ ! -e "$T/bad.csv" ] && [ ! -e "$T/bad.tkb" ] || fail "$*: wrote output"
  ls "$T" | grep -q '\.tmp\.' && fail "$*: left a temp file"
}
echo "<robot name='broken'><link" >"$T/bad.urdf"
bad_file "$T/bad.urdf: not a valid URDF" --urdf "$T/bad.urdf"
head -c 300 "$SHARE/robots/panda.urdf" >"$T/trunc.urdf"
bad_file "$T/trunc.urdf: not a valid URDF" --robot "$T/trunc.urdf"
mkdir "$T/dir"
bad_file "$T/dir: is a directory, not a URDF" --urdf "$T/dir"
bad_file "$T/nope.limits: cannot open limits profile" --limits "$T/nope.limits"
echo "garbage" >"$T/garbage.limits"
bad_file "$T/garbage.limits: line 1: expected 'key = value'" --limits "$T/garbage.limits"
echo "cartesian_speed_max = inf" >"$T/inf.limits"
bad_file "$T/inf.limits: line 1: cartesian_speed_max: 'inf' is not a finite number" --limits "$T/inf.limits"
head -c 64 /bin/sh >"$T/binary.limits"
bad_file "$T/binary.limits: line 1: not a text file" --limits "$T/binary.limits"
bad_file "$T/dir: is a directory, not a limits profile" --limits "$T/dir"
bad_file "$SHARE/robots/panda.limits: not a valid URDF" --urdf "$SHARE/robots/panda.limits"
bad_file "$SHARE/robots/panda.urdf: unknown link 'nope'" --tip-link nope
# A profile naming no chain ends and no --base-link/--tip-link: usage error.
echo "cartesian_speed_max = 1.7" >"$T/nolinks.limits"
run 2 --q "$FEAS" --limits "$T/nolinks.limits"; one_line_error "profile without links"
run 0 --q "$FEAS" --no-cartesian-limit --limits "$T/nolinks.limits" --base panda_link0 --tip panda_grasptarget
# NaN / inf / overflowing numbers on the command line: exit 2.
for bad in "--land-z nan" "--land-x inf" "--land-pitch nandeg" "--vz-tol inf" "--grid-step nan" \
           "--cart-speed-max -inf" "--m1 nan" "--release-force 1,inf" "--max-axis-tilt 1e400" \
           "--vz-grid 1e3" "--threads 0"; do
  # shellcheck disable=SC2086
  run 2 --q "$FEAS" $bad; one_line_error "$bad"
done
# An unwritable -o folder: exit 4 (write failure), nothing written, no FLIPSET either.
run 4 --q "$FEAS" --no-cartesian-limit -o "$T/no/such/dir/x.csv" --flipset "$T/w.tkb"
one_line_error "unwritable -o"
grep -qF "$T/no/such/dir/x.csv: cannot create" "$T/err" || fail "unwritable -o: $(cat "$T/err")"
[ ! -e "$T/w.tkb" ] || fail "unwritable -o left the FLIPSET"
run 4 --q "$FEAS" --no-cartesian-limit -o "$T/w.csv" --flipset "$T/no/such/dir/x.tkb"
one_line_error "unwritable --flipset"
[ ! -e "$T/w.csv" ] || fail "unwritable --flipset left the CSV"
ls "$T" | grep -q '\.tmp\.' && fail "unwritable outputs left a temp file"

# Infeasible: exit 1, reason, nothing written.
run 1 --q "$FEAS" -o "$T/none.csv" --flipset "$T/none.tkb"; one_line_error "Cartesian limit"
grep -q 'no feasible flip' "$T/err" || fail "infeasible: no reason"
[ ! -e "$T/none.csv" ] && [ ! -e "$T/none.tkb" ] || fail "infeasible run left files"
run 1 --q "$FEAS" --no-cartesian-limit --land-x 0.1; one_line_error "land-x behind release"

# One feasible flip: header, one row, and the row re-checked.
run 0 --q "$FEAS" --no-cartesian-limit
want='q1,q2,q3,q4,q5,q6,q7,dq1,dq2,dq3,dq4,dq5,dq6,dq7,v_r,v_z,omega,flight_time,land_x,land_z,peak_dq_ratio,cart_speed'
[ "$(head -1 "$T/out")" = "$want" ] || fail "CSV header: $(head -1 "$T/out")"
[ "$(wc -l <"$T/out")" -eq 2 ] || fail "expected one row"
awk -F, 'NR == 2 {
  g = 9.81; vr = $15; vz = $16; t = $18
  if ((vr*vr + vz*vz)^0.5 - $22 > 1e-12 || $22 - (vr*vr + vz*vz)^0.5 > 1e-12) { print "cart_speed"; exit 1 }
  if ($20 > 1e-9 || $20 < -1e-9) { print "land_z " $20; exit 1 }
  if (vr < 0 || vz < 0 || t <= 0) { print "signs"; exit 1 }
  m = 0; for (i = 8; i <= 14; i++) { lim = (i <= 11) ? 2.175 : 2.61; a = ($i < 0 ? -$i : $i) / lim; if (a > m) m = a }
  if (m > 1 + 1e-12 || m - $21 > 1e-12 || $21 - m > 1e-12) { print "peak_dq_ratio"; exit 1 }
}' "$T/out" || fail "row re-check"
x=$(awk -F, 'NR == 2 { printf "%.17g", $19 + 0.05 }' "$T/out")
# Replay the flip in bottle-sim (printed on stderr): it must land at flight_time, land_x, upright.
if [ -x "$BIN/bottle-sim" ]; then
  replay=$(sed -n 's/^flip-solve: replay: bottle-sim //p' "$T/err")
  [ -n "$replay" ] || fail "no replay line on stderr"
  # shellcheck disable=SC2086
  "$BIN/bottle-sim" $replay --dt 1e-4 >"$T/sim" 2>/dev/null || fail "bottle-sim replay failed"
  paste -d, <(sed -n 2p "$T/out") <(sed -n 2p "$T/sim") | awk -F, '{
    # flip row: 18 flight_time, 19 land_x; bottle-sim row after 22 fields: t, x, y, theta, ...
    t = $23; x = $24; th = $26; pi = atan2(0, -1)
    dth = th + pi / 2; while (dth > pi) dth -= 2 * pi; while (dth < -pi) dth += 2 * pi
    if (t - $18 > 1e-6 || $18 - t > 1e-6) { print "time " t " vs " $18; exit 1 }
    if (x - $19 > 1e-6 || $19 - x > 1e-6) { print "x " x " vs " $19; exit 1 }
    if (dth > 1e-6 || dth < -1e-6) { print "pitch " th; exit 1 }
  }' || fail "bottle-sim replay does not land as planned"
  grep -q ',upright,' "$T/sim" || fail "bottle-sim replay not upright"
fi

# -o and --flipset; --land-x reaches the asked distance.
run 0 --q "$FEAS" --no-cartesian-limit --land-x "$x" -o "$T/x.csv" --flipset "$T/x.tkb" --quiet
[ ! -s "$T/out" ] || fail "-o: data on stdout"
[ ! -s "$T/err" ] || fail "--quiet: stderr not empty"
awk -F, -v x="$x" 'NR == 2 { d = $19 - x; if (d > 1e-9 || d < -1e-9) exit 1 }' "$T/x.csv" || fail "--land-x not reached"
if [ -x "$BIN/tk-info" ]; then
  "$BIN/tk-info" "$T/x.tkb" >"$T/info" 2>&1 || fail "tk-info on the FLIPSET failed"
  grep -q 'FLIPSET' "$T/info" || fail "tk-info: not a FLIPSET"
  grep -q 'robot_sha256' "$T/info" || fail "FLIPSET lacks robot_sha256"
fi
if [ -x "$BIN/tk-dump" ]; then
  "$BIN/tk-dump" "$T/x.tkb" flips --csv >"$T/dump.csv" 2>"$T/err" || fail "tk-dump failed: $(cat "$T/err")"
  [ "$(head -1 "$T/dump.csv")" = "$want" ] || fail "FLIPSET columns: $(head -1 "$T/dump.csv")"
  [ "$(wc -l <"$T/dump.csv")" -eq 2 ] || fail "FLIPSET rows"
fi

# A small grid: several rows, each with |dq| inside the box; pinv and full agree on the planar grid.
run 0 --grid 2,4,6 --grid-step 0.3 --no-cartesian-limit -o "$T/g.csv"
rows=$(($(wc -l <"$T/g.csv") - 1))
[ "$rows" -gt 0 ] || fail "grid: no rows"
run 0 --grid 2,4,6 --grid-step 0.3 --no-cartesian-limit --lp full -o "$T/gf.csv" --threads 2
[ "$(($(wc -l <"$T/gf.csv") - 1))" -eq "$rows" ] || fail "pinv and full feasible counts differ on the planar grid"

# --format jsonl: the same rows, the CSV's names as keys; no file at all when nothing is feasible.
run 0 --grid 2,4,6 --grid-step 0.3 --no-cartesian-limit --format jsonl -o "$T/g.jsonl"
/usr/bin/python3 "$(dirname "$0")/jsonl_matches_csv.py" "$T/g.jsonl" "$T/g.csv" || fail "flip-solve --format jsonl differs from its CSV"
run 1 --grid 2,4 --grid-step 0.3 --no-cartesian-limit --format jsonl -o "$T/none.jsonl"
[ ! -e "$T/none.jsonl" ] || fail "flip-solve -o left a file when no flip is feasible"
run 2 --grid 2,4,6 --format xml -o "$T/x.jsonl"
grep -qx "flip-solve: --format: 'xml' is not one of csv, jsonl" "$T/err" || fail "--format xml: $(cat "$T/err")"

if [ "$fails" -ne 0 ]; then
  echo "$fails failure(s)"
  exit 1
fi
echo "cli_flip_solve: all passed"
