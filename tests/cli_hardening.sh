#!/usr/bin/env bash
# Hardening (issue 8): no crash, no hang, no lost file, no false success. Each run is capped
# with timeout; a crash (status >= 128), a hang (124) or a status other than the rule's fails.
# Usage: cli_hardening.sh BIN_DIR SHARE_DIR
set -u
BIN=$(cd "$1" && pwd)
export THROWKIT_SHARE=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
Q=0,-1.7628,0,-0.6718,0,3.5825,0.785398
ulimit -c 0
# Memory caps (ulimit -v) in [KiB]; none under AddressSanitizer, which reserves terabytes of
# virtual address space for its shadow memory and cannot start under a cap.
if ldd "$BIN/flip-solve" 2>/dev/null | grep -q libasan; then cap_big=unlimited; cap_small=unlimited
else cap_big=2000000; cap_small=1000000; fi

# expect STATUS GREP TOOL ARGS...: run in an empty folder with a 20 s cap (and 1 GB of memory);
# the status, one stderr line matching GREP (for STATUS != 0) and no file left behind.
expect() {
  local want=$1 pattern=$2 tool=$3; shift 3
  rm -rf "$T/w"; mkdir "$T/w"
  (cd "$T/w" && ulimit -v $cap_big && timeout 20 "$BIN/$tool" "$@" >"$T/out" 2>"$T/err")
  local st=$?
  [ $st -eq "$want" ] || { fail "$tool $*: exit $st, want $want ($(head -c 300 "$T/err"))"; return; }
  if [ "$want" -ne 0 ]; then
    [ "$(wc -l <"$T/err")" -eq 1 ] || fail "$tool $*: stderr is not one line: $(cat "$T/err")"
    grep -q -- "$pattern" "$T/err" || fail "$tool $*: stderr '$(cat "$T/err")' lacks '$pattern'"
    [ -z "$(ls -A "$T/w")" ] || fail "$tool $*: left $(ls -A "$T/w")"
  fi
}

# ---- 1. crashes, hangs, memory ----------------------------------------------------------------
expect 2 'flip-solve: --max-memory: the grid has .* configurations and needs about .* above the memory limit' \
  flip-solve --grid 2,4,6 --grid-step 1e-20 --no-cartesian-limit
expect 2 'flip-solve: --max-memory: the grid has' flip-solve --grid 2,4,6 --grid-step 1e-10
expect 2 'flip-solve: --max-memory: the grid has 3[0-9]* configurations' \
  flip-solve --grid 2 --grid-step 0.1 --max-memory 1K
expect 2 'bottle-sim: --rtol: relative tolerance rtol must be >= 1e-14' \
  bottle-sim --t-end 0.01 --integrator dopri --rtol 1e-30 --atol 1e-30
expect 2 "brt-gen: --land-vr: '0.2:1e-300:1' has 8e+299 points, more than 100000000" \
  brt-gen -o x.tkb --land-vr 0.2:1e-300:1
expect 2 'hedgehog-build: --dq: joint mesh step dq 0.01 rad: the joint mesh has more than 2^40 (1.1e12) configurations; binning them alone needs more than 16 TiB' \
  hedgehog-build -o h.tkb --dq 0.01
expect 2 'hedgehog-build: the build needs about [0-9.]* GiB of memory, more than --max-memory 4.0 GiB' hedgehog-build -o h.tkb --dq 0.05
# The memory figure is printed in full (it used to be cut by a 48/160-byte buffer).
expect 2 'brt-gen: --max-memory: the grid needs about [0-9.e+]* GiB of memory ([0-9.e+]* states x 56 B x 3 buffers), above the memory limit 4.0 GiB$' \
  brt-gen -o x.tkb --dt 1e-300
# The trajectory is streamed: a long run holds no step in memory (capped at 1 GB above).
rm -rf "$T/w"; mkdir "$T/w"
(cd "$T/w" && ulimit -v $cap_small && timeout 20 "$BIN/bottle-sim" --t-end 1 --dt 1e-5 --trajectory traj.csv -q 2>"$T/err" >"$T/out")
st=$?
[ $st -eq 0 ] || fail "bottle-sim streamed trajectory: exit $st ($(cat "$T/err"))"
[ "$(wc -l <"$T/w/traj.csv")" -eq 100002 ] || fail "bottle-sim trajectory rows: $(wc -l <"$T/w/traj.csv")"

# One value that would make a run endless or stretch its output (issue 28): a step, rate,
# tolerance or scale outside its physical bounds is exit 2 naming the flag and the unit.
"$BIN/throw-traj" --q 0,0.2,0,-1.8,0,2.0,0.8 --dq 0,1.2,0,1.0,0,0.5,0 -q -o "$T/tr1.tkb" 2>"$T/err" ||
  fail "throw-traj sample: $(cat "$T/err")"
for v in 1e-300 9e-06 0.011; do
  expect 2 "throw-sim: --timestep: time step must be in \[1e-5, 0.01\] \[s\], got $v" \
    throw-sim -i "$T/tr1.tkb" --target 0.75,0,0.05 --timestep $v
