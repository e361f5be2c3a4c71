#!/usr/bin/env bash
# Runs the .tkb reader fuzzer for a bounded time on a seed corpus of valid files written by
# make_sample_tkb; fails (non-zero) on any crash, sanitizer report or timeout.
# Usage: run_fuzz_tkb.sh BIN_DIR [SECONDS]
set -eu
bin=$1
seconds=${2:-15}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/corpus"
"$bin/make_sample_tkb" "$work/corpus/brt.tkb"
"$bin/make_sample_tkb" "$work/corpus/one.tkb" --rows 1 --kind HEDGEHOG
"$bin/make_sample_tkb" "$work/corpus/none.tkb" --rows 0 --kind FLIPSET
cd "$work"  # crash-* reproducers land here and are printed by libFuzzer
"$bin/fuzz_tkb_reader" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096 \
  -print_final_stats=1 corpus 2>&1 | tail -n 25
exit "${PIPESTATUS[0]}"
