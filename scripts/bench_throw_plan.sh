#!/usr/bin/env bash
# throw-plan on the 4,851-target grid x, y in linspace(-2, 2, 21), z in linspace(-2, 1, 11) and on
# random boxes, every tool with its defaults (docs/BENCHMARKS.md, "throw-plan"):
#   (a) the Panda grid: statuses, what each check refused, the chosen rank, the gap to
#       hedgehog-query's reach; throw-sim on every plan (in the box, arm contacts); the
#       independent check of every plan's 1 kHz samples (scripts/check_samples.py);
#   (b) what the scene costs: the same with --no-scene, and throw-sim on those plans;
#   (c) the cost: hedgehog-query and throw-plan on the same targets side by side, wall and CPU;
#   (d) the FR3 grid: the same as (a);
#   (e) random boxes in r 0.5-2 m, z -1.5-1 m (azimuth uniform, 1000 boxes, fixed seed).
#   scripts/bench_throw_plan.sh [BIN_DIR [OUT_DIR]]     (OUT_DIR keeps the data)
set -euo pipefail
BIN=$(cd "${1:-build/bin}" && pwd)
OUT=${2:-$(mktemp -d)}
SHARE=$(cd "$(dirname "$0")/../share" && pwd)
CHECK="/usr/bin/python3 $(cd "$(dirname "$0")" && pwd)/check_samples.py"
mkdir -p "$OUT"
cd "$OUT"
echo "bench_throw_plan: $(nproc) cores, data in $OUT"

[ -s grid.txt ] || awk 'BEGIN { for (i = 0; i < 21; i++) for (j = 0; j < 21; j++) for (k = 0; k < 11; k++)
  printf "%.10g %.10g %.10g\n", -2 + 0.2 * i, -2 + 0.2 * j, -2 + 0.3 * k }' >grid.txt
[ -s random.txt ] || awk 'BEGIN { srand(7); for (n = 0; n < 1000; n++) { r = 0.5 + 1.5 * rand(); a = 2 * 3.14159265358979 * rand();
  printf "%.6f %.6f %.6f\n", r * cos(a), r * sin(a), -1.5 + 2.5 * rand() } }' >random.txt
[ -s brt.tkb ] || "$BIN/brt-gen" -q -o brt.tkb
[ -s hh_panda.tkb ] || "$BIN/hedgehog-build" -q -o hh_panda.tkb
[ -s hh_fr3.tkb ] || "$BIN/hedgehog-build" -q --robot fr3 -o hh_fr3.tkb

# clear TARGETS: the targets whose box stands clear of the default pedestal (|x| > 0.3 or |y| > 0.3)
clear_count() { awk '($1 > 0.3 || $1 < -0.3 || $2 > 0.3 || $2 < -0.3)' "$1" | wc -l; }