done
for v in 1e-300 0.04; do
  expect 2 "throw-sim: --speed-scale: playback rate must be in \[0.05, 1.5\] \[times the planned speed\], got $v" \
    throw-sim -i "$T/tr1.tkb" --target 0.75,0,0.05 --speed-scale $v
done
expect 0 '' throw-sim -i "$T/tr1.tkb" --target 0.75,0,0.05 --timestep 1e-4 --speed-scale 0.05 -q -o s.csv
for v in 1e-300 1e-10; do
  expect 2 "flip-solve: --vz-tol: v_z search tolerance must be >= 1e-9 \[m/s\], got $v" flip-solve --q $Q --no-cartesian-limit --vz-tol $v
done
expect 0 '' flip-solve --q $Q --no-cartesian-limit --vz-tol 1e-9 -q
for v in 1e-06 0.001 99 100001; do
  expect 2 "throw-traj: --rate: sample rate must be in \[100, 100000\] \[Hz\], got $v" \
    throw-traj --q 0,0.2,0,-1.8,0,2.0,0.8 --dq 0,1.2,0,1.0,0,0.5,0 -o x.tkb --rate $v
done
expect 0 '' throw-traj --q 0,0.2,0,-1.8,0,2.0,0.8 --dq 0,1.2,0,1.0,0,0.5,0 -q -o x.tkb --rate 100
# A ball MuJoCo cannot compile is the flag's fault (2), not an internal failure with its text (4).
for v in 1e-06 0.0009; do
  expect 2 "throw-sim: --radius: object radius must be >= 0.001 \[m\], got $v" \
    throw-sim -i "$T/tr1.tkb" --target 0.75,0,0.05 --radius $v
done
for v in 1e-300 1e-12 0.0009 11 1e+300; do
  expect 2 "throw-sim: --mass: object mass must be in \[0.001, 10\] \[kg\], got $v" \
    throw-sim -i "$T/tr1.tkb" --target 0.75,0,0.05 --mass $v
done
expect 0 '' throw-sim -i "$T/tr1.tkb" --target 0.75,0,0.05 --mass 0.001 -q -o s.csv
expect 0 '' throw-sim -i "$T/tr1.tkb" --target 0.75,0,0.05 --mass 10 -q -o s.csv
# the smallest ball is simulated (whether it stays in the box is MuJoCo's contact, not a bound)
"$BIN/throw-sim" -i "$T/tr1.tkb" --target 0.75,0,0.05 --radius 0.001 -q -o "$T/s.csv" 2>"$T/err"; st=$?
[ $st -le 1 ] || fail "throw-sim --radius 0.001: exit $st ($(cat "$T/err"))"

# ---- 2. non-finite results are no success ------------------------------------------------------
expect 2 'flip-solve: the result is not finite: ' flip-solve --q $Q --land-z -1e308 --no-cartesian-limit
expect 2 'flip-solve: the result is not finite: ' flip-solve --q $Q --land-z -1e308
expect 2 'bottle-sim: --state: the ' bottle-sim --state 0,0,1e308,1e308,0,0 --t-end 1
expect 2 'bottle-sim: --state: the ' bottle-sim --state 0,0,1e308,1e308,0,0 --t-end 1 --trajectory t.csv

# ---- URDF bounds (issue 28): refused before the XML parser, in every tool that reads a URDF ------
# 60,000 nested elements (about 420 KB) overflowed TinyXML's recursion (SIGSEGV); a million and
# one elements are over the count bound; a 250-deep element in a real URDF is still read.
/usr/bin/python3 - "$T" "$THROWKIT_SHARE/robots/panda.urdf" <<'PY'
import sys
t, panda = sys.argv[1], open(sys.argv[2]).read()
open(t + "/deep.urdf", "w").write("<robot name='deep'>" + "<a>" * 60000 + "</a>" * 60000 + "</robot>\n")
open(t + "/many.urdf", "w").write("<robot name='many'>" + "<a/>" * 1000001 + "</robot>\n")
nest = "<x attr='a > b/'>" * 250 + "<!-- <y> --><![CDATA[<z>]]>" + "</x>" * 250
open(t + "/nest250.urdf", "w").write(panda.replace("</robot>", nest + "</robot>", 1))
PY
TD=(--q 0,0.2,0,-1.8,0,2.0,0.8 --dq 0,1.2,0,1.0,0,0.5,0)
for u in deep many; do
  [ $u = deep ] && why="deep.urdf: XML elements nested more than 256 deep" || why="many.urdf: more than 1000000 XML elements"
  expect 3 "hedgehog-build: .*$why" hedgehog-build -o h.tkb --robot "$T/$u.urdf"
  expect 3 "flip-solve: .*$why" flip-solve --q $Q --robot "$T/$u.urdf"
  expect 3 "throw-traj: .*$why" throw-traj "${TD[@]}" -o x.tkb --robot "$T/$u.urdf"
  # throw-sim compares the file's SHA-256 with the TRAJECTORY's first: one made for it
  "$BIN/make_sample_tkb" "$T/tr_$u.tkb" --from "$T/tr1.tkb" --meta "robot_sha256=$(sha256sum <"$T/$u.urdf" | cut -d' ' -f1)"
  expect 3 "throw-sim: .*$why" throw-sim -i "$T/tr_$u.tkb" --target 0.75,0,0.05 --robot "$T/$u.urdf"
