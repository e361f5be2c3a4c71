#!/usr/bin/env bash
# hedgehog-query command line: targets from --target, --targets and stdin; bad lines become
# 'invalid' rows and the batch goes on; unreachable-only runs exit 1 with rows written; every
# bad input (missing or wrong-kind file, mismatched robot, NaN target, bad option) gives one
# stderr line, its exit status and no output file; the THROWSET file and JSON Lines are readable.
# Usage: cli_hedgehog_query.sh BIN_DIR SHARE_DIR
set -u
bin=$1
share=$2
hq=$bin/hedgehog-query
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

grid="--z 0:0.1:1.2 --phi -90:30:90deg --gamma 20:10:70deg --dq 0.4 --no-cartesian-limit -q"
"$bin/brt-gen" -q --land-vr 0.1:0.1:4 --land-vz -8:0.1:-0.5 -o "$tmp/brt.tkb" || fail "brt-gen"
# shellcheck disable=SC2086
"$bin/hedgehog-build" $grid --d 0:0.1:1.2 -o "$tmp/hh.tkb" || fail "hedgehog-build fixed"
# shellcheck disable=SC2086
"$bin/hedgehog-build" $grid --kind mobile -o "$tmp/hm.tkb" || fail "hedgehog-build mobile"
base=(--hedgehog "$tmp/hh.tkb" --brt "$tmp/brt.tkb")

# expect_error STATUS ARGS...: exit STATUS, one stderr line "hedgehog-query: ...", no output file.
expect_error() {
  local want=$1; shift
  rm -rf "$tmp/out"; mkdir "$tmp/out"
  "$hq" -o "$tmp/out/rows.csv" "$@" </dev/null >"$tmp/stdout" 2>"$tmp/stderr"
  local got=$?
  [ "$got" -eq "$want" ] || fail "'$*': exit $got, want $want ($(head -c 300 "$tmp/stderr"))"
  [ "$(wc -l <"$tmp/stderr")" -eq 1 ] || fail "'$*': stderr is not one line: $(cat "$tmp/stderr")"
  grep -q '^hedgehog-query: ' "$tmp/stderr" || fail "'$*': message lacks 'hedgehog-query: '"
  [ -z "$(ls -A "$tmp/out")" ] || fail "'$*': wrote $(ls -A "$tmp/out")"
}
expect_error 2 "${base[@]}" --target 1,nan,0
expect_error 2 "${base[@]}" --target 1,2
expect_error 2 "${base[@]}" --target 1,0,0 --method sideways
expect_error 2 "${base[@]}" --target 1,0,0 --match fastest
expect_error 2 "${base[@]}" --target 1,0,0 --tol 0
expect_error 2 "${base[@]}" --target 1,0,0 --margin -1
expect_error 2 "${base[@]}" --target 1,0,0 --select cheapest
expect_error 2 --brt "$tmp/brt.tkb" --target 1,0,0                       # no hedgehog
expect_error 3 --hedgehog "$tmp/missing.tkb" --brt "$tmp/brt.tkb" --target 1,0,0
expect_error 3 --hedgehog "$tmp/brt.tkb" --brt "$tmp/brt.tkb" --target 1,0,0  # wrong kind
expect_error 3 --hedgehog "$tmp/hh.tkb" --brt "$tmp/hh.tkb" --target 1,0,0
expect_error 3 --hedgehog "$tmp/hm.tkb" --brt "$tmp/brt.tkb" --target 1,0,0   # mobile for expanded
expect_error 3 "${base[@]}" --method direct --target 1,0,0                    # fixed for direct
expect_error 3 "${base[@]}" --targets "$tmp/none.txt"
cp "$share/robots/panda.urdf" "$tmp/other.urdf" && echo "<!-- changed -->" >>"$tmp/other.urdf"
expect_error 3 "${base[@]}" --robot "$tmp/other.urdf" --target 1,0,0
grep -q "SHA-256" "$tmp/stderr" || fail "robot mismatch message: $(cat "$tmp/stderr")"
head -c 5000 "$tmp/hh.tkb" >"$tmp/trunc.tkb"
expect_error 3 --hedgehog "$tmp/trunc.tkb" --brt "$tmp/brt.tkb" --target 1,0,0

# A batch from stdin with a bad line, a far target and reachable ones.
printf '# box positions\n1.0 0.3 0.0\n\n0.8,-0.5,-0.3\n1 2\n10 0 0\n' >"$tmp/targets.txt"
"$hq" "${base[@]}" <"$tmp/targets.txt" >"$tmp/rows.csv" 2>"$tmp/err"; st=$?
[ $st -eq 0 ] || fail "batch: exit $st ($(cat "$tmp/err"))"
[ "$(wc -l <"$tmp/rows.csv")" -eq 5 ] || fail "batch: want header + 4 rows, got $(cat "$tmp/rows.csv")"
head -1 "$tmp/rows.csv" | grep -q '^target_x,target_y,target_z,status,n_candidates,q1,' || fail "header"
[ "$(cut -d, -f4 "$tmp/rows.csv" | tail -n +2 | tr '\n' ' ')" = "ok ok invalid unreachable " ] ||
  fail "statuses: $(cut -d, -f4 "$tmp/rows.csv" | tr '\n' ' ')"
