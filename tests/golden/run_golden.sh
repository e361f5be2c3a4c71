#!/usr/bin/env bash
# Golden CLI outputs: each case's output is compared byte for byte with tests/golden/CASE.txt.
# In outputs of files written by the tools, volatile text (the version, the command line with
# build paths, and the size and checksum that depend on them) is masked before comparing.
#   Usage: run_golden.sh BIN_DIR GOLDEN_DIR
#   Regenerate: TK_REGEN=1 ctest --test-dir build -R golden   (then review `git diff tests/golden`)
set -u
bin=$(cd "$1" && pwd) golden=$(cd "$2" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0

mask() {
  sed -E -e 's/^meta version=.*/meta version=<masked>/' -e 's/^meta command=.*/meta command=<masked>/' \
         -e 's/^size [0-9]+$/size <masked>/' -e 's/^checksum crc32c 0x[0-9a-f]{8} ok$/checksum crc32c <masked> ok/'
}

# check CASE raw|masked COMMAND...: runs COMMAND in the scratch folder, compares with CASE.txt.
check() {
  local name=$1 how=$2; shift 2
  if [ "$how" = masked ]; then
    (cd "$tmp" && "$@") 2>&1 | mask >"$tmp/$name.out"
  else
    (cd "$tmp" && "$@") >"$tmp/$name.out" 2>&1
  fi
  if [ -n "${TK_REGEN:-}" ]; then
    cp "$tmp/$name.out" "$golden/$name.txt"
    echo "golden: wrote $name.txt"
  elif ! diff -u "$golden/$name.txt" "$tmp/$name.out"; then
    echo "FAIL: golden $name differs (TK_REGEN=1 ctest -R golden rewrites it)"
    fails=$((fails + 1))
  fi
}

# Small deterministic inputs, named relative to the scratch folder.
"$bin/make_sample_tkb" "$tmp/sample.tkb" || { echo "FAIL: make_sample_tkb"; exit 1; }
(cd "$tmp" && "$bin/brt-gen" -q -o brt.tkb --land-vr 0.5:0.5:1 --land-vz -3:1:-2 --horizon 0.3 --dt 0.1) ||
  { echo "FAIL: brt-gen"; exit 1; }

check tk-info-help raw "$bin/tk-info" --help
check tk-dump-help raw "$bin/tk-dump" --help
check tk-info-sample raw "$bin/tk-info" sample.tkb
check tk-info-brt masked "$bin/tk-info" brt.tkb
check tk-dump-brt-states raw bash -c "'$bin/tk-dump' brt.tkb states | head -n 6"
check tk-dump-sample-table raw "$bin/tk-dump" sample.tkb table
check tk-info-json-sample raw "$bin/tk-info" --json sample.tkb
check tk-dump-sample-jsonl raw "$bin/tk-dump" sample.tkb idx --format jsonl

[ $fails -eq 0 ] && echo "golden: all outputs match"
exit $((fails > 0))
