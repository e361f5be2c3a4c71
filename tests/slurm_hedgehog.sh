#!/usr/bin/env bash
# The Slurm recipe on a REAL single-node Slurm (issue 12): starts munged, slurmctld and slurmd in
# a temporary folder (own ports, own munge socket and key, no systemd, no cgroups, no accounting),
# submits a small sharded hedgehog build through scripts/hedgehog-slurm.sh, waits (every wait has
# a timeout), and checks
#   1. the merged hedgehog's arrays equal an unsharded build's, array for array (metadata differs
#      by design), and each shard ran with the CPUs Slurm gave it (--threads = --cpus-per-task);
#   2. the merge is ONE job (no array), and a failing shard gets the merge cancelled by Slurm
#      (afterok + --kill-on-invalid-dep) instead of leaving it pending forever.
# The daemons are stopped by their PIDs on exit, whatever happened (trap).
#
# Usage: slurm_hedgehog.sh BIN_DIR SHARE_DIR        (as root; about 30-60 s)
# THROWKIT_SLURM_THEN='COMMAND' (measurements only) runs COMMAND on the live cluster at the end.
# Runs only with THROWKIT_SLURM_TEST=1 (else prints SKIPPED and exits 77, CTest's "skipped").
# Slurm missing: installs slurm-wlm and munge with apt-get (root only); only if that is not
# possible it prints SKIPPED and why, and exits 0. Any other problem is a failure (exit 1).
set -uo pipefail

if [ "${THROWKIT_SLURM_TEST:-}" != 1 ]; then
  echo "SKIPPED: the Slurm test runs only with THROWKIT_SLURM_TEST=1 (it starts daemons as root; .ci/run sets it)"
  exit 77
fi
bin=$(cd "${1:?usage: slurm_hedgehog.sh BIN_DIR SHARE_DIR}" && pwd)
share=$(cd "${2:?usage: slurm_hedgehog.sh BIN_DIR SHARE_DIR}" && pwd)
root=$(cd "$share/.." && pwd)
t_start=$(date +%s)
start_dir=$PWD
say() { echo "slurm_hedgehog: $*"; }

# --- Slurm and munge present, or installed; else SKIPPED -------------------------------------
need=(slurmctld slurmd sbatch squeue scontrol scancel sinfo munged mungekey)
have_all() { local c; for c in "${need[@]}"; do PATH=$PATH:/usr/sbin command -v "$c" >/dev/null || return 1; done; }
if ! have_all; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "SKIPPED: Slurm/munge are not installed and installing needs root (apt-get install slurm-wlm munge)"
    exit 0
  fi
  if ! command -v apt-get >/dev/null; then
    echo "SKIPPED: Slurm/munge are not installed and there is no apt-get to install slurm-wlm and munge"
    exit 0
  fi
  say "installing slurm-wlm and munge"
  if ! { DEBIAN_FRONTEND=noninteractive timeout 600 apt-get install -y -qq --no-install-recommends \
           slurm-wlm munge >/dev/null 2>&1 ||
         { timeout 300 apt-get update -qq >/dev/null 2>&1 &&
           DEBIAN_FRONTEND=noninteractive timeout 600 apt-get install -y -qq --no-install-recommends \
             slurm-wlm munge >/dev/null 2>&1; }; }; then
    echo "SKIPPED: Slurm cannot be installed here (apt-get install slurm-wlm munge failed)"
    exit 0
  fi
  have_all || { echo "SKIPPED: slurm-wlm/munge installed but their commands are missing"; exit 0; }
fi
export PATH=$PATH:/usr/sbin
if [ "$(id -u)" -ne 0 ]; then
  echo "FAIL: the Slurm test must run as root (munged runs as the munge user, the daemons as root)"
  exit 1
fi
id munge >/dev/null 2>&1 || { echo "FAIL: no munge user although munge is installed"; exit 1; }

