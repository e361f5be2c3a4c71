#!/usr/bin/env bash
# Property test (issue 8): seeded random command lines per tool (bottle-sim, brt-gen, flip-solve,
# hedgehog-build, hedgehog-query, throw-traj, throw-sim, tk-info/tk-dump), valid and invalid values
# mixed, small grids so valid runs stay short. Each run is capped at 10 s. Asserts: no crash,
# no hang, a status in 0..4 and the one of the generated mistake, one stderr line for a
# non-zero status, no file left behind on failure.
# Usage: cli_property.sh BIN_DIR SHARE_DIR [CASES_PER_TOOL [SEED]]
set -u
BIN=$(cd "$1" && pwd)
export THROWKIT_SHARE=$2
CASES=${3:-200}
RANDOM=${4:-8}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
ulimit -c 0
Q=0,-1.7628,0,-0.6718,0,3.5825,0.785398
pick() { local a=("$@"); echo "${a[$((RANDOM % ${#a[@]}))]}"; }

# check WANT TOOL ARGS...: WANT is a status or a set like "0|1". (Builtins where they do: the
# test runs some 1,600 tools, and forks are most of its time.)
shopt -s nullglob dotglob
mkdir "$T/w"
check() {
  local want=$1 tool=$2; shift 2
  local left=("$T/w"/*)
  [ ${#left[@]} -eq 0 ] || { rm -rf "$T/w"; mkdir "$T/w"; }
  (cd "$T/w" && exec timeout 10 "$BIN/$tool" "$@" >"$T/out" 2>"$T/err")
  local st=$?
  local line="$tool $*"
  if [ $st -eq 124 ]; then fail "hang (10 s): $line"; return; fi
  if [ $st -gt 4 ]; then fail "crash or bad status $st: $line ($(head -c 200 "$T/err"))"; return; fi
  [[ "|$want|" == *"|$st|"* ]] || fail "status $st, want $want: $line ($(head -c 200 "$T/err"))"
  left=("$T/w"/*)
  if [ $st -ne 0 ] && [ $st -ne 1 ]; then
    local err
    mapfile -t err <"$T/err"
    [ ${#err[@]} -eq 1 ] || fail "stderr not one line: $line: $(head -c 300 "$T/err")"
    [ ${#left[@]} -eq 0 ] || fail "left ${left[*]##*/}: $line"
  fi
  # Exit 1 writes nothing, except for the tools whose rows say per input what was found
  # (hedgehog-query, throw-sim: ROWS_ON_1=1).
  [ $st -eq 1 ] && [ -z "${ROWS_ON_1:-}" ] && [ ${#left[@]} -gt 0 ] && fail "no solution but wrote ${left[*]##*/}: $line"
  return 0
}

# --tip @TIP: the tip link of the robot the case picked (a Panda link on the FR3 would be a file
# error, not the mistake generated).
fix_tip() {
  local tip=panda_grasptarget
  [[ " ${args[*]} " == *" fr3 "* ]] && tip=fr3_hand_tcp
  args=("${args[@]//@TIP/$tip}")
}

# Values: a good one per option, and wrong ones of the kind that must give 2.
bad_number() { pick nan inf -inf x 1..2 "" 1e400 0x; }

# ---- bottle-sim ----
bs_good=("--m1 0.05" "--m2 0.2" "--length 0.18" "--height 0.22" "--radius 0.03" "--gravity 9.81"
  "--state 0,0.5,0.1,2,-2.49,-5" "--force 1,0" "--force-duration 0.01" "--force-node 2"
  "--integrator dopri" "--integrator rk4" "--dt 0.002" "--rtol 1e-8" "--atol 1e-10" "--t-end 0.3"
  "--floor -0.5" "--max-time 2" "--upright-tol 10deg" "--landing-model tilt" "--format jsonl" "-q" "--quiet"
  "--trajectory tr.csv" "--output o.csv")
bs_bad=("--m1 -1" "--m2 0" "--length -0.1" "--radius 0" "--gravity -9.81" "--dt 0" "--t-end -1"
  "--rtol 0" "--rtol 1e-30" "--atol -1" "--force-node 3" "--integrator euler" "--max-time 0"
  "--upright-tol 200deg" "--upright-tol 90" "--state 0,0,1e308,1e308,0,0" "--format xml" "--state 1,2")
for ((i = 0; i < CASES; ++i)); do
  args=(--t-end 0.2)
  for ((k = RANDOM % 4; k > 0; --k)); do read -ra a <<<"$(pick "${bs_good[@]}")"; args+=("${a[@]}"); done
  fix_tip
  case $((RANDOM % 4)) in
    0) check "0|1" bottle-sim "${args[@]}" ;;
    1) read -ra a <<<"$(pick "${bs_bad[@]}")"; check 2 bottle-sim "${args[@]}" "${a[@]}" ;;
    2) check 2 bottle-sim "${args[@]}" "$(pick --dt --m1 --rtol --t-end --gravity)" "$(bad_number)" ;;
    3) check 4 bottle-sim "${args[@]}" -o "$T/nodir/x.csv" ;;
  esac
