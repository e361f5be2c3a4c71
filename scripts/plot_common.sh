# Shared by the plot scripts (sourced, not run): one behaviour for every one of them.
#   plot_usage N_MIN "$@"   -h/--help: the script's header comment, exit 0; fewer than N_MIN
#                           arguments: the same on stderr, exit 2
#   plot_png PNG            PNG must end in .png, name no folder, and its folder must exist and be
#                           writable (exit 2); nothing is ever written to standard output
#   plot_need_gnuplot       exit 4 when gnuplot is missing
#   plot_render SCRIPT PNG  runs gnuplot on SCRIPT (a file whose 'set output' is $PLOT_TMP/out.png)
#                           and moves the picture onto PNG only when gnuplot succeeded (exit 4
#                           when it failed or the move did)
#   plot_die STATUS MSG     one line "NAME: MSG" on stderr, exit STATUS
# Exit statuses: 2 bad command line, 3 bad or unreadable input, 4 gnuplot missing or failed or
# the picture not written.
# Sets PLOT_ME (the script's name) and PLOT_TMP (a temporary folder removed on exit).
PLOT_ME=$(basename "$0")
PLOT_TMP=$(mktemp -d "${TMPDIR:-/tmp}/${PLOT_ME%.sh}.XXXXXX")
trap 'rm -rf "$PLOT_TMP"' EXIT

plot_die() { echo "$PLOT_ME: $2" >&2; exit "$1"; }

plot_usage() {
  local need=$1; shift
  # the header: the comment lines after the shebang, up to the first line that is not a comment
  local help; help=$(sed -n '2,/^[^#]/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//')
  if [ $# -ge 1 ] && { [ "$1" = "-h" ] || [ "$1" = "--help" ]; }; then printf '%s\n' "$help"; exit 0; fi
  if [ $# -lt "$need" ]; then printf '%s\n' "$help" >&2; exit 2; fi
}

plot_png() {
  local png=$1 dir
  case $png in *.png) ;; *) plot_die 2 "'$png': the output must end in .png" ;; esac
  [ -d "$png" ] && plot_die 2 "'$png' is a folder"
  dir=$(dirname -- "$png")
  [ -d "$dir" ] || plot_die 2 "'$dir': no such folder for the output"
  [ -w "$dir" ] && [ ! -e "$png" -o -w "$png" ] || plot_die 2 "'$png': cannot write there"
}

plot_need_gnuplot() { command -v gnuplot >/dev/null || plot_die 4 "gnuplot not found (Debian: apt-get install gnuplot)"; }

plot_render() {
  local script=$1 png=$2
  gnuplot "$script" >"$PLOT_TMP/gnuplot.out" 2>&1 ||
    plot_die 4 "gnuplot failed: $(grep -v '^\s*$' "$PLOT_TMP/gnuplot.out" | tail -1)"
  [ -s "$PLOT_TMP/out.png" ] || plot_die 4 "gnuplot wrote no picture"
  mv -f "$PLOT_TMP/out.png" "$png" 2>"$PLOT_TMP/mv.err" || plot_die 4 "$png: cannot write: $(tail -1 "$PLOT_TMP/mv.err")"
}