# --- a private cluster in $tmp ---------------------------------------------------------------
tmp=$(mktemp -d /tmp/tk-slurm.XXXXXX)
chmod 755 "$tmp"
pids=()
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
cleanup() {
  local p
  # Jobs still queued or running on the private cluster first (their processes are not the
  # daemons' own: slurmstepd would outlive slurmd), then the daemons by PID.
  if [ -n "${SLURM_CONF:-}" ] && [ ${#pids[@]} -ge 3 ]; then
    timeout 10 scancel --user=root 2>/dev/null
    for _ in $(seq 1 20); do
      [ -z "$(timeout 5 squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.5
    done
  fi
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do  # up to 10 s each, then SIGKILL
    for _ in $(seq 1 100); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -0 "$p" 2>/dev/null && kill -9 "$p" 2>/dev/null
  done
  if [ "${KEEP_TMP:-}" = 1 ]; then echo "slurm_hedgehog: kept $tmp"; else rm -rf "$tmp"; fi
}
trap cleanup EXIT
trap 'exit 1' INT TERM HUP
dump_logs() {
  local f
  for f in "$tmp"/log/*.log "$tmp"/work/logs/*.out; do
    [ -f "$f" ] && { echo "--- $f (last 15 lines)"; tail -15 "$f"; }
  done
}
abort() { echo "FAIL: $*"; dump_logs; exit 1; }

# wait_for SECONDS WHAT COMMAND...: polls COMMAND every 0.5 s until it succeeds, time is up, or
# one of the daemons started so far has died.
wait_for() {
  local limit=$1 what=$2 p; shift 2
  local end=$(($(date +%s) + limit))
  until "$@" >/dev/null 2>&1; do
    [ "$(date +%s)" -lt "$end" ] || { echo "FAIL: timeout (${limit} s) waiting for $what"; return 1; }
    for p in "${pids[@]}"; do
      kill -0 "$p" 2>/dev/null || { echo "FAIL: daemon $p died while waiting for $what"; return 1; }
    done
    sleep 0.5
  done
}

# Two free TCP ports (not the default 6817/6818: another Slurm may be running here).
port_free() { ! ss -Hltn "sport = :$1" 2>/dev/null | grep -q .; }
pick_port() {
  local p
  for _ in $(seq 1 50); do
    p=$((20000 + RANDOM % 20000))
    port_free "$p" && [ "$p" != "${1:-}" ] && { echo "$p"; return; }
  done
  echo 0
}
ctld_port=$(pick_port)
slurmd_port=$(pick_port "$ctld_port")
[ "$ctld_port" != 0 ] && [ "$slurmd_port" != 0 ] || abort "no free TCP port"

mkdir -p "$tmp"/{munge,state,spool,log,run,work}
chown munge: "$tmp/munge"
chmod 755 "$tmp/munge"  # munged: the socket's folder must be searchable by all, writable by it only
key=$tmp/munge/munge.key
socket=$tmp/munge/munge.socket
mungekey --create --keyfile="$key" >/dev/null 2>&1 ||
  dd if=/dev/urandom of="$key" bs=1024 count=1 status=none || abort "cannot create a munge key"
chown munge: "$key"
chmod 400 "$key"
# munged refuses to run as root: run it as munge, in the foreground so $! is its PID.
setpriv --reuid=munge --regid=munge --clear-groups \
  munged --foreground --socket="$socket" --key-file="$key" --pid-file="$tmp/munge/munged.pid" \
  --log-file="$tmp/munge/munged.log" --seed-file="$tmp/munge/munged.seed" \
  >"$tmp/log/munged.out.log" 2>&1 &
pids+=($!)
wait_for 20 "munged's socket" test -S "$socket" ||
  { cat "$tmp/log/munged.out.log" "$tmp/munge/munged.log" 2>/dev/null; exit 1; }
wait_for 10 "a munge credential" bash -c "munge -n -S '$socket' | unmunge -S '$socket'" || exit 1

host=$(hostname -s)
# The node as slurmd sees it (CPUs, sockets, cores, threads); memory kept small on purpose.
hw=$(slurmd -C 2>/dev/null | head -1)
hwval() { sed -nE "s/.*[[:space:]]$1=([0-9]+).*/\1/p" <<<"$hw"; }
cpus=$(hwval CPUs); sockets=$(hwval SocketsPerBoard); cores=$(hwval CoresPerSocket); threads=$(hwval ThreadsPerCore)
[ -n "$cpus" ] || { cpus=$(nproc); sockets=1; cores=$cpus; threads=1; }
[ -n "$sockets" ] && [ -n "$cores" ] && [ -n "$threads" ] || { sockets=1; cores=$cpus; threads=1; }
conf=$tmp/slurm.conf
cat >"$conf" <<EOF
ClusterName=throwkit-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/run/slurmctld.pid
SlurmdPidFile=$tmp/run/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
DefMemPerCPU=100
DependencyParameters=kill_invalid_depend
ReturnToService=2
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus Sockets=$sockets CoresPerSocket=$cores ThreadsPerCore=$threads RealMemory=1000 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$conf
slurmctld -D -i -f "$conf" >"$tmp/log/slurmctld.out.log" 2>&1 &
pids+=($!)
slurmd -D -f "$conf" -N "$host" >"$tmp/log/slurmd.out.log" 2>&1 &
pids+=($!)
node_idle() { sinfo -h -n "$host" -o '%T' | grep -Eq '^(idle|mixed|allocated)'; }
wait_for 90 "the node to become idle" node_idle || { dump_logs; cat "$tmp"/log/*.out.log; exit 1; }
say "cluster up in $(($(date +%s) - t_start)) s ($cpus CPUs, ports $ctld_port/$slurmd_port)"

# job_state ID: the job's (or every array task's) state, one a line.
job_state() { scontrol show job "$1" 2>/dev/null | sed -nE 's/.*JobState=([A-Z_]+).*/\1/p'; }
# all_in ID STATE...: every task of job ID is in one of the STATEs.
all_in() {
  local s states
  states=$(job_state "$1")
  [ -n "$states" ] || return 1
  for s in $states; do [[ " ${*:2} " == *" $s "* ]] || return 1; done
}

# --- 1. a sharded build equals an unsharded one ----------------------------------------------
w=$tmp/work
cd "$w" || exit 1
N=4
DQ=0.4
# 1 CPU per shard: two shards run at once on a 2-CPU node, and --threads must be 1, not the
# node's CPU count (what the body would use without SLURM_CPUS_PER_TASK). Part 2 asks for every
# CPU of the node per task, which must still be scheduled (the old fixed 4 never was on 2 CPUs).
ccpu=1
# The preset is named (a PRESET in the caller's environment, e.g. for THROWKIT_SLURM_THEN, must
# not change the build the reference below is compared with).
preset_file=$share/grids/hedgehog-fixed.grid
sub=$(N=$N DQ=$DQ CPUS=$ccpu MEM_PER_CPU=100M TIME=00:05:00 BIN="$bin" SHARDDIR=shards OUT=out/hh.tkb \
      PRESET="$preset_file" LOGDIR=logs bash "$root/scripts/hedgehog-slurm.sh") || abort "hedgehog-slurm.sh failed"
say "$sub"
shards=$(sed -nE 's/.*shards=([0-9]+).*/\1/p' <<<"$sub")
merge=$(sed -nE 's/.*merge=([0-9]+).*/\1/p' <<<"$sub")
[ -n "$shards" ] && [ -n "$merge" ] || abort "cannot read the job ids from '$sub'"
# The merge is one job, not an array (the old recipe ran it as 16 tasks writing one file).
[ "$(job_state "$merge" | wc -l)" -eq 1 ] || fail "merge job $merge has $(job_state "$merge" | wc -l) tasks"
scontrol show job "$merge" | grep -q 'ArrayTaskId=' && fail "merge job $merge is an array job"
scontrol show job "$merge" | grep -q "Dependency=afterok:${shards}" || fail "merge job $merge lacks afterok:$shards"
# The unsharded reference, built here meanwhile (same options as the recipe's tasks).
mapfile -t preset < <(grep -v '^[[:space:]]*#' "$preset_file" | tr -s ' \t' '\n' | grep -v '^$')
"$bin/hedgehog-build" --quiet "${preset[@]}" --dq "$DQ" --threads 1 -o "$w/ref.tkb" || abort "unsharded build failed"
wait_for 180 "merge job $merge to complete" all_in "$merge" COMPLETED FAILED CANCELLED TIMEOUT OUT_OF_MEMORY NODE_FAIL ||
  { scontrol show job "$shards"; scontrol show job "$merge"; dump_logs; exit 1; }
all_in "$shards" COMPLETED || fail "shard tasks: $(job_state "$shards" | sort | uniq -c | tr '\n' ' ')"
all_in "$merge" COMPLETED || { fail "merge job: $(job_state "$merge")"; dump_logs; }
[ -f out/hh.tkb ] || abort "no merged file out/hh.tkb"
[ "$(ls shards | wc -l)" -eq $N ] || fail "expected $N shard files, got: $(ls shards)"
"$bin/tk-info" out/hh.tkb >info.txt || fail "tk-info on the merged file failed"
"$bin/tk-info" ref.tkb >ref_info.txt || fail "tk-info on the reference failed"
arrays=$(awk '$1 == "array" {print $2}' ref_info.txt)
[ "$(echo "$arrays" | wc -w)" -ge 5 ] || fail "reference has too few arrays: $arrays"
[ "$arrays" = "$(awk '$1 == "array" {print $2}' info.txt)" ] || fail "array lists differ"
for a in $arrays; do
  "$bin/tk-dump" ref.tkb "$a" --csv >"ref.$a.csv" || { fail "tk-dump ref $a"; continue; }
  "$bin/tk-dump" out/hh.tkb "$a" --csv >"hh.$a.csv" || { fail "tk-dump merged $a"; continue; }
  [ -s "ref.$a.csv" ] || fail "empty array $a"
  cmp -s "ref.$a.csv" "hh.$a.csv" || fail "array $a: merged differs from the unsharded build"
done
# Each task used the CPUs it was given, and its summary line reached the log.
for k in $(seq 1 $N); do
  "$bin/tk-info" "shards/hh.$k-of-$N.tkb" | grep -q -- "--threads $ccpu " ||
    fail "shard $k did not run with --threads $ccpu ($("$bin/tk-info" "shards/hh.$k-of-$N.tkb" | grep command))"
  grep -q "hedgehog-build: .*hh.$k-of-$N.tkb: mesh" "logs/hh.$k-of-$N.out" || fail "no summary in logs/hh.$k-of-$N.out"
done
cfg=$(awk 'NR > 1' ref.config_mesh_index.csv 2>/dev/null | wc -l)
say "merged == unsharded for: $(tr "\n" " " <<<"$arrays")($cfg configurations)"

# --- 2. a failing shard cancels the merge instead of leaving it pending ----------------------
sub=$(N=2 DQ=$DQ CPUS=$cpus MEM_PER_CPU=100M TIME=00:05:00 BIN="$bin" SHARDDIR=shards2 OUT=out/bad.tkb \
      PRESET="$preset_file" LOGDIR=logs EXTRA="--dq 0" bash "$root/scripts/hedgehog-slurm.sh") || abort "second submission failed"
shards2=$(sed -nE 's/.*shards=([0-9]+).*/\1/p' <<<"$sub")
merge2=$(sed -nE 's/.*merge=([0-9]+).*/\1/p' <<<"$sub")
wait_for 60 "the failing shards ($shards2) to end" all_in "$shards2" FAILED COMPLETED CANCELLED || exit 1
wait_for 60 "Slurm to cancel merge job $merge2" all_in "$merge2" CANCELLED COMPLETED FAILED ||
  { scontrol show job "$merge2"; exit 1; }
all_in "$shards2" FAILED || fail "shards with --dq 0: $(job_state "$shards2" | tr '\n' ' '), want FAILED"
all_in "$merge2" CANCELLED || fail "merge after failed shards: $(job_state "$merge2"), want CANCELLED"
[ ! -e out/bad.tkb ] || fail "out/bad.tkb written although the shards failed"
say "failed shards -> merge $(scontrol show job "$merge2" | grep -oE 'JobState=[A-Z_]+ Reason=[A-Za-z_]+')"
grep -q -- "--dq: joint mesh step dq must be > 0" logs/bad.1-of-2.out || fail "the failing shard's log does not say why: $(cat logs/bad.1-of-2.out)"

# --- 3. the job body refuses to run outside Slurm or as a non-array shard --------------------
env -u SLURM_JOB_ID bash "$root/scripts/hedgehog-slurm.sbatch" >/dev/null 2>err.txt && fail "sbatch body ran outside Slurm"
grep -q "hedgehog-slurm.sh" err.txt || fail "outside Slurm the body does not point to hedgehog-slurm.sh"

took=$(($(date +%s) - t_start))
# Measurements on the same private cluster (docs/BENCHMARKS.md): THROWKIT_SLURM_THEN='COMMAND'
# runs COMMAND with SLURM_CONF set, in the folder the test was started from, after the checks
# and before the daemons are stopped.
if [ -n "${THROWKIT_SLURM_THEN:-}" ] && [ $fails -eq 0 ]; then
  say "running THROWKIT_SLURM_THEN"
  (cd "$start_dir" && bash -c "$THROWKIT_SLURM_THEN") || fail "THROWKIT_SLURM_THEN exited $?"
fi
if [ $fails -ne 0 ]; then
  echo "slurm_hedgehog: $fails failure(s) in $took s"
  exit 1
fi
say "OK in $took s"