done
expect 0 '' throw-traj "${TD[@]}" -q -o x.tkb --robot "$T/nest250.urdf"

# ---- no exit 0 or 1 with a non-finite number (issue 28) -------------------------------------------
# A URDF whose chain has a non-finite or absurd (beyond 1e3 m, rad, rad/s) origin or limit is a
# bad input (3), never `inf` peaks with exit 0.
P=$THROWKIT_SHARE/robots/panda.urdf
bad_urdf() {  # NAME SED-EXPRESSION: panda.urdf with one change
  sed "$2" "$P" >"$T/$1.urdf"; cmp -s "$P" "$T/$1.urdf" && fail "bad_urdf $1: sed changed nothing"
}
bad_urdf far 's|<origin xyz="0 0 0.333" rpy="0 0 0"/>|<origin xyz="0 0 1e300" rpy="0 0 0"/>|'
bad_urdf nanxyz 's|<origin xyz="0 -0.316 0"|<origin xyz="0 nan 0"|'
bad_urdf nanrpy 's|<origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"|<origin xyz="0 -0.316 0" rpy="nan 0 0"|'
bad_urdf km 's|<origin xyz="0.0825 0 0"|<origin xyz="1001 0 0"|'
bad_urdf lower 's|lower="-2.8973" upper="2.8973" velocity="2.175"|lower="-1e300" upper="2.8973" velocity="2.175"|'
bad_urdf vel 's|lower="-1.7628" upper="1.7628" velocity="2.175"|lower="-1.7628" upper="1.7628" velocity="1e300"|'
expect 3 "throw-traj: .*far.urdf: joint 'panda_joint1' origin z is 1e+300 m, beyond +-1000 m" throw-traj "${TD[@]}" -o x.tkb --robot "$T/far.urdf"
# (urdfdom itself refuses the text nan or inf)
expect 3 "throw-traj: .*nanxyz.urdf: " throw-traj "${TD[@]}" -o x.tkb --robot "$T/nanxyz.urdf"
expect 3 "throw-traj: .*nanrpy.urdf: " throw-traj "${TD[@]}" -o x.tkb --robot "$T/nanrpy.urdf"
expect 3 "hedgehog-build: .*km.urdf: joint 'panda_joint4' origin x is 1001 m, beyond +-1000 m" hedgehog-build -o h.tkb --robot "$T/km.urdf"
expect 3 "flip-solve: .*lower.urdf: bad joint limit: joint 'panda_joint1' position limit is -1e+300 rad" flip-solve --q $Q --robot "$T/lower.urdf"
"$BIN/make_sample_tkb" "$T/tr_vel.tkb" --from "$T/tr1.tkb" --meta "robot_sha256=$(sha256sum <"$T/vel.urdf" | cut -d' ' -f1)"
expect 3 "throw-sim: .*vel.urdf: bad joint limit: joint 'panda_joint2' velocity limit is 1e+300 rad/s" \
  throw-sim -i "$T/tr_vel.tkb" --target 0.75,0,0.05 --robot "$T/vel.urdf"

