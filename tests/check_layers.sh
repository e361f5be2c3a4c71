#!/usr/bin/env bash
# The library's areas are stacked as the pipeline (docs/LIBRARY.md): a file in area A may include
# throwkit headers of A itself and of the areas below A, never above; nothing in lib/ may include
# the command-line layer (tools/cli) or name its namespace. Exits 1 listing every violation.
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}
areas=(core io robot scene lp flight brt hedgehog flip query trajectory plan sim)
declare -A rank_of
for i in "${!areas[@]}"; do rank_of[${areas[$i]}]=$i; done

bad=0
while IFS= read -r f; do
  rel=${f#"$root"/lib/}
  area=${rel#*/}; area=${area%%/*}
  r=${rank_of[$area]:--1}
  if (( r < 0 )); then echo "check_layers: $rel: not inside a known area (${areas[*]})"; bad=1; continue; fi
  while IFS= read -r line; do
    [[ $line =~ \#include[[:space:]]*\"([^\"]+)\" ]] && inc=${BASH_REMATCH[1]} || continue
    case $inc in
      throwkit/*/*)
        other=${inc#throwkit/}; other=${other%%/*}; o=${rank_of[$other]:--1}
        if (( o < 0 || o > r )); then echo "check_layers: $rel includes $inc ($other is above $area)"; bad=1; fi ;;
      cli/*) echo "check_layers: $rel includes the command-line layer ($inc)"; bad=1 ;;
      throwkit/*) echo "check_layers: $rel includes $inc, which is in no area"; bad=1 ;;
    esac
  done < <(grep -E '^[[:space:]]*#include[[:space:]]*"' "$f" || true)
  if grep -nE '\bcli::|getopt' "$f" >/dev/null; then echo "check_layers: $rel uses the command line (cli:: or getopt)"; bad=1; fi
done < <(find "$root/lib/throwkit" "$root/lib/src" -type f \( -name '*.hpp' -o -name '*.cpp' -o -name '*.hpp.in' \) | sort)
(( bad == 0 )) && echo "check_layers: every include of lib/ points down the stack (${areas[*]})"
exit $bad
