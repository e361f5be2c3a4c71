#!/usr/bin/env bash
# hedgehog-build CLI: help/version, a small build, shards + merge, every error case
# (one line on stderr, its exit status, nothing written), and Ctrl-C leaving no file.
# $1 = bin dir, $2 = share dir.
set -u
BIN=$1
SHARE=$2
HB=$BIN/hedgehog-build
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
ko() { echo "FAIL: $*" >&2; fail=1; }

# Small, fast grid for every run below.
SMALL=(--dq 0.6 --d 0.2:0.1:0.8 --z 0.2:0.1:0.8 --phi -60:30:60deg --gamma 20:25:70deg -q)

# expect STATUS OUT MESSAGE-REGEX -- ARGS...: exit status, one stderr line matching, no OUT file.
expect() {
  local want=$1 out=$2 re=$3
  shift 4
  "$HB" "$@" >"$T/stdout" 2>"$T/stderr"
  local rc=$?
  [ "$rc" = "$want" ] || ko "'$*' exit $rc, want $want: $(cat "$T/stderr")"
  [ "$(wc -l <"$T/stderr")" = 1 ] || ko "'$*' stderr is not one line: $(cat "$T/stderr")"
  grep -Eq "^hedgehog-build: .*$re" "$T/stderr" || ko "'$*' message '$(cat "$T/stderr")' !~ $re"
  [ ! -e "$out" ] || ko "'$*' wrote $out"
  ls "$T" | grep -q '\.tmp\.' && ko "'$*' left a temp file"
  rm -f "$out"
}

# --help / --version on stdout, exit 0.
"$HB" --help >"$T/help" 2>"$T/err" || ko "--help failed"
[ -s "$T/err" ] && ko "--help wrote to stderr"
for opt in --robot --limits --base --tip --kind --d --z --phi --gamma --dq --joint-margin --mesh-joints \
           --sv-min --bin --tol --lp --no-cartesian-limit --keep --threads --shard --merge --max-memory \
           --output --quiet --version Example; do
  grep -q -- "$opt" "$T/help" || ko "--help does not mention $opt"
done
"$HB" --version | grep -q throwkit || ko "--version"

# A small build: HEDGEHOG file with the documented arrays and metadata.
"$HB" "${SMALL[@]}" -o "$T/h.tkb" || ko "small build failed"
"$BIN/tk-info" "$T/h.tkb" >"$T/info" || ko "tk-info on the hedgehog failed"
for word in HEDGEHOG vmax config configs tip_pos dq_max config_mesh_index robot_sha256 lp cap mesh_size; do
  grep -q "$word" "$T/info" || ko "tk-info does not show $word"
done
grep -q "1.7" "$T/info" || ko "the default cap (1.7 m/s) is not in the metadata"

# Shards merged equal the unsharded build array for array.
for k in 1 2 3; do "$HB" "${SMALL[@]}" --shard $k/3 --threads $k -o "$T/s$k.tkb" || ko "shard $k"; done
"$HB" --merge "$T/s2.tkb" "$T/s3.tkb" "$T/s1.tkb" -o "$T/m.tkb" -q || ko "merge failed"
for a in vmax config configs tip_pos dq_max config_mesh_index; do
  cmp -s <("$BIN/tk-dump" "$T/h.tkb" $a --csv) <("$BIN/tk-dump" "$T/m.tkb" $a --csv) || ko "merged $a differs"
done