# A TRAJECTORY with a valid checksum but a hostile value is a bad input (3) naming the file and
# the value, never in_box=1 (NaN release or joint value) or a hang (t_end 1e300).
"$BIN/make_sample_tkb" "$T/same.tkb" --from "$T/tr1.tkb" || fail "make_sample_tkb --from"
"$BIN/tk-info" "$T/same.tkb" | grep -q '^checksum crc32c 0x[0-9a-f]* ok$' || fail "a crafted file's checksum"
"$BIN/throw-sim" -i "$T/same.tkb" --target 0.75,0,0.05 -q -o "$T/s.csv" 2>"$T/err"; st=$?
[ $st -le 1 ] || fail "throw-sim on an unchanged copy: exit $st ($(cat "$T/err"))"
n=0
for change in "t_release,nan:column 't_release' is not a finite number, got nan" \
              "t_release,1e300:needs 0 <= t_start_pad <= t_release <= t_end" \
              "t_release,-0.5:needs 0 <= t_start_pad <= t_release <= t_end" \
              "t_end,nan:column 't_end' is not a finite number" \
              "t_end,1e300:t_end must be in \[0, 3600\] \[s\], got 1e+300" \
              "t_end,inf:column 't_end' is not a finite number, got inf" \
              "t_gripper,nan:column 't_gripper' is not a finite number" \
              "t_gripper,1e300:t_gripper 1e+300 s is not the release" \
              "t_start_pad,-1:needs 0 <= t_start_pad" \
              "q1,nan:column 'q1' is not a finite number" \
              "dq4,nan:column 'dq4' is not a finite number" \
              "start2,-inf:column 'start2' is not a finite number" \
              "q1,0.5:joint 1: its pieces are at .* at the release, not q1" \
              "dq2,0:joint 2: its pieces are at .* at the release, not q2" \
              "start3,0.3:joint 3: its pieces do not start at rest at start3" \
              "slowest_joint,nan:column 'slowest_joint' is not a finite number" \
              "slowest_joint,99:column 'slowest_joint' must be a joint 1..7, got 99" \
              "brake_proportional,0.5:column 'brake_proportional' must be 0 or 1" \
              "throw,-1:column 'throw' must be a row number" \
              "peak_v,inf:column 'peak_v' is not a finite number" \
              "target_x,inf:column 'target_x' is not a finite number" \
              "target_x,1:target_x, target_y, target_z must be all finite or all NaN"; do
  col=${change%%,*}; rest=${change#*,}; val=${rest%%:*}; why=${rest#*:}
  n=$((n + 1))
  "$BIN/make_sample_tkb" "$T/bad$n.tkb" --from "$T/tr1.tkb" --set "throws,0,$col,$val" || fail "make_sample_tkb --set $col"
  expect 3 "throw-sim: .*bad$n.tkb: array 'throws' row 0: $why\|throw-sim: .*bad$n.tkb: throw 0, $why" \
    throw-sim -i "$T/bad$n.tkb" --target 0.75,0,0.05 -o s.csv
done
for change in "rate=0:metadata 'rate' must be a finite sample rate > 0 \[Hz\], got 0" \
              "rate=nan:metadata 'rate' is 'nan', need a number" \
              "release_delay=1e300:metadata 'release_delay' must be in \[0, 3600\] \[s\], got 1e300" \
              "release_delay=-1:metadata 'release_delay' must be in"; do
  n=$((n + 1))
  "$BIN/make_sample_tkb" "$T/bad$n.tkb" --from "$T/tr1.tkb" --meta "${change%%:*}" || fail "make_sample_tkb --meta"
  expect 3 "throw-sim: .*bad$n.tkb: ${change#*:}" throw-sim -i "$T/bad$n.tkb" --target 0.75,0,0.05 -o s.csv
done
n=$((n + 1))
last=$("$BIN/tk-dump" "$T/tr1.tkb" pieces | awk -F, 'NR > 1 && $2 == 1 { r = NR - 2 } END { print r }')  # joint 1's last piece
"$BIN/make_sample_tkb" "$T/bad$n.tkb" --from "$T/tr1.tkb" --set "pieces,$last,dt,100" || fail "make_sample_tkb --set dt"
expect 3 "throw-sim: .*bad$n.tkb: throw 0, joint 1: its pieces span \[0, [0-9.]*\] s, not from 0 to at most t_end" \
  throw-sim -i "$T/bad$n.tkb" --target 0.75,0,0.05 -o s.csv

# ---- 3. streams ----------------------------------------------------------------------------------
"$BIN/brt-gen" -o "$T/b.tkb" --land-vr 0.2:0.05:1.95 -q 2>"$T/err" || fail "brt-gen sample: $(cat "$T/err")"
cp "$T/b.tkb" "$T/b0.tkb"
"$BIN/tk-dump" "$T/b.tkb" states --npy -o "$T/b.tkb" 2>"$T/err"; st=$?
[ $st -eq 2 ] && grep -q "refusing to overwrite an input" "$T/err" || fail "tk-dump over its input: exit $st ($(cat "$T/err"))"
cmp -s "$T/b.tkb" "$T/b0.tkb" || fail "tk-dump replaced its input"
ln -s b.tkb "$T/link.tkb"
"$BIN/tk-dump" "$T/b.tkb" states -o "$T/link.tkb" 2>"$T/err"; st=$?
[ $st -eq 2 ] || fail "tk-dump over its input through a link: exit $st"
expect 2 'flip-solve: --flipset and -o both write to standard output' flip-solve --q $Q --no-cartesian-limit --flipset -
expect 2 'bottle-sim: --trajectory and -o both write to standard output' bottle-sim --t-end 0.1 --trajectory -
# Binary to a terminal is refused; a CSV to a terminal is fine.
script -qec "$BIN/tk-dump $T/b.tkb states --npy -o -" "$T/tty" >"$T/out" 2>&1; st=$?
[ $st -eq 2 ] && grep -q "refusing to write .npy (binary) to a terminal" "$T/out" || fail "npy to a terminal: exit $st"
script -qec "$BIN/brt-gen -o - --land-vr 0.2:0.5:1.95 -q" "$T/tty" >"$T/out" 2>&1; st=$?
[ $st -eq 2 ] || fail "brt-gen .tkb to a terminal: exit $st"
# A reader that stops early is a normal end: exit 0, no message, for pipefail scripts.
(set -o pipefail; "$BIN/tk-dump" "$T/b.tkb" states 2>"$T/err" | head -1 >"$T/out"); st=$?
[ $st -eq 0 ] || fail "tk-dump | head: exit $st"
[ ! -s "$T/err" ] || fail "tk-dump | head: stderr '$(cat "$T/err")'"

# No tool writes over one of its inputs or puts two outputs into one file; the input is intact.
W=$T/in; mkdir -p "$W"
"$BIN/hedgehog-build" --dq 0.6 --d 0:0.2:1.2 --z 0:0.2:1.2 -q -o "$W/hh.tkb" 2>"$T/err" || fail "tiny hedgehog: $(cat "$T/err")"
echo "1 0.4 0" >"$W/t.txt"
"$BIN/hedgehog-query" --hedgehog "$W/hh.tkb" --brt "$T/b.tkb" --targets "$W/t.txt" -q -o /dev/null --throwset "$W/ts.tkb" ||
  fail "tiny throwset: exit $?"
"$BIN/throw-traj" --q 0,0.2,0,-1.8,0,2.0,0.8 --dq 0,1.2,0,1.0,0,0.5,0 -q -o "$W/tr.tkb" 2>"$T/err" || fail "tiny trajectory: $(cat "$T/err")"
cp "$W/t.txt" "$W/t0.txt"; cp "$W/hh.tkb" "$W/hh0.tkb"; cp "$W/ts.tkb" "$W/ts0.tkb"; cp "$W/tr.tkb" "$W/tr0.tkb"
HQ=(hedgehog-query --hedgehog "$W/hh.tkb" --brt "$T/b.tkb" --targets "$W/t.txt")
expect 2 "hedgehog-query: -o: '.*t.txt' is the --targets input '.*t.txt': refusing to overwrite an input" "${HQ[@]}" -o "$W/t.txt"
expect 2 "hedgehog-query: --throwset: '.*hh.tkb' is the --hedgehog input" "${HQ[@]}" --throwset "$W/hh.tkb"
expect 2 "hedgehog-query: -o and --throwset both write to 'x.tkb'" "${HQ[@]}" -o x.tkb --throwset ./x.tkb
expect 2 "throw-traj: -o: '.*ts.tkb' is the -i input" throw-traj -i "$W/ts.tkb" -o "$W/ts.tkb"
expect 2 "throw-traj: --samples: '.*ts.tkb' is the -i input" throw-traj -i "$W/ts.tkb" --samples "$W/ts.tkb"
expect 2 "throw-sim: -o: '.*tr.tkb' is the -i input" throw-sim -i "$W/tr.tkb" -o "$W/tr.tkb"
expect 2 "throw-sim: -o and --trace both write to 'a.csv'" throw-sim -i "$W/tr.tkb" -o a.csv --trace a.csv
expect 2 "hedgehog-build: -o: '.*hh.tkb' is the --merge input" hedgehog-build --merge -o "$W/hh.tkb" "$W/hh.tkb"
expect 2 "hedgehog-build: -o: '.*panda.limits' is the --limits input" hedgehog-build -o "$THROWKIT_SHARE/robots/panda.limits"
expect 2 "flip-solve: -o: '.*panda.urdf' is the --robot input" flip-solve --q $Q -o "$THROWKIT_SHARE/robots/panda.urdf"
expect 2 "bottle-sim: --trajectory and -o both write to 'b.csv'" bottle-sim --t-end 0.1 --trajectory b.csv -o b.csv
for f in t hh ts tr; do cmp -s "$W/$f".* "$W/${f}0".* || fail "an input was changed: $f"; done
# throw-sim estimates its rows' memory before allocating them.
expect 2 'throw-sim: --max-memory: 1 throws x 1000000 trials with a trace need about [0-9.]* GiB of memory, above the memory limit 4.0 GiB' \
  throw-sim -i "$W/tr.tkb" --target 1.2,0,0 --trials 1000000 --trace t.csv
# An empty output name is a command-line error in every tool, never stdout or "not given".
for cmd in "brt-gen" "hedgehog-build" "flip-solve --q $Q" "bottle-sim" "tk-dump $T/b.tkb states" \
           "hedgehog-query --hedgehog $W/hh.tkb --brt $T/b.tkb --target 1,0.4,0" "throw-traj -i $W/ts.tkb" "throw-sim -i $W/tr.tkb"; do
  read -ra c <<<"$cmd"
  expect 2 "${c[0]}: -o: empty file name" "${c[@]}" -o ''
done
expect 2 'flip-solve: --flipset: empty file name' flip-solve --q $Q --flipset ''
expect 2 'hedgehog-query: --throwset: empty file name' "${HQ[@]}" --throwset ''
expect 2 'throw-traj: --samples: empty file name' throw-traj -i "$W/ts.tkb" --samples ''
expect 2 'throw-sim: --trace: empty file name' throw-sim -i "$W/tr.tkb" --trace ''
expect 2 'bottle-sim: --trajectory: empty file name' bottle-sim --trajectory ''
# A dangling link as -o: its target is created and the link stays.
rm -rf "$T/w"; mkdir "$T/w"; ln -s made.tkb "$T/w/link.tkb"
"$BIN/brt-gen" -o "$T/w/link.tkb" --land-vr 0.2:0.5:1.95 -q 2>"$T/err" || fail "brt-gen through a dangling link: $(cat "$T/err")"
[ -L "$T/w/link.tkb" ] && [ -s "$T/w/made.tkb" ] || fail "brt-gen replaced a dangling link instead of creating its target"

# ---- temp files (issue 28): one scheme, NAME.tmp.HOST.PID.RANDOM, created with O_EXCL|O_NOFOLLOW ----
# Links planted at the old name NAME.tmp.PID for the next few thousand PIDs, to a victim file and
# dangling: the writer follows none of them (the new scheme's names are tested in test_tkb_write).
rm -rf "$T/ln"; mkdir "$T/ln"; echo keep >"$T/victim"
/usr/bin/python3 - "$T/ln" "$T/victim" <<'PY2'
import os, sys
d, victim = sys.argv[1], sys.argv[2]
for p in range(os.getpid() + 1, os.getpid() + 4000):
    for n in ("x.tkb", "s.csv", "q.csv", "t.tkb"):
        os.symlink(victim if p % 2 else d + "/gone", "%s/%s.tmp.%d" % (d, n, p))
PY2
"$BIN/throw-traj" "${TD[@]}" -q -o "$T/ln/x.tkb" --samples "$T/ln/s.csv" 2>"$T/err" || fail "throw-traj beside planted links: $(head -c 300 "$T/err")"
"$BIN/hedgehog-query" --hedgehog "$W/hh.tkb" --brt "$T/b.tkb" --targets "$W/t.txt" -q -o "$T/ln/q.csv" --throwset "$T/ln/t.tkb" 2>"$T/err"
[ $? -le 1 ] || fail "hedgehog-query beside planted links: $(head -c 300 "$T/err")"
[ "$(cat "$T/victim")" = keep ] || fail "a link planted at NAME.tmp.PID was followed: the victim now holds $(head -c 100 "$T/victim" | od -c | head -2)"
[ ! -e "$T/ln/gone" ] || fail "a dangling link planted at NAME.tmp.PID was followed: its target was created"
for f in x.tkb s.csv q.csv t.tkb; do [ -f "$T/ln/$f" ] && [ ! -L "$T/ln/$f" ] || fail "$f not written beside planted links"; done
[ "$(find "$T/ln" -type f | wc -l)" -eq 4 ] || fail "temp files left beside planted links: $(find "$T/ln" -type f | head -3)"
# The sharding scripts make their temps the same way (scripts/temp_file.sh): links at their old
# names OUT.tmp.PID and OUT.part.PID are not followed either.
S=$THROWKIT_SHARE/../scripts
rm -rf "$T/ln"; mkdir "$T/ln"
/usr/bin/python3 - "$T/ln" "$T/victim" <<'PY2'
import os, sys
d, victim = sys.argv[1], sys.argv[2]
for p in range(os.getpid() + 1, os.getpid() + 4000):
    for n in ("o.csv.tmp", "o.csv.part", "m.csv.tmp"):
        os.symlink(victim, "%s/%s.%d" % (d, n, p))
PY2
BIN=$BIN bash "$S/query-shard.sh" 1/1 "$T/ln/o.csv" "$W/t.txt" --hedgehog "$W/hh.tkb" --brt "$T/b.tkb" 2>"$T/err" ||
  fail "query-shard.sh beside planted links: $(head -c 300 "$T/err")"
BIN=$BIN bash "$S/query-shard.sh" --merge "$T/ln/m.csv" "$T/ln/o.csv" 2>"$T/err" || fail "query-shard.sh --merge beside planted links: $(head -c 300 "$T/err")"
[ "$(cat "$T/victim")" = keep ] || fail "query-shard.sh followed a link planted at its old temp name"
[ "$(stat -c %a "$T/ln/m.csv")" = "$(printf '%o' $((0666 & ~$(umask))))" ] || fail "query-shard.sh --merge: mode $(stat -c %a "$T/ln/m.csv"), not a new file's"
[ "$(find "$T/ln" -type f | wc -l)" -eq 2 ] && cmp -s "$T/ln/o.csv" "$T/ln/m.csv" || fail "query-shard.sh beside planted links: $(find "$T/ln" -type f | head -3)"
# A legal name of 254 or 255 bytes (NAME_MAX) is written: the temp name is shortened, not the output.
rm -rf "$T/w"; mkdir "$T/w"
for n in 254 255; do
  long=$(printf 'n%.0s' $(seq $((n - 4))))
  "$BIN/brt-gen" -q -o "$T/w/$long.tkb" --land-vr 1 --land-vz -3 2>"$T/err" || fail "brt-gen -o a $n-byte name: exit $? ($(head -c 300 "$T/err"))"
  "$BIN/throw-traj" "${TD[@]}" -q -o "$T/w/${long}.trj" --samples "$T/w/${long}.csv" 2>"$T/err" ||
    fail "throw-traj -o and --samples with $n-byte names: exit $? ($(head -c 300 "$T/err"))"
  BIN=$BIN bash "$S/query-shard.sh" 1/1 "$T/w/$long.qry" "$W/t.txt" --hedgehog "$W/hh.tkb" --brt "$T/b.tkb" 2>"$T/err" ||
    fail "query-shard.sh with a $n-byte name: $(head -c 300 "$T/err")"
  for e in tkb trj csv qry; do [ -s "$T/w/$long.$e" ] || fail "the $n-byte .$e output is missing"; done
done
[ "$(ls "$T/w" | wc -l)" -eq 8 ] || fail "long names left: $(ls "$T/w" | grep -v '^n*\.[a-z]*$' | head -3)"
# Stale temps: removed only when this host's, of a process that is gone and over an hour old;
# another host's (Slurm shards share folders across nodes), a live process's or a young one stay.
rm -rf "$T/w"; mkdir "$T/w"
host=$(uname -n | cut -d. -f1 | sed 's/[^A-Za-z0-9_-]/_/g' | cut -c1-32)
sh -c 'exit 0' & dead=$!; wait $dead
for f in "old.csv.tmp.$host.$dead.0123456789ab" "b.tkb.tmp.$host.$dead.00000000abcd" \
         "old.csv.tmp.x$host.$dead.0123456789ab" "old.csv.tmp.$host.$$.0123456789ab" "young.csv.tmp.$host.$dead.0123456789ab"; do
  echo t >"$T/w/$f"
  case $f in young*) ;; *) touch -d '2 hours ago' "$T/w/$f" ;; esac