done

# ---- brt-gen ----
bg_good=("--land-vz -3:0.5:-1" "--horizon 0.4" "--dt 0.02" "--gravity 9.81" "--drag 0.01"
  "--dz-range -1:1" "--pitch-range 0:60deg" "--vmax 5" "--max-memory 64M" "-q" "--quiet")
bg_bad=("--land-vr 0.2:1e-300:1" "--dt 1e-300" "--dt 0" "--horizon -1" "--drag -1" "--land-vr 0.2:0:1"
  "--land-vz 1:0.5:2" "--pitch-range 2:1" "--vmax 0" "--max-memory 1K" "--dt 5")
for ((i = 0; i < CASES; ++i)); do
  args=(--land-vr 0.5:0.5:1.5 --horizon 0.3 --dt 0.05)
  for ((k = RANDOM % 3; k > 0; --k)); do read -ra a <<<"$(pick "${bg_good[@]}")"; args+=("${a[@]}"); done
  fix_tip
  case $((RANDOM % 4)) in
    0) check "0|1" brt-gen "${args[@]}" -o b.tkb ;;
    1) read -ra a <<<"$(pick "${bg_bad[@]}")"; check 2 brt-gen "${args[@]}" "${a[@]}" -o b.tkb ;;
    2) check 2 brt-gen "${args[@]}" "$(pick --dt --horizon --gravity --drag --vmax)" "$(bad_number)" -o b.tkb ;;
    3) check 4 brt-gen "${args[@]}" -o "$T/nodir/b.tkb" ;;
  esac
done

# ---- flip-solve ----
fs_good=("--land-z 0" "--land-pitch -90deg" "--turn ccw" "--lp pinv" "--pinv-solver simplex"
  "--vz-grid 8" "--vz-tol 1e-5" "--no-cartesian-limit" "--no-rotation-limit" "--release-impulse"
  "--m1 0.03" "--bottle-axis z" "--point-mass" "--threads 1" "-q" "--quiet" "--land-x 0.8"
  "--cartesian-limit" "--cart-rot-speed-max 3" "--release-force 1,0" "--release-duration 0.01"
  "--tip @TIP" "--output f.csv")
fs_bad=("--land-z -1e308" "--land-pitch -90" "--grid-step 0" "--base-q $Q" "--vz-grid 1" "--vz-tol 0"
  "--m1 -1" "--gravity 0" "--bottle-axis w" "--lp x" "--release-node 3" "--max-axis-tilt 90"
  "--flipset - --output -" "--q 0,0")
