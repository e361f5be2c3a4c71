#!/usr/bin/env bash
# The plot scripts (issue 8): --help prints the usage (exit 0); too few arguments exit 2; an
# output that is not a writable .png path exits 2 before anything runs, and no PNG byte ever goes
# to standard output; bad input exits 3 (flip grid joints that were not swept: an empty plot);
# each script draws a real PNG from a small run of its tool.
#   Usage: cli_plot_scripts.sh BIN_DIR SHARE_DIR SCRIPTS_DIR
set -u
BIN=$(cd "$1" && pwd)
export THROWKIT_SHARE=$2
S=$(cd "$3" && pwd)
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
command -v gnuplot >/dev/null || { echo "cli_plot_scripts: gnuplot is missing (scripts/install-deps.sh installs it)"; exit 1; }

# expect STATUS SCRIPT ARGS...: the status; for a failure one stderr line naming the script and
# an empty standard output.
expect() {
  local want=$1 script=$2; shift 2
  BIN=$BIN bash "$S/$script" "$@" >"$T/out" 2>"$T/err"
  local st=$?
  [ $st -eq "$want" ] || { fail "$script $*: exit $st, want $want ($(head -c 300 "$T/err"))"; return; }
  if [ "$want" -ne 0 ]; then
    [ ! -s "$T/out" ] || fail "$script $*: wrote $(wc -c <"$T/out") bytes to standard output"
  fi
  if [ "$want" -gt 2 ]; then
    [ "$(wc -l <"$T/err")" -eq 1 ] && grep -q "^$script: " "$T/err" || fail "$script $*: stderr '$(cat "$T/err")'"
  fi
}
is_png() { [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "$1 is not a PNG"; }

# Small runs of the tools for each script's input.
cd "$T" || exit 1
"$BIN/throw-traj" --q 0,0.2,0,-1.8,0,2.0,0.8 --dq 0,1.2,0,1.0,0,0.5,0 --release-delay 0.03 -q --samples traj.csv ||
  fail "throw-traj"
"$BIN/flip-solve" --grid 2,4,6 --grid-step 0.25 --base-q 0,0,0,0,0,0,0.785398 --no-cartesian-limit --threads 1 -q \
  -o flips.csv || fail "flip-solve grid"
"$BIN/hedgehog-build" --dq 0.6 --d 0:0.2:1.2 --z 0:0.2:1.2 -q -o hh.tkb || fail "hedgehog-build"
"$BIN/throw-traj" --q 0.1606,0.1445,0,-1.1045,0,2.6144,-0.2835 --dq 0.6716,-1.9533,0,1.6669,0,0.6433,0 \
  --no-cartesian-limit -q -o t0.tkb || fail "throw-traj for throw-sim"
"$BIN/throw-sim" -i t0.tkb --target 1.2,0,0 -q -o /dev/null --trace trace.csv 2>/dev/null  # a miss is fine here
mkdir q; echo "not a bench folder" >q/readme

for s in plot_bottle_fig46.sh plot_flip_grid.sh plot_hedgehog.sh plot_query.sh plot_sim.sh plot_trajectory.sh; do
  expect 0 "$s" --help
  grep -q "scripts/$s" "$T/out" || fail "$s --help: no usage line: $(head -3 "$T/out")"
  expect 2 "$s"
done
# Outputs that cannot be written: no .png, a missing folder, a folder.
expect 2 plot_trajectory.sh traj.csv out.txt
expect 2 plot_trajectory.sh traj.csv missing/out.png
expect 2 plot_sim.sh trace.csv "$T"
expect 2 plot_flip_grid.sh flips.csv missing/out.png
expect 2 plot_hedgehog.sh hh.tkb missing/out.png
expect 2 plot_bottle_fig46.sh missing/out.png "$BIN"
expect 2 plot_query.sh q missing
# Bad input.
expect 3 plot_trajectory.sh flips.csv t.png
expect 3 plot_trajectory.sh traj.csv t.png 7
expect 3 plot_sim.sh traj.csv s.png
expect 3 plot_sim.sh trace.csv s.png 5
expect 3 plot_flip_grid.sh traj.csv f.png
expect 3 plot_flip_grid.sh flips.csv f.png 2 4 7      # joint 7 was not swept
expect 2 plot_flip_grid.sh flips.csv f.png 2 4 9
expect 3 plot_hedgehog.sh t0.tkb h.png
expect 3 plot_query.sh q
expect 3 plot_bottle_fig46.sh b.png "$T"
ls ./*.png >/dev/null 2>&1 && fail "a failed run left $(ls ./*.png)"
# Real pictures.
expect 0 plot_trajectory.sh traj.csv traj.png && is_png traj.png
expect 0 plot_flip_grid.sh flips.csv flips.png && is_png flips.png
expect 0 plot_flip_grid.sh flips.csv flips642.png 6 4 2 && is_png flips642.png
expect 0 plot_hedgehog.sh hh.tkb hh.png 0.6,0.6 && is_png hh.png
expect 0 plot_bottle_fig46.sh fig46.png "$BIN" && is_png fig46.png
expect 0 plot_sim.sh trace.csv sim.png && is_png sim.png

[ $fails -eq 0 ] && echo "cli_plot_scripts: all checks passed"
exit $((fails > 0))