done
"$BIN/brt-gen" -q -o "$T/w/b.tkb" --land-vr 1 --land-vz -3 2>"$T/err" || fail "brt-gen beside stale temps: $(head -c 300 "$T/err")"
[ "$(LC_ALL=C ls "$T/w" | tr '\n' ' ')" = "b.tkb old.csv.tmp.$host.$$.0123456789ab old.csv.tmp.x$host.$dead.0123456789ab young.csv.tmp.$host.$dead.0123456789ab " ] ||
  fail "stale temps: left $(LC_ALL=C ls "$T/w" | tr '\n' ' ')"

# ---- a run's file outputs commit together or not at all (issue 28) ---------------------------------
# A last output that fails (/dev/full: a device, written in place, as standard output is) fails the
# run (4) and leaves none of its file outputs, complete as they are, at their names (expect checks
# the folder is empty); a file already at such a name keeps its old content.
full="/dev/full: cannot write: No space left on device"
HQW=(hedgehog-query --hedgehog "$W/hh.tkb" --brt "$T/b.tkb" --targets "$W/t.txt")
expect 4 "$full" "${HQW[@]}" -o q.csv --throwset /dev/full
expect 4 "$full" "${HQW[@]}" -o q.jsonl --format jsonl --throwset /dev/full
expect 4 "$full" throw-traj "${TD[@]}" -q -o x.tkb --samples /dev/full
expect 4 "$full" throw-sim -i "$W/tr.tkb" --target 0.75,0,0.05 -o s.csv --trace /dev/full
expect 4 "$full" throw-sim -i "$W/tr.tkb" --target 0.75,0,0.05 -o s.tkb --trace /dev/full
expect 4 "$full" flip-solve --q $Q --no-cartesian-limit --flipset f.tkb -o /dev/full
expect 4 "$full" bottle-sim --t-end 0.1 --trajectory t.csv -o /dev/full
TP=(throw-plan --hedgehog "$W/hh.tkb" --brt "$T/b.tkb" --target 1,0.4,0)
expect 0 '' "${TP[@]}" -q --rows r.csv -o p.tkb --samples s.csv --throwset t.tkb
[ -s "$T/w/r.csv" ] && [ -s "$T/w/p.tkb" ] && [ -s "$T/w/s.csv" ] && [ -s "$T/w/t.tkb" ] || fail "throw-plan sample: outputs $(ls "$T/w")"
expect 4 "$full" "${TP[@]}" --rows r.csv -o p.tkb --samples s.csv --throwset /dev/full
expect 4 "$full" "${TP[@]}" --rows r.csv -o p.tkb --samples /dev/full --throwset t.tkb
expect 4 "$full" "${TP[@]}" --rows r.csv -o /dev/full --samples s.csv --throwset t.tkb
rm -rf "$T/w"; mkdir "$T/w"; echo old >"$T/w/q.csv"
"$BIN/${HQW[0]}" "${HQW[@]:1}" -q -o "$T/w/q.csv" --throwset /dev/full 2>"$T/err"; st=$?
[ $st -eq 4 ] && [ "$(cat "$T/w/q.csv")" = old ] && [ "$(ls "$T/w")" = q.csv ] ||
  fail "hedgehog-query with a failing --throwset: exit $st, q.csv now $(head -c 60 "$T/w/q.csv"), folder $(ls "$T/w")"