for ((i = 0; i < CASES; ++i)); do
  args=(--q $Q)
  for ((k = RANDOM % 3; k > 0; --k)); do read -ra a <<<"$(pick "${fs_good[@]}")"; args+=("${a[@]}"); done
  fix_tip
  case $((RANDOM % 5)) in
    0) check "0|1" flip-solve "${args[@]}" ;;
    1) read -ra a <<<"$(pick "${fs_bad[@]}")"; check 2 flip-solve "${args[@]}" "${a[@]}" ;;
    2) check 2 flip-solve "${args[@]}" "$(pick --land-z --vz-tol --m2 --length --cart-speed-max)" "$(bad_number)" ;;
    3) check 2 flip-solve --grid 2,4,6 --grid-step "$(pick 1e-20 1e-10 1e-6)" ;;
    4) check 3 flip-solve "${args[@]}" --limits "$T/missing.yaml" ;;
  esac
done

# ---- hedgehog-build ----
hb_good=("--phi -60:30:60deg" "--gamma 20:25:70deg" "--no-cartesian-limit" "--lp pinv" "--bin tolerance"
  "--keep 2" "--threads 1" "--sv-min 0.05" "--joint-margin 0.05" "--shard 2/3" "--robot fr3"
  "--mesh-joints 2,3,4,5,6" "--sv-jacobian linear" "--tip @TIP" "--quiet")
hb_bad=("--dq 0" "--dq -1" "--keep 0" "--threads 0" "--d 0.8:0.2:0.2" "--z 0:0:1" "--gamma 100:5:200deg"
  "--lp nope" "--bin x" "--shard 3/2" "--shard 0/2" "--sv-min -1" "--joint-margin -0.1" "--kind mobile"
  "--max-memory 1K")
for ((i = 0; i < CASES; ++i)); do
  args=(--dq 0.8 --d 0.2:0.2:0.8 --z 0.2:0.2:0.8 -q)
  for ((k = RANDOM % 3; k > 0; --k)); do read -ra a <<<"$(pick "${hb_good[@]}")"; args+=("${a[@]}"); done
  fix_tip
  case $((RANDOM % 5)) in
    0) check "0|1" hedgehog-build "${args[@]}" -o h.tkb ;;
    1) read -ra a <<<"$(pick "${hb_bad[@]}")"; check 2 hedgehog-build "${args[@]}" "${a[@]}" -o h.tkb ;;
    2) check 2 hedgehog-build "${args[@]}" "$(pick --dq --sv-min --joint-margin --tol)" "$(bad_number)" -o h.tkb ;;
    3) check 3 hedgehog-build "${args[@]}" --limits "$T/missing.yaml" -o h.tkb ;;
    4) check 4 hedgehog-build "${args[@]}" -o "$T/nodir/h.tkb" ;;
  esac
done

# ---- hedgehog-query ----
"$BIN/brt-gen" -q --land-vr 0.2:0.2:3 --land-vz -5:0.2:-0.5 -o "$T/qb.tkb" || fail "sample BRT for the query"
"$BIN/hedgehog-build" -q --dq 0.6 -o "$T/qh.tkb" || fail "sample hedgehog for the query"
head -c 1000 "$T/qh.tkb" >"$T/qtrunc.tkb"
printf '1 0.4 0\n# a comment\n0.8,-0.3,0.1\n' >"$T/qt.txt"
hq_good=("--match sorted" "--match vectorized" "--brt-bin tolerance" "--z-tol 0.02" "--gamma-tol 0.5deg"
  "--tol 0.1" "--margin 0.05" "--select speed" "--select landing" "--all" "--max-candidates 8" "--raw"
  "--stoppable" "--format jsonl" "--target 10,0,0" "--target 0.5,-0.5,-0.2" "--stats" "--match-only"
  "--verbose" "--quiet" "--targets $T/qt.txt" "--tip @TIP" "--output q2.csv")
hq_bad=("--method nope" "--match x" "--tol 0" "--tol -1" "--margin -1" "--max-candidates 0" "--select x"
  "--z-tol 0" "--gamma-tol 0" "--format xml" "--target 1,2" "--raw --method mobile" "--brt-bin x")