# Errors: usage (2), bad input (3); nothing written.
expect 2 "$T/x.tkb" "missing -o" -- "${SMALL[@]}"
expect 2 "$T/x.tkb" "dq" -- "${SMALL[@]}" --dq 0 -o "$T/x.tkb"
expect 2 "$T/x.tkb" "dq" -- "${SMALL[@]}" --dq -0.1 -o "$T/x.tkb"
expect 2 "$T/x.tkb" "--z" -- "${SMALL[@]}" --z 1:0.05:0 -o "$T/x.tkb"
expect 2 "$T/x.tkb" "--phi" -- "${SMALL[@]}" --phi 0:0:1 -o "$T/x.tkb"
expect 2 "$T/x.tkb" "--sv-jacobian" -- "${SMALL[@]}" --sv-jacobian both -o "$T/x.tkb"
expect 2 "$T/x.tkb" "shard" -- "${SMALL[@]}" --shard 3/2 -o "$T/x.tkb"
expect 2 "$T/x.tkb" "shard" -- "${SMALL[@]}" --shard 0/2 -o "$T/x.tkb"
expect 2 "$T/x.tkb" "unknown option" -- "${SMALL[@]}" --frobnicate -o "$T/x.tkb"
expect 2 "$T/x.tkb" "--lp" -- "${SMALL[@]}" --lp simplex -o "$T/x.tkb"
expect 2 "$T/x.tkb" "--bin" -- "${SMALL[@]}" --bin closest -o "$T/x.tkb"
expect 3 "$T/x.tkb" "nope.urdf" -- "${SMALL[@]}" --robot "$T/nope.urdf" -o "$T/x.tkb"
echo "<robot name='broken'><link" >"$T/bad.urdf"
expect 3 "$T/x.tkb" "bad.urdf" -- "${SMALL[@]}" --robot "$T/bad.urdf" -o "$T/x.tkb"
expect 3 "$T/x.tkb" "no_such_link" -- "${SMALL[@]}" --tip no_such_link -o "$T/x.tkb"
expect 2 "$T/x.tkb" "needs about .* GiB" -- "${SMALL[@]}" --dq 0.05 --max-memory 1M -o "$T/x.tkb"
expect 3 "$T/x.tkb" "missing" -- --merge "$T/s1.tkb" "$T/s2.tkb" -o "$T/x.tkb"
expect 3 "$T/x.tkb" "also given" -- --merge "$T/s1.tkb" "$T/s1.tkb" "$T/s2.tkb" -o "$T/x.tkb"
"$HB" "${SMALL[@]}" --shard 3/3 --sv-min 0.2 -o "$T/odd.tkb" || ko "odd shard"
expect 3 "$T/x.tkb" "sv_min" -- --merge "$T/s1.tkb" "$T/s2.tkb" "$T/odd.tkb" -o "$T/x.tkb"
"$HB" "${SMALL[@]}" --shard 3/3 --lp pinv -o "$T/odd.tkb" || ko "odd shard"
expect 3 "$T/x.tkb" "'lp'" -- --merge "$T/s1.tkb" "$T/s2.tkb" "$T/odd.tkb" -o "$T/x.tkb"
expect 3 "$T/x.tkb" "info: " -- --merge "$T/info" -o "$T/x.tkb"
# Bad --merge inputs: missing, not a .tkb, truncated, one corrupted byte, another kind, a folder.
expect 3 "$T/x.tkb" "nope.tkb: cannot open" -- --merge "$T/nope.tkb" -o "$T/x.tkb"
printf 'garbage\n' >"$T/garbage.tkb"
expect 3 "$T/x.tkb" "garbage.tkb: not a throwkit file" -- --merge "$T/garbage.tkb" -o "$T/x.tkb"
head -c 2000 "$T/s1.tkb" >"$T/trunc.tkb"
expect 3 "$T/x.tkb" "trunc.tkb: truncated" -- --merge "$T/trunc.tkb" "$T/s2.tkb" "$T/s3.tkb" -o "$T/x.tkb"
cp "$T/s1.tkb" "$T/corrupt.tkb"
printf '\x5a' | dd of="$T/corrupt.tkb" bs=1 seek=3000 conv=notrunc 2>/dev/null
expect 3 "$T/x.tkb" "corrupt.tkb: checksum mismatch" -- --merge "$T/corrupt.tkb" "$T/s2.tkb" "$T/s3.tkb" -o "$T/x.tkb"
"$BIN/make_sample_tkb" "$T/brt.tkb" || ko "make_sample_tkb"
expect 3 "$T/x.tkb" "brt.tkb: is a BRT file, need a HEDGEHOG file" -- --merge "$T/brt.tkb" -o "$T/x.tkb"
mkdir "$T/dir.tkb"
expect 3 "$T/x.tkb" "dir.tkb: is a directory" -- --merge "$T/dir.tkb" -o "$T/x.tkb"
# Bad robot model and limits profile files.
head -c 300 "$SHARE/robots/panda.urdf" >"$T/trunc.urdf"
expect 3 "$T/x.tkb" "trunc.urdf: not a valid URDF" -- "${SMALL[@]}" --robot "$T/trunc.urdf" -o "$T/x.tkb"
expect 3 "$T/x.tkb" "s1.tkb: not a valid URDF" -- "${SMALL[@]}" --urdf "$T/s1.tkb" -o "$T/x.tkb"
expect 3 "$T/x.tkb" "dir.tkb: is a directory, not a URDF" -- "${SMALL[@]}" --robot "$T/dir.tkb" -o "$T/x.tkb"
expect 3 "$T/x.tkb" "nope.limits: cannot open limits profile" -- "${SMALL[@]}" --limits "$T/nope.limits" -o "$T/x.tkb"
echo "garbage" >"$T/garbage.limits"
expect 3 "$T/x.tkb" "garbage.limits: line 1: expected 'key = value'" -- "${SMALL[@]}" --limits "$T/garbage.limits" -o "$T/x.tkb"
echo "cartesian_speed_max = nan" >"$T/nan.limits"
expect 3 "$T/x.tkb" "nan.limits: line 1: cartesian_speed_max: 'nan' is not a finite number" -- "${SMALL[@]}" --limits "$T/nan.limits" -o "$T/x.tkb"
expect 3 "$T/x.tkb" "s1.tkb: line 1: not a text file" -- "${SMALL[@]}" --limits "$T/s1.tkb" -o "$T/x.tkb"
expect 3 "$T/x.tkb" "dir.tkb: is a directory, not a limits profile" -- "${SMALL[@]}" --limits "$T/dir.tkb" -o "$T/x.tkb"
echo "cartesian_speed_max = 1.7" >"$T/nolinks.limits"
expect 2 "$T/x.tkb" "no --base/--tip given and the limits profile .*nolinks.limits names none" -- "${SMALL[@]}" --limits "$T/nolinks.limits" -o "$T/x.tkb"
# NaN / inf / overflowing numbers on the command line: exit 2.
expect 2 "$T/x.tkb" "--dq: 'nan' is not a finite number" -- "${SMALL[@]}" --dq nan -o "$T/x.tkb"
expect 2 "$T/x.tkb" "--tol: 'inf' is not a finite number" -- "${SMALL[@]}" --tol inf -o "$T/x.tkb"
expect 2 "$T/x.tkb" "--sv-min" -- "${SMALL[@]}" --sv-min -inf -o "$T/x.tkb"
expect 2 "$T/x.tkb" "--z" -- "${SMALL[@]}" --z 0:nan:1 -o "$T/x.tkb"
expect 2 "$T/x.tkb" "--gamma" -- "${SMALL[@]}" --gamma 20:5:1e400deg -o "$T/x.tkb"
expect 2 "$T/x.tkb" "--joint-margin" -- "${SMALL[@]}" --joint-margin nan -o "$T/x.tkb"
expect 2 "$T/x.tkb" "--max-memory" -- "${SMALL[@]}" --max-memory infG -o "$T/x.tkb"
expect 2 "$T/x.tkb" "--keep" -- "${SMALL[@]}" --keep 0 -o "$T/x.tkb"
expect 2 "$T/x.tkb" "--threads" -- "${SMALL[@]}" --threads 1.5 -o "$T/x.tkb"
# The chain-end aliases shared with flip-solve build the same hedgehog.
"$HB" "${SMALL[@]}" --urdf "$SHARE/robots/panda.urdf" --base-link panda_link0 --tip-link panda_grasptarget \
  -o "$T/alias.tkb" || ko "build with --urdf/--base-link/--tip-link"
cmp -s <("$BIN/tk-dump" "$T/h.tkb" vmax) <("$BIN/tk-dump" "$T/alias.tkb" vmax) || ko "alias build differs"
# Nothing in the grid: exit 1 (ran fine, no solution), nothing written.
expect 1 "$T/x.tkb" "no configuration" -- "${SMALL[@]}" --z 5:0.1:6 -o "$T/x.tkb"

# Ctrl-C / SIGTERM during a long build: no output, no temp file.
set -m  # job control: background jobs would otherwise start with SIGINT ignored
for sig in INT TERM; do
  rm -f "$T/long.tkb"
  "$HB" --dq 0.15 --bin tolerance --threads 1 -q -o "$T/long.tkb" 2>/dev/null &
  pid=$!
  sleep 1.5
  kill -$sig $pid
  wait $pid 2>/dev/null
  [ -e "$T/long.tkb" ] && ko "SIG$sig left $T/long.tkb"
  ls "$T" | grep -q '\.tmp\.' && ko "SIG$sig left a temp file"
done
set +m

exit $fail