# Standard output failing after a file output: the file is not committed either.
rm -rf "$T/w"; mkdir "$T/w"
"$BIN/throw-traj" "${TD[@]}" -q -o "$T/w/x.tkb" --samples - >/dev/full 2>"$T/err"; st=$?
[ $st -eq 4 ] && [ -z "$(ls -A "$T/w")" ] || fail "throw-traj --samples - >/dev/full: exit $st, left $(ls -A "$T/w")"
# A reader that stops early is a normal end (0): the outputs complete by then are committed.
(set -o pipefail; "$BIN/throw-traj" "${TD[@]}" -q -o "$T/w/x.tkb" --samples - 2>"$T/err" | head -1 >/dev/null); st=$?
[ $st -eq 0 ] && [ -s "$T/w/x.tkb" ] && [ "$(ls -A "$T/w")" = x.tkb ] || fail "throw-traj --samples - | head: exit $st, folder $(ls -A "$T/w")"

# ---- output encoding (issue 28): what a file brings is shown, never obeyed ----------------------
# A name (recorded in the file's `command` too) with C0 control bytes, bytes that are not UTF-8,
# a C1 control, DEL, a backslash and a real "€": plain tk-info prints no control byte and valid
# UTF-8 (the bytes as \xNN); --json is valid JSON in UTF-8 (stray bytes as U+FFFD, "€" kept).
rm -rf "$T/enc"; mkdir "$T/enc"
name=$'a\x01\x1b[31m\xff\xc3(\xc2\x9b\x7f\\z\xe2\x82\xacend.tkb'
"$BIN/brt-gen" -q -o "$T/enc/$name" --land-vr 1 --land-vz -3 2>"$T/err" || fail "brt-gen to a crafted name: $(cat "$T/err")"
"$BIN/tk-info" "$T/enc/$name" >"$T/info" 2>"$T/err" || fail "tk-info of a crafted name: $(cat "$T/err")"
/usr/bin/python3 -c '
import sys
text = open(sys.argv[1], "rb").read().decode("utf-8")  # fails on bytes that are not UTF-8
sys.exit(any((ord(c) < 0x20 and c != "\n") or 0x7f <= ord(c) < 0xa0 for c in text))' "$T/info" ||
  fail "tk-info: control characters or bytes that are not UTF-8 in its text: $(cat -A "$T/info" | head -c 300)"
