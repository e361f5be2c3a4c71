#!/usr/bin/env bash
# `cmake --install` into a temporary prefix, then use it as a user would: every installed file
# in its place (headers, the soname'd library, the CMake package and pkg-config files, a man page
# and bash completion per tool, docs, scripts), the man pages carry every option of --help, a
# tiny downstream project builds with find_package(throwkit) and with pkg-config and runs, and
# the installed tools run from the prefix.
#   Usage: install_tree.sh BUILD_DIR SOURCE_DIR
set -u
build=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
p=$tmp/prefix
# A sanitizer build installs an instrumented library: its users compile with the same flags.
san=()
grep -qx 'THROWKIT_SANITIZE:BOOL=ON' "$build/CMakeCache.txt" && san=(-fsanitize=address,undefined)

cmake --install "$build" --prefix "$p" >"$tmp/install.log" 2>&1 || { cat "$tmp/install.log"; echo "FAIL: cmake --install"; exit 1; }
libdir=$(sed -n 's/^libdir=\${prefix}\///p' "$p"/lib*/pkgconfig/throwkit.pc 2>/dev/null)
[ -n "$libdir" ] || { echo "FAIL: no throwkit.pc under $p/lib*/pkgconfig"; exit 1; }
mapfile -t tools <"$build/throwkit-tools.txt"   # every tool this build has (written by CMake)
[ ${#tools[@]} -ge 8 ] || fail "found only ${#tools[@]} tools in $build/throwkit-tools.txt"

# ---- the installed tree ----------------------------------------------------------------------
for f in include/throwkit/io/tkb.hpp include/throwkit/core/version.hpp include/throwkit/hedgehog/hedgehog_file.hpp \
         "$libdir/cmake/throwkit/throwkitConfig.cmake" "$libdir/cmake/throwkit/throwkitConfigVersion.cmake" \
         "$libdir/cmake/throwkit/throwkitTargets.cmake" share/doc/throwkit/README.md share/doc/throwkit/LICENSE \
         share/doc/throwkit/CITATION.cff share/doc/throwkit/docs/FORMAT.md share/throwkit/scripts/data.mk \
         share/throwkit/scripts/plot_hedgehog.sh share/throwkit/robots/panda.urdf share/throwkit/grids/hedgehog-fixed.grid; do
  [ -f "$p/$f" ] || fail "not installed: $f"
done
[ -z "$(find "$p/include" -name '*.cpp' -o -name '*.in')" ] || fail "sources installed under include/"
version=$(sed -n 's/^Version: //p' "$p/$libdir/pkgconfig/throwkit.pc")
real=$p/$libdir/libthrowkit.so.$version
[ -f "$real" ] && [ ! -L "$real" ] || fail "no libthrowkit.so.$version"
soname=$(readelf -d "$real" | sed -n 's/.*Library soname: \[\(.*\)\].*/\1/p')
[ "$soname" = "libthrowkit.so.${version%.*}" ] || fail "soname '$soname', want libthrowkit.so.${version%.*}"
[ -L "$p/$libdir/$soname" ] && [ -L "$p/$libdir/libthrowkit.so" ] || fail "libthrowkit.so / $soname links missing"
grep -qx "prefix=$p" "$p/$libdir/pkgconfig/throwkit.pc" || fail "throwkit.pc prefix is not the install prefix"
for t in "${tools[@]}"; do
  [ -x "$p/bin/$t" ] || fail "not installed: bin/$t"
  [ -f "$p/share/bash-completion/completions/$t" ] || fail "no bash completion for $t"
  page=$p/share/man/man1/$t.1
  [ -f "$page" ] || { fail "no man page for $t"; continue; }
  # Every long option of --help is in the page (roff writes '-' as '\-').
  for o in $("$p/bin/$t" --help | grep -oE -- '--[a-z0-9][a-z0-9-]*' | sort -u); do
    grep -qF -- "${o//-/\\-}" "$page" || fail "$t.1 lacks $o"
  done
  grep -q "^\.TH ${t^^} 1 " "$page" || fail "$t.1: no .TH header"
  if command -v groff >/dev/null; then
    warn=$(groff -man -Tutf8 -ww -z "$page" 2>&1)
    [ -z "$warn" ] || fail "$t.1: groff warns: $warn"
    groff -man -Tutf8 "$page" 2>/dev/null | grep -q "Exit status\|Exit 0\|exit status" || fail "$t.1: formatted page has no exit statuses"
  fi
done

# ---- the installed tools run from the prefix (rpath, shipped data) -----------------------------
( cd "$tmp" && "$p/bin/brt-gen" -q -o "$tmp/brt.tkb" --land-vr 1 --land-vz -3 ) || fail "installed brt-gen"
[ "$("$p/bin/tk-info" --get gravity "$tmp/brt.tkb")" = 9.81 ] || fail "installed tk-info --get gravity"
( cd "$tmp" && env -u THROWKIT_SHARE "$p/bin/hedgehog-build" --robot fr3 --dq 0.9 --d 0.4:0.2:0.6 --z 0.4:0.2:0.6 \
    --phi 0:30:30deg --gamma 30:15:45deg -q -o "$tmp/fr3.tkb" ) || fail "installed hedgehog-build --robot fr3 (shipped data)"
[ "$("$p/bin/tk-info" --get robot "$tmp/fr3.tkb")" = "$p/share/throwkit/robots/fr3.urdf" ] ||
  fail "installed hedgehog-build did not use the installed share folder: $("$p/bin/tk-info" --get robot "$tmp/fr3.tkb")"

# ---- downstream project: find_package(throwkit) -------------------------------------------------
cmake -S "$src/tests/downstream" -B "$tmp/ds" -DCMAKE_PREFIX_PATH="$p" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_CXX_FLAGS="${san[*]}" >"$tmp/ds.log" 2>&1 &&
  cmake --build "$tmp/ds" >>"$tmp/ds.log" 2>&1 || { cat "$tmp/ds.log"; fail "downstream CMake project did not build"; }
if [ -x "$tmp/ds/downstream" ]; then
  out=$("$tmp/ds/downstream" "$tmp/ds.tkb") || fail "downstream (CMake) run: exit $?"
  [ "$out" = "throwkit $version kind=DOWNSTREAM speed=0.2 v[2]=0.3" ] || fail "downstream (CMake) printed '$out'"
  "$p/bin/tk-info" --json "$tmp/ds.tkb" | /usr/bin/python3 -c 'import json,sys; d=json.load(sys.stdin); sys.exit(d["kind"]!="DOWNSTREAM")' ||
    fail "installed tk-info --json of the downstream file"
  ldd "$tmp/ds/downstream" | grep -q "$p/$libdir/libthrowkit.so" || fail "downstream does not load the installed library"
fi

# ---- downstream with pkg-config -----------------------------------------------------------------
if flags=$(PKG_CONFIG_PATH="$p/$libdir/pkgconfig" pkg-config --cflags --libs throwkit); then
  # shellcheck disable=SC2086  # flags are words
  g++ -O1 "${san[@]}" "$src/tests/downstream/main.cpp" -o "$tmp/ds-pc" $flags -Wl,-rpath,"$p/$libdir" 2>"$tmp/pc.log" ||
    { cat "$tmp/pc.log"; fail "downstream did not build with pkg-config"; }
  [ -x "$tmp/ds-pc" ] && { [ "$("$tmp/ds-pc" "$tmp/pc.tkb")" = "throwkit $version kind=DOWNSTREAM speed=0.2 v[2]=0.3" ] ||
    fail "downstream (pkg-config) output"; }
else
  fail "pkg-config --cflags --libs throwkit failed"
fi

# ---- bash completion: options from --help, choice words, for every tool --------------------------
comp=$p/share/bash-completion/completions/tk-dump
# shellcheck disable=SC1090
out=$(bash -c 'source "$1"; shift
  complete -p "$@" >/dev/null || exit 9
  PATH=$0:$PATH
  COMP_WORDS=(tk-info --j); COMP_CWORD=1; _throwkit_complete tk-info; echo "info: ${COMPREPLY[*]}"
  COMP_WORDS=(tk-dump f.tkb vmax --format ""); COMP_CWORD=4; _throwkit_complete tk-dump; echo "format: ${COMPREPLY[*]}"
  COMP_WORDS=(hedgehog-build --lp ""); COMP_CWORD=2; _throwkit_complete hedgehog-build; echo "lp: ${COMPREPLY[*]}"' \
  "$p/bin" "$comp" "${tools[@]}") || fail "completion script: not every tool registered (exit $?)"
printf '%s\n' "$out" | grep -qx "info: --json" || fail "completion of 'tk-info --j': $out"
printf '%s\n' "$out" | grep -qx "format: csv jsonl npy" || fail "completion of 'tk-dump --format': $out"
printf '%s\n' "$out" | grep -qx "lp: pinv full" || fail "completion of 'hedgehog-build --lp': $out"

[ $fails -eq 0 ] && echo "install_tree: all checks passed"
exit $((fails > 0))
