#!/usr/bin/env bash
# The same situation gets the same behaviour in every tool: --help (stdout, exit 0, every long
# option of the source mentioned, an example), --version / -V, and the one-line usage errors
# (unknown option, option without its value, value given to a flag, stray argument): exit 2,
# exactly one stderr line in the shared wording, nothing on stdout, no file written.
# Usage: cli_common.sh BIN_DIR SHARE_DIR (the tools' sources are SHARE_DIR/../tools).
set -u
bin=$(cd "$1" && pwd)
src=$(cd "$2/../tools" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
tools=(brt-gen hedgehog-build hedgehog-query flip-solve bottle-sim tk-info tk-dump throw-traj throw-sim throw-plan)

# usage_error TOOL MESSAGE ARGS...: exit 2, stderr exactly "TOOL: MESSAGE", empty stdout, no file.
usage_error() {
  local tool=$1 want=$2; shift 2
  rm -rf "$tmp/w"; mkdir "$tmp/w"
  (cd "$tmp/w" && "$bin/$tool" "$@" >"$tmp/out" 2>"$tmp/err")
  local st=$?
  [ $st -eq 2 ] || fail "$tool $*: exit $st, want 2 ($(cat "$tmp/err"))"
  [ "$(cat "$tmp/err")" = "$tool: $want" ] || fail "$tool $*: stderr '$(cat "$tmp/err")', want '$tool: $want'"
  [ ! -s "$tmp/out" ] || fail "$tool $*: wrote to stdout"
  [ -z "$(ls -A "$tmp/w")" ] || fail "$tool $*: left $(ls -A "$tmp/w")"
}

for t in "${tools[@]}"; do
  [ -x "$bin/$t" ] || { fail "$t not built"; continue; }
  "$bin/$t" --help >"$tmp/help" 2>"$tmp/err"; st=$?
  [ $st -eq 0 ] || fail "$t --help: exit $st"
  [ ! -s "$tmp/err" ] || fail "$t --help wrote to stderr"
  grep -q "^Usage: $t " "$tmp/help" || fail "$t --help: no 'Usage: $t' line"
  grep -q '^Example' "$tmp/help" || fail "$t --help: no example"
  grep -qi 'exit status' "$tmp/help" || grep -q 'Exit 0' "$tmp/help" || fail "$t --help: no exit statuses"
  # Every long option the tool accepts is in its help text.
  for o in $(grep -oE '\{"[a-z0-9-]+", *(no|required)_argument' "$src/$t.cpp" | sed -E 's/\{"([^"]+)".*/\1/'); do
    grep -qE -- "--$o([^-a-z0-9]|$)" "$tmp/help" || fail "$t --help does not mention --$o"
  done
  for v in --version -V; do
    "$bin/$t" $v >"$tmp/out" 2>"$tmp/err" || fail "$t $v: exit $?"
    grep -qxE "$t \(throwkit [0-9]+\.[0-9]+\.[0-9]+[^)]*\)" "$tmp/out" || fail "$t $v: '$(cat "$tmp/out")'"
    [ ! -s "$tmp/err" ] || fail "$t $v wrote to stderr"
  done
  usage_error "$t" "unknown option '--bogus' (see --help)" --bogus
  usage_error "$t" "unknown option '--bogus' (see --help)" --bogus=1
  usage_error "$t" "unknown option '-Z' (see --help)" -Z
  usage_error "$t" "option '--help' takes no value (see --help)" --help=1
done
# Short options in a group are named one by one.
usage_error brt-gen "unknown option '-Z' (see --help)" -qZ
# Missing values: the option as it was written.
usage_error brt-gen "option '--output' needs a value (see --help)" --output
usage_error brt-gen "option '-o' needs a value (see --help)" -o
usage_error hedgehog-build "option '--output' needs a value (see --help)" --output
usage_error hedgehog-build "option '--dq' needs a value (see --help)" -o x.tkb --dq
usage_error flip-solve "option '--q' needs a value (see --help)" --q
usage_error bottle-sim "option '--t-end' needs a value (see --help)" --t-end
usage_error tk-dump "option '-o' needs a value (see --help)" f.tkb a -o
# A prefix of several options.
usage_error flip-solve "ambiguous option '--no' (--no-cartesian-limit, --no-rotation-limit; see --help)" --no
# Stray arguments.
usage_error brt-gen "unexpected argument 'stray' (see --help)" -o x.tkb stray
usage_error hedgehog-build "unexpected argument 'stray' (see --help)" -o x.tkb stray
usage_error flip-solve "unexpected argument 'stray' (see --help)" stray
usage_error bottle-sim "unexpected argument 'stray' (see --help)" --t-end 1 stray
# Missing required arguments name what is missing and point at --help.
usage_error brt-gen "missing -o FILE (see --help)"
usage_error hedgehog-build "missing -o FILE (see --help)"
usage_error flip-solve "give exactly one of --q and --grid (see --help)"
usage_error tk-info "no FILE given (see --help)"
usage_error tk-dump "need FILE and ARRAY (see --help)"

[ $fails -eq 0 ] && echo "cli_common: all checks passed"
exit $((fails > 0))