[ "$(grep -cF 'a\x01\x1b[31m\xff\xc3(\xc2\x9b\x7f\\z€end.tkb' "$T/info")" -eq 2 ] ||
  fail "tk-info: the name is not shown escaped in the file and command lines: $(grep -a 'file\|command' "$T/info")"
"$BIN/tk-info" --json "$T/enc/$name" >"$T/json" 2>"$T/err" || fail "tk-info --json of a crafted name: $(cat "$T/err")"
/usr/bin/python3 -c '
import json, sys
d = json.loads(open(sys.argv[1], "rb").read().decode("utf-8"))
want = "a\x01\x1b[31m\ufffd\ufffd(\x9b\x7f\\z\u20acend.tkb"
sys.exit(not (d["file"].endswith(want) and want in d["metadata"]["command"]))' "$T/json" ||
  fail "tk-info --json: not valid UTF-8 JSON with the name's characters: $(cat -A "$T/json" | head -c 300)"

# ---- 4. every fatal signal removes the temp file -------------------------------------------------
# Job control on: without it, bash starts background jobs with INT and QUIT ignored.
set -m
for sig in INT TERM HUP QUIT; do
  rm -rf "$T/w"; mkdir "$T/w"
  # The subshell must not inherit the cleanup trap; CTest's TIMEOUT is the watchdog.
  (trap - EXIT; cd "$T/w" && exec "$BIN/bottle-sim" --t-end 100 --dt 1e-6 --trajectory traj.csv -q -o rec.csv 2>"$T/sigerr") &
  pid=$!
  for _ in $(seq 100); do ls "$T/w"/traj.csv.tmp.* >/dev/null 2>&1 && break; sleep 0.1; done
  kill -s "$sig" $pid
  wait $pid; st=$?
  [ $st -ge 128 ] || fail "SIG$sig: exit $st, want death by the signal"
  [ -z "$(ls -A "$T/w")" ] || fail "SIG$sig left $(ls -A "$T/w")"
