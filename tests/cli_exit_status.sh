#!/usr/bin/env bash
# The one exit-status rule (README "Exit status"), checked for every tool: 0 ok; 1 ran fine but
# no solution; 2 a value typed on the command line is wrong (malformed, or physically invalid
# such as --dt 0, --gravity -1, --m1 -1); 3 the content of an input file is wrong (missing
# file, corrupt / truncated / wrong-kind .tkb, bad URDF or limits profile); 4 a write or
# internal failure. Every failure is one line "TOOL: ..." on stderr and leaves no output file.
# Usage: cli_exit_status.sh BIN_DIR SHARE_DIR
set -u
bin=$1
share=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
export THROWKIT_SHARE=$share

# status WANT TOOL ARGS...: exit WANT; for WANT > 0 one stderr line "TOOL: ..."; no file left
# in the scratch folder $tmp/w (outputs of failing runs go there).
status() {
  local want=$1 tool=$2; shift 2
  rm -rf "$tmp/w"; mkdir "$tmp/w"
  "$bin/$tool" "$@" >"$tmp/out" 2>"$tmp/err"
  local got=$?
  [ "$got" -eq "$want" ] || { fail "$tool $*: exit $got, want $want ($(head -c 300 "$tmp/err"))"; return; }
  if [ "$want" -ne 0 ]; then
    [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "^$tool: " "$tmp/err" ||
      fail "$tool $*: stderr is not one '$tool: ...' line: $(cat "$tmp/err")"
    [ -z "$(ls -A "$tmp/w")" ] || fail "$tool $*: left $(ls -A "$tmp/w")"
  fi
}
# message TOOL TEXT: the last run's stderr contains TEXT.
message() { grep -qF -- "$2" "$tmp/err" || fail "$1: message '$(cat "$tmp/err")' lacks '$2'"; }

W=$tmp/w
Q=0,-1.7628,0,-0.6718,0,3.5825,0.785398  # a feasible flip without the Cartesian limit
HH=(--dq 0.6 --d 0.2:0.1:0.8 --z 0.2:0.1:0.8 --phi -60:30:60deg --gamma 20:25:70deg -q)

# Input files of every kind, good and bad.
"$bin/brt-gen" -q -o "$tmp/brt.tkb" --land-vr 1 --land-vz -3 || fail "brt-gen sample"
"$bin/hedgehog-build" "${HH[@]}" -o "$tmp/hh.tkb" || fail "hedgehog-build sample"
head -c 200 "$tmp/hh.tkb" >"$tmp/trunc.tkb"
printf 'not a tkb\n' >"$tmp/garbage.tkb"
cp "$tmp/brt.tkb" "$tmp/corrupt.tkb"
printf '\x5a' | dd of="$tmp/corrupt.tkb" bs=1 seek=$(($(stat -c %s "$tmp/brt.tkb") - 20)) conv=notrunc 2>/dev/null
echo "<robot name='broken'><link" >"$tmp/bad.urdf"
echo "garbage" >"$tmp/bad.limits"
HQ=(--hedgehog "$tmp/hh.tkb" --brt "$tmp/brt.tkb" --target 1,0,0)
TQ=0,0.2,0,-1.8,0,2.0,0.8    # a release state throw-traj plans
TDQ=0,1.2,0,1.0,0,0.5,0
"$bin/throw-traj" --q "$TQ" --dq "$TDQ" -q -o "$tmp/traj.tkb" || fail "throw-traj sample"
TS=(-i "$tmp/traj.tkb" --target 0.75,0,0.05)  # throw-sim: a box that throw lands in

# ---- 2: a wrong value on the command line, the library's quantity named by its flag ----------
status 2 brt-gen -o "$W/x.tkb" --dt 0;            message brt-gen "--dt: time step dt must be"
status 2 brt-gen -o "$W/x.tkb" --gravity -1;      message brt-gen "--gravity: gravity"
status 2 brt-gen -o "$W/x.tkb" --horizon abc
status 2 brt-gen -o "$W/x.tkb" --land-vz -1:0.5:0.5; message brt-gen "--land-vz: "
status 2 hedgehog-build "${HH[@]}" -o "$W/x.tkb" --dq 0;  message hedgehog-build "--dq: joint mesh step dq must be > 0 [rad], got 0"
status 2 hedgehog-build "${HH[@]}" -o "$W/x.tkb" --joint-margin 2; message hedgehog-build "--joint-margin: "
status 2 hedgehog-build "${HH[@]}" -o "$W/x.tkb" --lp x;  message hedgehog-build "--lp: 'x' is not one of pinv, full"
status 2 hedgehog-build "${HH[@]}" -o "$W/x.tkb" --threads 0
status 2 throw-sim "${TS[@]}" -o "$W/x.csv" --timestep 0;  message throw-sim "--timestep: time step must be in [1e-5, 0.01] [s], got 0"
status 2 throw-sim "${TS[@]}" -o "$W/x.csv" --target 0,0.05,0; message throw-sim "--box-size: "
status 2 throw-sim "${TS[@]}" -o "$W/x.csv" --condim 2;    message throw-sim "--condim: contact dimensionality must be 1, 3, 4 or 6, got 2"
status 2 flip-solve --q "$Q" -o "$W/x.csv" --gravity -1;  message flip-solve "--gravity: gravity must be > 0"
status 2 flip-solve --q "$Q" -o "$W/x.csv" --m1 -1;       message flip-solve "--m1: top mass m1 must be > 0 [kg], got -1"
status 2 flip-solve --q "$Q" -o "$W/x.csv" --vz-tol 0;    message flip-solve "--vz-tol: "
status 2 flip-solve --q 0,0,0,0,0,1,0 -o "$W/x.csv";      message flip-solve "--q: joint position q4"
status 2 flip-solve --grid 2,9 -o "$W/x.csv";             message flip-solve "--grid: swept joint 9"
status 2 flip-solve --q "$Q" --lp simplex;                message flip-solve "--lp: 'simplex' is not one of pinv, full"
status 2 flip-solve --q "$Q" --bottle-axis w;             message flip-solve "--bottle-axis: 'w' is not one of x, y, z, -x, -y, -z"
status 2 bottle-sim --t-end 1 --dt 0 -o "$W/x.csv";       message bottle-sim "--dt: time step dt must be > 0 [s], got 0"
status 2 bottle-sim --t-end 1 --gravity -1;               message bottle-sim "--gravity: gravity must be >= 0"
status 2 bottle-sim --t-end 1 --m1 -1;                    message bottle-sim "--m1: top mass m1 must be > 0 [kg], got -1"
status 2 bottle-sim --floor 0 --trajectory "$W/t.csv";    message bottle-sim "--floor: bottle starts at or below the floor"
status 2 bottle-sim --t-end 1 --integrator euler;         message bottle-sim "--integrator: 'euler' is not one of rk4, dopri"
status 2 bottle-sim;                                      message bottle-sim "--t-end/--floor: "
status 2 hedgehog-query "${HQ[@]}" --tol 0;             message hedgehog-query "--tol: distance window tol must be > 0 [m], got 0"
status 2 hedgehog-query "${HQ[@]}" --margin -1;          message hedgehog-query "--margin: speed margin must be >= 0 [m/s], got -1"
status 2 hedgehog-query "${HQ[@]}" --z-tol 0;            message hedgehog-query "--z-tol: BRT height tolerance must be > 0 [m], got 0"
status 2 hedgehog-query "${HQ[@]}" --gamma-tol -1deg;    message hedgehog-query "--gamma-tol: BRT pitch tolerance must be > 0 [rad]"
status 2 hedgehog-query "${HQ[@]}" --match fastest;      message hedgehog-query "--match: 'fastest' is not one of iterative, sorted, vectorized, indexed"
status 2 hedgehog-query "${HQ[@]}" --format xml;         message hedgehog-query "--format: 'xml' is not one of csv, jsonl"
status 2 hedgehog-query --brt "$tmp/brt.tkb" --target 1,0,0; message hedgehog-query "missing --hedgehog FILE"
status 2 throw-traj --q "$TQ" --dq "$TDQ" --rate 0;       message throw-traj "--rate: sample rate must be in [100, 100000] [Hz], got 0"
status 2 throw-traj --q "$TQ" --dq "$TDQ" --select fastest; message throw-traj "--select: 'fastest' is not a selection (duration)"
status 2 throw-traj --q 0,2.0,0,-1.8,0,2.0,0.8 --dq "$TDQ"; message throw-traj "release joint position q2 = 2 rad is outside"
status 2 throw-traj --q "$TQ";                            message throw-traj "--q needs --dq"
status 2 tk-info
status 2 tk-dump "$tmp/brt.tkb"
status 2 tk-dump "$tmp/brt.tkb" states --npy

# ---- 3: the content of an input file is wrong ---------------------------------------------
status 3 hedgehog-build "${HH[@]}" -o "$W/x.tkb" --robot "$tmp/missing.urdf"
status 3 hedgehog-build "${HH[@]}" -o "$W/x.tkb" --robot "$tmp/bad.urdf"
status 3 hedgehog-build "${HH[@]}" -o "$W/x.tkb" --limits "$tmp/bad.limits"
status 3 hedgehog-build --merge "$tmp/brt.tkb" -o "$W/x.tkb" -q;  message hedgehog-build "is a BRT file"
status 3 hedgehog-build --merge "$tmp/trunc.tkb" -o "$W/x.tkb" -q
status 3 flip-solve --q "$Q" -o "$W/x.csv" --urdf "$tmp/bad.urdf"
status 3 flip-solve --q "$Q" -o "$W/x.csv" --limits "$tmp/missing.limits"
status 3 tk-info "$tmp/missing.tkb"
status 3 tk-info "$tmp/garbage.tkb"
status 3 tk-info "$tmp/trunc.tkb"
status 3 tk-info "$tmp/corrupt.tkb"
status 3 tk-dump "$tmp/corrupt.tkb" states -o "$W/x.csv"
status 3 tk-dump "$tmp/brt.tkb" vmax -o "$W/x.csv";        message tk-dump "missing array 'vmax'"
status 3 tk-dump "$tmp/trunc.tkb" vmax --npy -o "$W/x.npy"
status 3 hedgehog-query --hedgehog "$tmp/missing.tkb" --brt "$tmp/brt.tkb" --target 1,0,0 -o "$W/x.csv"
status 3 hedgehog-query --hedgehog "$tmp/hh.tkb" --brt "$tmp/trunc.tkb" --target 1,0,0 -o "$W/x.csv"
status 3 hedgehog-query "${HQ[@]}" --robot "$tmp/bad.urdf" -o "$W/x.csv"
status 3 hedgehog-query "${HQ[@]}" --limits "$share/robots/fr3.limits" -o "$W/x.csv"
status 3 throw-traj -i "$tmp/brt.tkb" -o "$W/x.tkb";      message throw-traj "need a THROWSET or FLIPSET file"
status 3 throw-traj -i "$tmp/missing.tkb" -o "$W/x.tkb"
status 3 throw-traj --q "$TQ" --dq "$TDQ" --robot "$tmp/bad.urdf" -o "$W/x.tkb"
status 3 throw-sim -i "$tmp/brt.tkb" --target 1,0,0 -o "$W/x.csv"; message throw-sim "TRAJECTORY"
status 3 throw-sim -i "$tmp/traj.tkb" -o "$W/x.csv";      message throw-sim "has no target"
status 3 throw-sim "${TS[@]}" --robot "$tmp/bad.urdf" -o "$W/x.csv"
status 3 throw-sim "${TS[@]}" --robot "$share/robots/fr3.urdf" --limits "$share/robots/panda.limits" --tip fr3_hand_tcp --base fr3_link0 -o "$W/x.csv"
message throw-sim "of the robot"
# brt-gen and bottle-sim read no input file: no status 3 exists for them.

# ---- 1: ran fine, no solution ---------------------------------------------------------------
status 1 brt-gen -o "$W/x.tkb" --vmax 0.01
status 1 hedgehog-build "${HH[@]}" -o "$W/x.tkb" --z 5:0.1:6
status 1 flip-solve --q "$Q" -o "$W/x.csv"               # the Cartesian limit forbids it
status 1 bottle-sim --gravity 0 --state 0,0,0,1,-90deg,0 --floor -1 --max-time 0.2 -q  # prints the max_time record
status 1 hedgehog-query --hedgehog "$tmp/hh.tkb" --brt "$tmp/brt.tkb" --target 10,0,0  # rows on stdout, one summary line
grep -q ',unreachable,' "$tmp/out" || fail "hedgehog-query unreachable: no row on stdout"
status 1 throw-traj --q 2.85,0.2,0,-1.8,0,2.0,0.8 --dq 2.0,0,0,0,0,0,0 --no-cartesian-limit -o "$W/x.tkb"
message throw-traj "no feasible stop"
status 1 throw-sim -i "$tmp/traj.tkb" --target 1.2,0,0.05 -q  # a box far from the throw: rows on stdout, none in it
grep -q ',0,0,0,,,[0-9.e+-]*,[0-9]*,[01],[^,]*,[^,]*,[^,]*$' "$tmp/out" || fail "throw-sim miss: no row with in_box 0 on stdout"  # in_box, breach, hit_arm, (no tilt, upright), t_end, steps, arm contact columns
# tk-info and tk-dump have no "no solution" outcome.

# ---- 4: a write failure ---------------------------------------------------------------------
status 4 brt-gen -o "$W/no/dir/x.tkb"
status 4 hedgehog-build "${HH[@]}" -o "$W/no/dir/x.tkb"
status 4 flip-solve --q "$Q" --no-cartesian-limit -o "$W/no/dir/x.csv"
status 4 bottle-sim --t-end 0.1 -o "$W/no/dir/x.csv"
status 4 tk-dump "$tmp/brt.tkb" states -o "$W/no/dir/x.csv"
status 4 hedgehog-query "${HQ[@]}" -o "$W/no/dir/x.csv"
status 4 hedgehog-query "${HQ[@]}" --throwset "$W/no/dir/x.tkb" -o "$W/x.csv"
status 4 throw-traj --q "$TQ" --dq "$TDQ" -o "$W/no/dir/x.tkb"
status 4 throw-traj --q "$TQ" --dq "$TDQ" --csv "$W/no/dir/x.csv"
status 4 throw-sim "${TS[@]}" -o "$W/no/dir/x.csv"
status 4 throw-sim "${TS[@]}" --trace "$W/no/dir/x.csv" -o "$W/x.csv"
# full TOOL ARGS...: standard output on a full disk is exit 4 with exactly one stderr line (also
# where the run alone would be 1: its rows never arrived).
full() {
  local tool=$1; shift
  "$bin/$tool" "$@" >/dev/full 2>"$tmp/err"; local st=$?
  [ $st -eq 4 ] || fail "$tool $* >/dev/full: exit $st, want 4"
  [ "$(wc -l <"$tmp/err")" -eq 1 ] && grep -q "^$tool: " "$tmp/err" ||
    fail "$tool $* >/dev/full: stderr is not one '$tool: ...' line: $(cat "$tmp/err")"
}
if [ -w /dev/full ]; then
  full tk-info "$tmp/brt.tkb"
  full tk-info --json "$tmp/brt.tkb"
  full tk-info --get gravity "$tmp/brt.tkb"
  full tk-dump "$tmp/brt.tkb" states
  full brt-gen -q -o - --land-vr 1 --land-vz -3
  full bottle-sim --t-end 0.1 -q
  full flip-solve --q "$Q" --no-cartesian-limit -q
  full hedgehog-query "${HQ[@]}"
  full hedgehog-query --hedgehog "$tmp/hh.tkb" --brt "$tmp/brt.tkb" --target 10,0,0 -q
  full throw-traj --q "$TQ" --dq "$TDQ" -q --samples -
  full throw-sim "${TS[@]}" -q
  full tk-info --help
fi

# ---- 0 ----------------------------------------------------------------------------------------
status 0 tk-info "$tmp/brt.tkb" "$tmp/hh.tkb"
status 0 tk-dump "$tmp/hh.tkb" vmax -o "$tmp/vmax.csv"
status 0 flip-solve --q "$Q" --no-cartesian-limit -q
status 0 bottle-sim --t-end 0.1 -q
status 0 throw-traj --q "$TQ" --dq "$TDQ" -q -o "$tmp/traj.tkb"

[ $fails -eq 0 ] && echo "cli_exit_status: all checks passed"
exit $((fails > 0))