ROWS_ON_1=1  # its rows are written whether or not a target is reached
for ((i = 0; i < CASES; ++i)); do
  args=(--hedgehog "$T/qh.tkb" --brt "$T/qb.tkb" --target 1,0.4,0 -q)
  for ((k = RANDOM % 3; k > 0; --k)); do read -ra a <<<"$(pick "${hq_good[@]}")"; args+=("${a[@]}"); done
  fix_tip
  case $((RANDOM % 6)) in
    0) check "0|1" hedgehog-query "${args[@]}" -o q.csv ;;
    1) read -ra a <<<"$(pick "${hq_bad[@]}")"; check 2 hedgehog-query "${args[@]}" "${a[@]}" -o q.csv ;;
    2) check 2 hedgehog-query "${args[@]}" "$(pick --tol --margin --z-tol --gamma-tol)" "$(bad_number)" -o q.csv ;;
    3) check 3 hedgehog-query "${args[@]}" --hedgehog "$(pick "$T/missing.tkb" "$T/qtrunc.tkb" "$T/qb.tkb")" -o q.csv ;;
    4) check 3 hedgehog-query "${args[@]}" --method direct -o q.csv ;;  # a fixed hedgehog
    5) check 4 hedgehog-query "${args[@]}" "$(pick -o --throwset)" "$T/nodir/q.out" ;;
  esac
done

ROWS_ON_1=

# ---- throw-traj ----
"$BIN/hedgehog-query" --hedgehog "$T/qh.tkb" --brt "$T/qb.tkb" --target 1,0.4,0 -q -o /dev/null --throwset "$T/tts.tkb" ||
  fail "sample THROWSET for throw-traj"
tt_good=("--rate 500" "--release-delay 0.02" "--no-cartesian-limit" "--select duration" "--robot fr3"
  "--start 0,-0.785398,0,-2.356194,0,1.570796,0.785398" "--samples s.csv" "--tip @TIP"
  "--quiet" "--output t2.tkb")
tt_bad=("--rate 0" "--rate 1e6" "--release-delay -1" "--release-delay 11" "--q 1,2" "--start 0,0"
  "--select x" "--row 0")
for ((i = 0; i < CASES; ++i)); do
  args=(--q 0,-0.3,0,-2.2,0,2.0,0.785 --dq 0,0.5,0,0.8,0,-0.5,0 -q)
  for ((k = RANDOM % 3; k > 0; --k)); do read -ra a <<<"$(pick "${tt_good[@]}")"; args+=("${a[@]}"); done
  fix_tip
  case $((RANDOM % 6)) in
    0) check "0|1" throw-traj "${args[@]}" -o t.tkb ;;
    1) read -ra a <<<"$(pick "${tt_bad[@]}")"; check 2 throw-traj "${args[@]}" "${a[@]}" -o t.tkb ;;
    2) check 2 throw-traj "${args[@]}" "$(pick --rate --release-delay)" "$(bad_number)" -o t.tkb ;;
    3) check 3 throw-traj "${args[@]}" --limits "$T/missing.yaml" -o t.tkb ;;
    4) check 4 throw-traj "${args[@]}" "$(pick -o --csv)" "$T/nodir/t.out" ;;
    5) want="0|1"; [[ " ${args[*]} " == *" fr3 "* ]] && want=3  # a Panda THROWSET for the FR3: refused
       check "$want" throw-traj --input "$T/tts.tkb" "${args[@]:4}" -o t.tkb ;;
  esac
done

# ---- throw-sim ----
"$BIN/throw-traj" --q 0.1606,0.1445,0,-1.1045,0,2.6144,-0.2835 --dq 0.6716,-1.9533,0,1.6669,0,0.6433,0 \
  --no-cartesian-limit -q -o "$T/st.tkb" || fail "sample trajectory for throw-sim"