grep -q 'stdin:5: expected 3 numbers' "$tmp/err" || fail "bad line not reported with its number: $(cat "$tmp/err")"
# land_err (column 27) of every ok row is at most 1 mm.
awk -F, 'NR > 1 && $4 == "ok" && !($27 <= 1e-3) { bad = 1 } END { exit bad }' "$tmp/rows.csv" || fail "land_err > 1 mm"

# Unreachable only: exit 1, the rows are still written.
"$hq" "${base[@]}" --target 10,0,0 -o "$tmp/far.csv" -v 2>"$tmp/err"; st=$?
[ $st -eq 1 ] || fail "far target: exit $st"
grep -q ',unreachable,' "$tmp/far.csv" || fail "far target row missing"
grep -q 'too far' "$tmp/err" || fail "--verbose reason: $(cat "$tmp/err")"

# THROWSET, JSON Lines, --all, every matcher, raw answers, direct and mobile methods.
"$hq" "${base[@]}" --target 1,0.3,0 --target 0.8,-0.5,-0.3 --all --throwset "$tmp/t.tkb" --format jsonl \
  -o "$tmp/rows.jsonl" -q || fail "throwset run"
"$bin/tk-info" "$tmp/t.tkb" | grep -q '^kind THROWSET' || fail "THROWSET kind"
[ "$("$bin/tk-dump" "$tmp/t.tkb" throws --csv | tail -n +2 | wc -l)" -eq "$(wc -l <"$tmp/rows.jsonl")" ] ||
  fail "THROWSET rows differ from the printed rows"
/usr/bin/python3 -c "
import json, sys
rows = [json.loads(l) for l in open('$tmp/rows.jsonl')]
assert len(rows) > 2 and all(r['status'] == 'ok' and r['land_err'] <= 1e-3 for r in rows), rows[:1]
" || fail "JSON Lines do not parse or hold an unverified throw"
for m in iterative sorted vectorized indexed; do
  "$hq" "${base[@]}" --target 1,0.3,0 --match $m -q -o "$tmp/m_$m.csv" || fail "--match $m"
  grep -q ',ok,' "$tmp/m_$m.csv" || fail "--match $m found nothing"
done
"$hq" "${base[@]}" --target 1,0.3,0 --raw -q -o "$tmp/raw.csv" || fail "--raw"
grep -q ',raw,' "$tmp/raw.csv" || fail "--raw status"
"$hq" --hedgehog "$tmp/hm.tkb" --brt "$tmp/brt.tkb" --method direct --target 1,0.3,0 -q -o "$tmp/d.csv"
[ $? -le 1 ] || fail "--method direct"
"$hq" --hedgehog "$tmp/hm.tkb" --brt "$tmp/brt.tkb" --method mobile --target 3,1,0 -q -o "$tmp/mob.csv" ||
  fail "--method mobile"
head -1 "$tmp/mob.csv" | grep -q ',base_x,base_y,reason$' || fail "mobile columns"
# A bad line: an invalid row with empty target fields and the line in a comma-free reason; an
# unreachable box says why; a throw's row has no reason.
printf '1 0.3 0\nfoo, bar\n10 0 0\n' | "$hq" "${base[@]}" -q -o "$tmp/inv.csv"
[ "$(head -1 "$tmp/inv.csv" | awk -F, '{ print $NF }')" = reason ] || fail "no reason column: $(head -1 "$tmp/inv.csv")"
[ "$(awk -F, 'NR > 1 { print NF }' "$tmp/inv.csv" | sort -u)" = "$(head -1 "$tmp/inv.csv" | awk -F, '{ print NF }')" ] ||
  fail "rows of other widths than the header (a comma in a reason?)"
awk -F, '$4 == "invalid" { found = 1; if ($1 != "" || $2 != "" || $3 != "" || $NF !~ /^line 2: /) bad = 1 }
  END { exit !(found && !bad) }' "$tmp/inv.csv" || fail "invalid row: $(grep invalid "$tmp/inv.csv")"
awk -F, '$4 == "unreachable" { found = 1; if ($NF == "") bad = 1 } $4 == "ok" && $NF != "" { bad = 1 }
  END { exit !(found && !bad) }' "$tmp/inv.csv" || fail "reasons of the unreachable and ok rows: $(cat "$tmp/inv.csv")"
"$hq" --help | grep -q -- '--max-candidates' || fail "--help"

[ $fails -eq 0 ] && echo "cli_hedgehog_query: all checks passed"
exit $((fails > 0))
