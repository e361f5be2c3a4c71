# Sourced by the scripts that write a file atomically (merge-row-shards.sh and the row-sharding
# scripts that source it, man-from-help.sh): the tools' temp scheme (docs/FORMAT.md, "Writing").
#   temp_file OUT   creates an empty temp file in OUT's folder, NAME.tmp.HOST.PID.RANDOM (NAME
#                   cut so the whole fits 255 bytes, RANDOM 12 letters or digits), exclusively
#                   (mktemp: never through a file or link already at that name), and prints its
#                   path; its mode is that of a new file (0666 less the umask); exit status 4
#                   with mktemp's message when it cannot.
# A tool writing into that folder later removes it if it is left behind (this host's, the PID
# gone, over an hour old).
temp_file() {
  local LC_ALL=C dir=. name=$1 host suffix
  case $1 in */*) dir=${1%/*} name=${1##*/} ;; esac
  host=$(uname -n | cut -d. -f1 | sed 's/[^A-Za-z0-9_-]/_/g' | cut -c1-32)
  suffix=".tmp.${host:-host}.$$.XXXXXXXXXXXX"
  [ $((${#name} + ${#suffix})) -le 255 ] || name=${name:0:$((255 - ${#suffix}))}
  local t mode
  t=$(mktemp "$dir/$name$suffix") || return 4
  # mktemp makes it 0600; the output gets the mode a new file gets (0666 less the umask), as the tools'
  mode=$(printf '%o' $((0666 & ~$(umask))))
  chmod "$mode" "$t" || { rm -f "$t"; return 4; }
  echo "$t"
}
