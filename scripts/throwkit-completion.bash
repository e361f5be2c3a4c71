# Bash completion for the throwkit tools (installed as
# PREFIX/share/bash-completion/completions/TOOL for every tool; or `source` this file).
# Options come from the tool's own --help, so they cannot drift: `--` completes the long options,
# the value of an option whose help line lists its words ("csv, jsonl or npy", "pinv|full")
# completes those words, anything else completes file names.

_throwkit_tool_help() {
  local tool=$1 var
  var=_throwkit_help_${tool//[^a-zA-Z0-9]/_}
  if [ -z "${!var-}" ]; then
    printf -v "$var" '%s' "$("$tool" --help 2>/dev/null)"
  fi
  printf '%s\n' "${!var}"
}

# The words of an option's value from its help line: "a|b|c" or "a, b or c" after the metavar.
_throwkit_choices() {
  local help=$1 opt=$2 line
  line=$(printf '%s\n' "$help" | grep -E -- "^ +(-[a-zA-Z], )?$opt( |=)" | head -n1)
  [ -n "$line" ] || return 0
  line=${line#*"$opt"}
  if [[ $line =~ ([a-z0-9_-]+(\|[a-z0-9_-]+)+) ]]; then
    printf '%s\n' "${BASH_REMATCH[1]//|/ }"
  elif [[ $line =~ ([a-z0-9_-]+(, [a-z0-9_-]+)*\ or\ [a-z0-9_-]+) ]]; then
    local words=${BASH_REMATCH[1]//,/}
    printf '%s\n' "${words// or / }"
  fi
}

_throwkit_complete() {
  local tool=$1 cur=${COMP_WORDS[COMP_CWORD]} prev=""
  [ "$COMP_CWORD" -gt 0 ] && prev=${COMP_WORDS[COMP_CWORD - 1]}
  local help
  help=$(_throwkit_tool_help "$tool")
  COMPREPLY=()
  if [[ $cur == -* ]]; then
    local opts
    opts=$(printf '%s\n' "$help" | grep -oE -- '(^|[ ,])--[a-z0-9][a-z0-9-]*' | sed -E 's/^[ ,]//' | sort -u)
    mapfile -t COMPREPLY < <(compgen -W "$opts" -- "$cur")
    return 0
  fi
  if [[ $prev == --* ]]; then
    local words
    words=$(_throwkit_choices "$help" "$prev")
    if [ -n "$words" ]; then
      mapfile -t COMPREPLY < <(compgen -W "$words" -- "$cur")
      return 0
    fi
  fi
  compopt -o filenames 2>/dev/null
  mapfile -t COMPREPLY < <(compgen -f -- "$cur")
}

complete -F _throwkit_complete brt-gen hedgehog-build hedgehog-query throw-traj flip-solve bottle-sim tk-info tk-dump
