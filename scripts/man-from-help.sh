#!/usr/bin/env bash
# Writes a tool's man page (section 1) from its own --help and --version text, so the page and
# the help cannot drift: run at build time by CMake for every tool (build/man/TOOL.1).
#   Usage: man-from-help.sh TOOL_BINARY OUT.1 [SEE_ALSO_TOOL...]
set -euo pipefail
[ $# -ge 2 ] || { echo "usage: man-from-help.sh TOOL_BINARY OUT.1 [SEE_ALSO_TOOL...]" >&2; exit 2; }
tool=$1 out=$2
shift 2
name=$(basename "$tool")
help=$("$tool" --help)
version=$("$tool" --version | sed -n 's/^.*(throwkit \(.*\))$/\1/p')
[ -n "$version" ] || { echo "man-from-help.sh: $name --version has no '(throwkit VERSION)'" >&2; exit 1; }
# Readers that stop early (head, awk's exit) read here-strings, never a pipe: a writer still
# writing into a closed pipe dies of SIGPIPE, which pipefail turns into a failed build (seen
# once in CI for throw-sim's long help).
# SYNOPSIS: the "Usage:" line and the indented lines that repeat the tool's name after it.
n_usage=$(awk -v t="$name" 'NR == 1 { n = 1; next } $1 == t && /^ / { n++; next } { exit } END { print n }' <<<"$help")
usage=$(head -n "$n_usage" <<<"$help" | sed -e '1s/^Usage: //' -e 's/^ *//')
[ "${help:0:7}" = "Usage: " ] || { echo "man-from-help.sh: $name --help does not start with 'Usage: '" >&2; exit 1; }
# NAME: the first sentence (up to ': ' or '. X') of the description paragraph that follows.
summary=$(tail -n +"$((n_usage + 1))" <<<"$help" | awk 'NF == 0 { done = 1 } !done { printf "%s%s", (NR > 1 ? " " : ""), $0 }' |
  sed -e 's/: .*$//' -e 's/\. [A-Z(].*$//' -e 's/[.:]$//')
# roff: a backslash is \e; a line starting with '.' or "'" would be a request, \& keeps it text.
roff() { sed -e 's/\\/\\e/g' -e "s/^\\([.']\\)/\\\\\\&\\1/" -e 's/-/\\-/g'; }
. "$(dirname "${BASH_SOURCE[0]}")/temp_file.sh"
tmp=$(temp_file "$out") || exit 4
trap 'rm -f "$tmp"' EXIT
{
  printf '.TH %s 1 "" "throwkit %s" "throwkit manual"\n' "$(printf '%s' "$name" | tr a-z A-Z)" "$version"
  printf '.SH NAME\n%s \\- %s\n' "$(printf '%s' "$name" | roff)" "$(printf '%s' "$summary" | roff)"
  printf '.SH SYNOPSIS\n'
  printf '%s\n' "$usage" | while IFS= read -r line; do
    printf '.B %s\n%s\n.br\n' "$(printf '%s' "$name" | roff)" "$(printf '%s' "${line#"$name"}" | sed 's/^ //' | roff)"
  done
  printf '.SH DESCRIPTION\nThe text of\n.B %s \\-\\-help\n(generated from it):\n.PP\n.nf\n' "$(printf '%s' "$name" | roff)"
  printf '%s\n' "$help" | tail -n +"$((n_usage + 1))" | roff
  printf '.fi\n'
  if [ $# -gt 0 ]; then
    printf '.SH SEE ALSO\n'
    see=""
    for t in "$@"; do [ "$t" = "$name" ] || see="$see${see:+, }\\fB$(printf '%s' "$t" | roff)\\fR(1)"; done
    printf '%s\n' "$see"
  fi
  printf '.SH VERSION\nthrowkit %s\n' "$(printf '%s' "$version" | roff)"
} >"$tmp"
mv "$tmp" "$out"
trap - EXIT
