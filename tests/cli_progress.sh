#!/usr/bin/env bash
# Progress with ETA (issue 13): on a terminal, every long run draws the shared bar on stderr
# ("TOOL: PHASE [###...]  NN% ETA N s", redrawn with '\r', cleared at the end): brt-gen,
# flip-solve grids, throw-traj and hedgehog-query batches, hedgehog-build (Progress::render: test_hedgehog_grid); with stderr
# redirected to a file or with -q, nothing of it. The terminal is `script`'s pseudo-terminal.
#   Usage: cli_progress.sh BIN_DIR SHARE_DIR
set -u
bin=$(cd "$1" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# Runs long enough (over a second, the bar's delay) on 2 shared cores, short enough for CTest.
BRT=(--drag 0.3 --land-vr 0.1:0.1:4 --land-vz -8:0.1:-0.5 --horizon 2)
FLIP=(--grid 2,4,6 --grid-step 0.05 --base-q 0,0,0,0,0,0,0.785398 --no-cartesian-limit --threads 1)

# on_tty NAME CMD...: runs CMD with a terminal as stdout and stderr; the screen bytes in NAME.tty.
on_tty() {
  local name=$1; shift
  local cmd
  printf -v cmd '%q ' "$@"
  script -qec "$cmd" /dev/null >"$tmp/$name.tty" 2>&1 </dev/null
}

# check_bar TOOL PHASE NAME: the screen shows a bar with ETA for PHASE, then clears it.
check_bar() {
  local tool=$1 phase=$2 name=$3
  grep -aqE "$tool: $phase \[[#.]{30}\] +[0-9]+% ETA [0-9]+ s" "$tmp/$name.tty" ||
    fail "$name: no '$tool: $phase [...] NN% ETA N s' bar on the terminal: $(tr '\r' '\n' <"$tmp/$name.tty" | head -c 300)"
  grep -aq $'\r\033\[K' "$tmp/$name.tty" || fail "$name: the bar is not cleared at the end"
}

cd "$tmp" || exit 1
on_tty brt "$bin/brt-gen" "${BRT[@]}" -o brt.tkb || fail "brt-gen on a terminal: exit $?"
check_bar brt-gen "landing velocities" brt
on_tty flip "$bin/flip-solve" "${FLIP[@]}" -o flips.csv || fail "flip-solve on a terminal: exit $?"
check_bar flip-solve configurations flip
[ -s flips.csv ] || fail "flip-solve on a terminal wrote no rows"
grep -aq ETA flips.csv && fail "flip-solve: the bar went into the output file"

# throw-traj: a THROWSET batch of copies of one release state, sized from a 1000-row probe's own
# time so that it plans for about 3 s, over the bar's 1 s delay, on any build.
row="0 0.2 0 -1.8 0 2.0 0.8   0 1.2 0 1.0 0 0.5 0   1.0 0.0 0.0"
for _ in $(seq 1000); do echo "$row"; done >rows.txt
"$bin/make_throwset" probe.tkb <rows.txt || fail "make_throwset"
t0=$(date +%s.%N)
"$bin/throw-traj" -q -i probe.tkb -o probe_t.tkb || fail "throw-traj probe: exit $?"
t1=$(date +%s.%N)
n=$(awk -v a="$t0" -v b="$t1" 'BEGIN { n = int(3 * 1000 / (b - a + 1e-3)) + 1; if (n > 100000) n = 100000; print n }')
for _ in $(seq "$n"); do echo "$row"; done >rows.txt
"$bin/make_throwset" ts.tkb <rows.txt || fail "make_throwset"
on_tty traj "$bin/throw-traj" -i ts.tkb -o tt.tkb || fail "throw-traj on a terminal: exit $?"
check_bar throw-traj "release states" traj
"$bin/throw-traj" -i ts.tkb -o tt2.tkb 2>"$tmp/traj.err" || fail "throw-traj (stderr to a file): exit $?"
grep -aq 'ETA' "$tmp/traj.err" && fail "throw-traj drew a bar into a file"
[ "$(wc -l <"$tmp/traj.err")" -eq $((n + 1)) ] || fail "throw-traj stderr to a file: $(wc -l <"$tmp/traj.err") lines, want $n rows + summary"

# hedgehog-build (the first tool with the bar): binning, then the directions.
on_tty hb "$bin/hedgehog-build" --dq 0.25 --threads 1 -o hb.tkb || fail "hedgehog-build on a terminal: exit $?"
check_bar hedgehog-build "(binning|directions)" hb

# hedgehog-query: a batch of targets against the drag BRT (each target a few ms in Release, far
# more under the sanitizers); the rows are the same with and without the bar. The batch is sized
# from a 20-target probe's own planning time (--stats: the batch alone, not the start-up and file
# loading, which dominate under the sanitizers) so that it plans for about 2.5 s, over the bar's
# 1 s delay, on any build. The targets repeat the probe's, so each costs what the probe measured.
targets() { awk -v n="$1" 'BEGIN { for (i = 0; i < n; i++) printf "%.3f %.3f %.3f\n", 0.6 + (i % 20) * 0.05, -0.5, -0.3 }'; }
targets 20 >probe.txt
"$bin/hedgehog-query" --hedgehog hb.tkb --brt brt.tkb --targets probe.txt --stats -q -o probe.csv 2>probe.err ||
  fail "hedgehog-query probe: exit $? ($(cat probe.err))"
us_per_target=$(sed -nE 's/.* = ([0-9.]+) us per target;.*/\1/p' probe.err)
[ -n "$us_per_target" ] || { fail "no batch time in the probe's --stats: $(cat probe.err)"; us_per_target=1000; }
n=$(awk -v u="$us_per_target" 'BEGIN { n = int(2.5e6 / u) + 1; if (n < 20) n = 20; if (n > 20000) n = 20000; print n }')
targets $n >targets.txt
on_tty hq "$bin/hedgehog-query" --hedgehog hb.tkb --brt brt.tkb --targets targets.txt -o hq.csv ||
  fail "hedgehog-query on a terminal: exit $?"
check_bar hedgehog-query targets hq
"$bin/hedgehog-query" --hedgehog hb.tkb --brt brt.tkb --targets targets.txt -o hq2.csv 2>"$tmp/hq.err" ||
  fail "hedgehog-query (stderr to a file): exit $?"
grep -aq 'ETA' "$tmp/hq.err" && fail "hedgehog-query drew a bar into a file"
cmp -s hq.csv hq2.csv || fail "hedgehog-query rows differ with and without the bar"

# -q on a terminal: no bar. stderr to a file: no bar (only the summary line).
on_tty brtq "$bin/brt-gen" "${BRT[@]}" -q -o brt-q.tkb || fail "brt-gen -q: exit $?"
grep -aq ETA "$tmp/brtq.tty" && fail "brt-gen -q drew a bar"
"$bin/brt-gen" "${BRT[@]}" -o brt2.tkb 2>"$tmp/brt.err" || fail "brt-gen (stderr to a file): exit $?"
grep -aq 'ETA\|\[#' "$tmp/brt.err" && fail "brt-gen drew a bar into a file: $(head -c 200 "$tmp/brt.err")"
[ "$(wc -l <"$tmp/brt.err")" -eq 1 ] || fail "brt-gen stderr to a file: want only the summary line, got $(cat "$tmp/brt.err")"
"$bin/flip-solve" "${FLIP[@]}" -o flips2.csv 2>"$tmp/flip.err" || fail "flip-solve (stderr to a file): exit $?"
grep -aq 'ETA' "$tmp/flip.err" && fail "flip-solve drew a bar into a file"
cmp -s flips.csv flips2.csv || fail "flip-solve output differs with and without the bar"
[ "$("$bin/tk-dump" brt.tkb states | md5sum)" = "$("$bin/tk-dump" brt2.tkb states | md5sum)" ] ||
  fail "brt-gen states differ with and without the bar"

[ $fails -eq 0 ] && echo "cli_progress: all checks passed"
exit $((fails > 0))