# report NAME ROBOT HEDGEHOG TARGETS [throw-plan options]: plan, query, sim, check
report() {
  local name=$1 robot=$2 hh=$3 targets=$4
  shift 4
  echo "== $name ($robot, $targets: $(wc -l <"$targets") targets, $(clear_count "$targets") clear of the pedestal)"
  "$BIN/hedgehog-query" --hedgehog "$hh" --brt brt.tkb --targets "$targets" -q -o "$name.query.csv"
  echo "hedgehog-query reaches: $(grep -c ',ok,' "$name.query.csv") targets"
  "$BIN/throw-plan" --hedgehog "$hh" --brt brt.tkb --targets "$targets" -o "$name.plan.tkb" --rows "$name.rows.csv" \
    --samples "$name.samples.csv" "$@" 2>"$name.plan.err" || true
  cat "$name.plan.err"
  awk -F, 'NR > 1 { n[$4]++ } END { for (s in n) printf "  %s %d\n", s, n[s] }' "$name.rows.csv" | sort
  echo "  refusals of the infeasible targets' most frequent check:"
  awk -F, 'NR > 1 && $4 == "infeasible" { split($5, a, ":"); n[a[1]]++ } END { for (s in n) printf "    %s %d\n", s, n[s] }' \
    "$name.rows.csv" | sort
  echo "  chosen rank (0-based place in the query's order):"
  awk -F, 'NR > 1 && $4 == "ok" { n[$7 >= 5 ? "5+" : $7]++ } END { for (s in n) printf "    %s: %d\n", s, n[s] }' \
    "$name.rows.csv" | sort
  # the gap: reached by hedgehog-query, not planned (by status)
  paste -d, <(cut -d, -f1-4 "$name.query.csv") <(cut -d, -f4 "$name.rows.csv") | awk -F, 'NR > 1 && $4 == "ok" && $5 != "ok" { n[$5]++ }
    END { for (s in n) printf "  reached by the query, not planned: %s %d\n", s, n[s] }'
  if [ -s "$name.plan.tkb" ]; then
    "$BIN/throw-sim" -i "$name.plan.tkb" -o "$name.sim.csv" 2>"$name.sim.err" || true
    cat "$name.sim.err"
    [ -s "$name.sim.csv" ] && awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next }
      { n++; ib += $h["in_box"]; ac += $h["arm_contact"]; ha += $h["hit_arm"]; both += ($h["in_box"] == 1 && $h["arm_contact"] == 0) }
      END { printf "  simulated %d: in the box %d, arm contacts %d, ball touched the arm after release %d; in the box with no arm contact %d\n", n, ib, ac, ha, both }' \
      "$name.sim.csv" || true
    local g mx my
    g=$("$BIN/tk-info" --get ground_z "$name.plan.tkb")
    IFS=, read -r mx my < <("$BIN/tk-info" --get mount_size "$name.plan.tkb")
    local base tip
    base=$("$BIN/tk-info" --get base "$name.plan.tkb")
    tip=$("$BIN/tk-info" --get tip "$name.plan.tkb")
    { $CHECK "$name.samples.csv" "$SHARE/robots/$robot.urdf" "$SHARE/robots/$robot.limits" "$base" "$tip" "$g" "$mx" "$my" ||
        true; } | tail -5 | sed 's/^/  /'
  fi
  rm -f "$name.samples.csv"
}

# ONLY="NAME ..." runs only those parts (panda_grid panda_grid_noscene fr3_grid panda_random cost)
only() { [ -z "${ONLY:-}" ] || [[ " $ONLY " == *" $1 "* ]]; }
only panda_grid && report panda_grid panda hh_panda.tkb grid.txt
only panda_grid_noscene && report panda_grid_noscene panda hh_panda.tkb grid.txt --no-scene
only fr3_grid && report fr3_grid fr3 hh_fr3.tkb grid.txt
only panda_random && report panda_random panda hh_panda.tkb random.txt
only cost || exit 0

echo "== cost: the Panda grid, side by side, three rounds (wall s, CPU s)"
for round in 1 2 3; do
  for tool in query plan plan1; do
    case $tool in
      query) cmd=("$BIN/hedgehog-query" --hedgehog hh_panda.tkb --brt brt.tkb --targets grid.txt -q -o /dev/null) ;;
      plan) cmd=("$BIN/throw-plan" --hedgehog hh_panda.tkb --brt brt.tkb --targets grid.txt -q --rows /dev/null) ;;
      plan1) cmd=("$BIN/throw-plan" --hedgehog hh_panda.tkb --brt brt.tkb --targets grid.txt -q --rows /dev/null --threads 1) ;;
    esac
    /usr/bin/time -f "%e %U %S" -o t.$tool "${cmd[@]}" >/dev/null 2>&1 || true
  done
  read -r qw qu qs <t.query
  read -r pw pu ps <t.plan
  read -r p1w p1u p1s <t.plan1
  awk -v qw="$qw" -v qc="$(echo "$qu + $qs" | bc)" -v pw="$pw" -v pc="$(echo "$pu + $ps" | bc)" -v p1w="$p1w" -v p1c="$(echo "$p1u + $p1s" | bc)" -v r="$round" \
    'BEGIN { printf "  round %d: hedgehog-query %.2f s wall %.2f s CPU; throw-plan (all cores) %.2f s wall %.2f s CPU: wall x%.1f, CPU x%.1f; throw-plan --threads 1 %.2f s: wall x%.1f\n",
             r, qw, qc, pw, pc, pw / qw, pc / qc, p1w, p1w / qw }'
done