done
set +m

# ---- 5. angles and options that do nothing --------------------------------------------------------
expect 2 "hedgehog-build: --phi: angle '-90' is beyond 2pi rad, radians without 'deg'; for degrees add 'deg'" \
  hedgehog-build -o h.tkb --phi -90:15:90
expect 2 "hedgehog-build: --gamma: 100deg to 200deg leaves \[-90deg, 90deg\]" hedgehog-build -o h.tkb --gamma 100:5:200deg
expect 2 "hedgehog-build: --phi: -200deg to 0deg leaves \[-180deg, 180deg\]" hedgehog-build -o h.tkb --phi -200:20:0deg
expect 2 "hedgehog-build: --gamma: 5.72958deg to 343.775deg leaves \[-90deg, 90deg\]" hedgehog-build -o h.tkb --gamma 0.1:0.1:6
expect 2 "brt-gen: --pitch-range: 0deg to 100deg leaves \[-90deg, 90deg\]" brt-gen -o b.tkb --pitch-range 0:100deg
expect 2 "hedgehog-query: --gamma-tol: 171.887deg leaves \[-90deg, 90deg\]" hedgehog-query --hedgehog h.tkb --brt b.tkb --gamma-tol 3
expect 2 "flip-solve: --land-pitch: angle '-90' is beyond 2pi rad" flip-solve --q $Q --land-pitch -90
expect 2 'hedgehog-build: --dq: has no effect with --merge' hedgehog-build --merge -o h.tkb --dq 0.2 a.tkb b.tkb
expect 2 'flip-solve: --grid-step: has no effect with --q' flip-solve --q $Q --grid-step 0
expect 2 'flip-solve: --base-q: has no effect with --q' flip-solve --q $Q --base-q $Q

[ $fails -eq 0 ] && echo "cli_hardening: all checks passed"
exit $((fails > 0))