head -c 600 "$T/st.tkb" >"$T/sttrunc.tkb"
ts_good=("--target 1.2,0,0" "--box-size 0.3,0.3,0.1" "--ground-z -0.6" "--radius 0.025" "--mass 0.1"
  "--friction 0.5,0.005,0.0001" "--solref 0.02,1" "--solimp 0.9,0.95,0.001" "--condim 1" "--timestep 0.002"
  "--finger-speed 0.1" "--gripper-delay 0.01" "--release-delay 0.01" "--speed-scale 0.9" "--trials 2"
  "--release-jitter 0.005" "--speed-noise 0.01" "--seed 3" "--trace tr.csv" "--format jsonl" "--threads 1"
  "--throw 0" "-o s.tkb" "--max-memory 64M" "--tip @TIP" "--quiet" "--output s2.csv")
ts_bad=("--radius 0" "--radius 0.05" "--mass -1" "--friction 1,2" "--condim 2" "--timestep 0" "--timestep 0.1"
  "--finger-speed 0" "--gripper-delay -1" "--release-delay 2" "--speed-scale 0" "--speed-scale 2" "--trials 0"
  "--release-jitter -1" "--seed -1" "--format xml" "--throw 5" "--target 0,0.05,0" "--ground-z 1"
  "--box-size 0,1,1" "--max-memory 1" "--max-memory 0")
ROWS_ON_1=1  # its rows are written whether or not the ball ends in the box
for ((i = 0; i < CASES; ++i)); do
  args=(--input "$T/st.tkb" --target 1.2,0,0 --timestep 0.004 -q -o s.csv)
  for ((k = RANDOM % 3; k > 0; --k)); do read -ra a <<<"$(pick "${ts_good[@]}")"; args+=("${a[@]}"); done
  fix_tip
  case $((RANDOM % 5)) in
    0) check "0|1" throw-sim "${args[@]}" ;;
    1) read -ra a <<<"$(pick "${ts_bad[@]}")"; check 2 throw-sim "${args[@]}" "${a[@]}" ;;
    2) check 2 throw-sim "${args[@]}" "$(pick --radius --mass --timestep --speed-scale --release-jitter)" "$(bad_number)" ;;
    3) check 3 throw-sim "${args[@]}" -i "$(pick "$T/missing.tkb" "$T/sttrunc.tkb" "$T/qh.tkb")" ;;
    4) check 4 throw-sim "${args[@]}" "$(pick -o --trace)" "$T/nodir/s.out" ;;
  esac
done
ROWS_ON_1=

# ---- tk-info / tk-dump ----
"$BIN/brt-gen" -o "$T/b.tkb" --land-vr 0.5:0.5:1.5 --horizon 0.3 --dt 0.05 -q || fail "sample BRT"
head -c 100 "$T/b.tkb" >"$T/trunc.tkb"
printf 'not a tkb file at all\n' >"$T/junk.tkb"
for ((i = 0; i < CASES; ++i)); do
  case $((RANDOM % 6)) in
    0) read -ra a <<<"$(pick "" --json "--get tool" "--get command")"; check 0 tk-info "${a[@]}" "$T/b.tkb" ;;
    1) f=$(pick "$T/trunc.tkb" "$T/junk.tkb" "$T/missing.tkb")
       if [ $((RANDOM % 2)) -eq 0 ]; then check 3 tk-info "$f"; else check 3 tk-dump "$f" states; fi ;;
    2) check 0 tk-dump "$T/b.tkb" states $(pick "" --csv --long --wide) ;;
    3) check 0 tk-dump "$T/b.tkb" states --npy "$(pick -o --output)" x.npy ;;
    4) check 3 tk-dump "$T/b.tkb" "$(pick nosuch vmax xyz)" ;;
    5) check 2 tk-dump "$T/b.tkb" states "$(pick --npy --bogus "--csv --npy" "-o")" ;;
  esac
done

[ $fails -eq 0 ] && echo "cli_property: all checks passed ($CASES cases per tool)"
exit $((fails > 0))
