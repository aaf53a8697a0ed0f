#!/usr/bin/env bash
# The sbatch scripts (scripts/slurm/, docs/cluster.md) against a running Slurm on this one host:
# installs Debian's slurm-wlm and munge if missing, starts munged, slurmctld and slurmd from a
# temporary folder (no systemd), submits the array script and the MPI script on a tiny experiment,
# and checks that each job is COMPLETED and its results equal a threaded run's, file for file (all
# but timing.csv and segments.csv); then that jobs stopped early (--stop-after, and Slurm's
# --signal fallback) are requeued and end identical. Every daemon it started is stopped on exit.
# Usage: scripts/test_slurm.sh [BUILD_DIR] (default build; needs BUILD_DIR/evovox). Run as root
# (CI is) or with sudo rights: the daemons run as this user, the packages need root to install.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
build=${1:-build}
[[ $build == /* ]] || build="$repo/$build"
evovox="$build/evovox"
[ -x "$evovox" ] || { echo "test_slurm: no $evovox (build it first)" >&2; exit 1; }
# The scripts find the checkout's build/evovox themselves; another build is named.
[ "$build" = "$repo/build" ] || export EVOVOX="$evovox"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
if ! command -v slurmctld > /dev/null || ! command -v munged > /dev/null; then
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends slurm-wlm munge > /dev/null
fi

tmp=$(mktemp -d /tmp/evovox-slurm.XXXXXX)
pids=()
stop_daemons() {
  local p i
  # Jobs left by a failure first (their steps outlive slurmd), in this test's cluster only.
  if [ "${SLURM_CONF:-}" = "$tmp/slurm.conf" ] && [ -n "$(squeue -h -o %i 2> /dev/null)" ]; then
    scancel --full -u "$(id -un)" 2> /dev/null || true
    for i in $(seq 20); do [ -z "$(squeue -h -o %i 2> /dev/null)" ] && break; sleep 0.5; done
  fi
  for p in "${pids[@]}"; do kill "$p" 2> /dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2> /dev/null || true; done
  if [ "${KEEP:-0}" = 1 ]; then echo "test_slurm: kept $tmp"; else rm -rf "$tmp"; fi
}
trap stop_daemons EXIT
trap 'exit 1' INT TERM  # so that the EXIT trap runs when the test is interrupted too
fail() {
  echo "test_slurm: FAILED: $*" >&2
  for f in "$tmp"/*.log "$tmp"/jobs/*.log; do [ -f "$f" ] && { echo "--- $f" >&2; tail -n 30 "$f" >&2; }; done
  exit 1
}

# munge: its own key and socket in $tmp.
dd if=/dev/urandom of="$tmp/munge.key" bs=1024 count=1 status=none
chmod 400 "$tmp/munge.key"
mkdir -p "$tmp/munge"
chmod 700 "$tmp/munge"
munged -F --force --key-file="$tmp/munge.key" --socket="$tmp/munge/socket" --pid-file="$tmp/munge/pid" \
  --seed-file="$tmp/munge/seed" --log-file="$tmp/munged.log" &
pids+=($!)

# A one-host cluster: this host, every CPU, no cgroups, no accounting daemon; finished jobs go to a
# text file (jobcomp/filetxt). cred_expire is short because a requeued job waits that long to start.
host=$(hostname -s)
port=$((20000 + RANDOM % 20000))
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/jobs"
cat > "$tmp/slurm.conf" << EOF
ClusterName=evovoxtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=$(id -un)
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/munge/socket,cred_expire=5
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$tmp/jobcomp.txt
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
KillWait=5
MinJobAge=600
# Requeued jobs start again as soon as they may (the default passes come every 30 and 60 s).
SchedulerParameters=sched_interval=1,bf_interval=1
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
EOF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -D -c -f "$SLURM_CONF" > "$tmp/slurmctld.out.log" 2>&1 &
pids+=($!)
slurmd -D -N "$host" -f "$SLURM_CONF" > "$tmp/slurmd.out.log" 2>&1 &
pids+=($!)
for i in $(seq 60); do
  [ "$(sinfo -h -n "$host" -o %t 2> /dev/null)" = idle ] && break
  [ "$i" = 60 ] && fail "the node did not become idle within 30 s"
  sleep 0.5
done
echo "test_slurm: $(sinfo -V) on $host ($(nproc) CPUs), $(mpirun --version 2> /dev/null | head -n 1)"

# Waits (at most $2 s) until job $1 (every task of an array) has left the queue.
wait_job() {
  local i
  for i in $(seq $(($2 * 2))); do
    [ -z "$(squeue -h -j "$1" -o %i 2> /dev/null)" ] && return 0
    sleep 0.5
  done
  scontrol show job "$1" >&2 || true
  fail "job $1 still queued after $2 s"
}
# Every task of job $1 COMPLETED (scontrol while the controller keeps it: MinJobAge).
expect_completed() {
  local states
  states=$(scontrol show job "$1" | grep -o 'JobState=[A-Z_]*' | sort -u)
  [ "$states" = JobState=COMPLETED ] || fail "job $1 ended ${states//$'\n'/ }, not COMPLETED"
}
expect_same_results() {  # $1 against $2 (default: the threaded run)
  diff -r --exclude=timing.csv --exclude=segments.csv "${2:-$tmp/threaded}" "$1" > "$tmp/diff.log" ||
    fail "$1 differs from the threaded run: $(head -n 20 "$tmp/diff.log")"
}
submit() { sbatch --parsable --chdir="$tmp" --time=5 --output="$tmp/jobs/%x-%j.log" "$@"; }

# The tiny experiment, and the threaded run the jobs are compared with.
tiny=(--config "$repo/configs/quick.toml" --set experiment.conditions=ground --runs 2
      --set evolution.population=4 --set task.duration=0.05)
"$evovox" evolve "${tiny[@]}" --set evolution.generations=2 --threads 1 --out "$tmp/threaded" > "$tmp/threaded.log"

# 1. The array and the MPI job (two ranks on one node, a user's --set through the script), from
# another folder than the checkout, with a relative --out.
cd "$tmp"
array=$(submit --array=0-1 --ntasks=1 --cpus-per-task=1 "$repo/scripts/slurm/evolve-array.sbatch" \
  "${tiny[@]}" --set evolution.generations=2 --out array)
mpi=$(submit --nodes=1 --ntasks-per-node=2 --cpus-per-task=1 "$repo/scripts/slurm/evolve-mpi.sbatch" \
  "${tiny[@]}" --set evolution.generations=2 --out mpi)
wait_job "$array" 90
wait_job "$mpi" 90
expect_completed "$array"
expect_completed "$mpi"
expect_same_results "$tmp/array"
expect_same_results "$tmp/mpi"
grep -q "started by srun --mpi=pmix" "$tmp"/jobs/evovox-mpi-"$mpi".log || fail "the MPI job did not use srun --mpi=pmix"
grep -q "2 MPI ranks" "$tmp"/jobs/evovox-mpi-"$mpi".log || fail "the MPI job did not run 2 ranks as one job"
if grep -q $'\r' "$tmp"/jobs/*.log; then fail "a job log holds terminal progress lines (CR)"; fi
echo "test_slurm: array job $array and MPI job $mpi COMPLETED, results equal the threaded run's"

# 2. Stopped early and requeued, ending identical to a threaded run of a longer experiment: the
# array script and the MPI script (srun) by Slurm's --signal, sent here by hand once the job's first
# checkpoint is written (instead of 120 s before a time limit); then the MPI script under mpirun
# by --stop-after, set to a quarter of the threaded run's time, so that each segment completes
# some generations but not all.
long=(--config "$repo/configs/quick.toml" --set experiment.conditions=ground --runs 1
      --set evolution.population=4 --set task.duration=0.05 --set evolution.generations=60)
# Sends job $1 Slurm's USR1 once $2 holds a checkpoint.
signal_when_checkpointed() {
  local i
  for i in $(seq 600); do
    [ -f "$tmp/$2/ground/run-000/checkpoint.json" ] && break
    [ "$i" = 600 ] && fail "job $1 wrote no checkpoint within 60 s"
    sleep 0.1
  done
  scancel --batch --signal=USR1 "$1"
}
signalled=$(submit --array=0 --ntasks=1 --cpus-per-task=1 "$repo/scripts/slurm/evolve-array.sbatch" \
  "${long[@]}" --out signalled)
signal_when_checkpointed "$signalled" signalled
signalled_mpi=$(submit --nodes=1 --ntasks-per-node=2 --cpus-per-task=1 "$repo/scripts/slurm/evolve-mpi.sbatch" \
  "${long[@]}" --out signalled-mpi)
signal_when_checkpointed "$signalled_mpi" signalled-mpi
wait_job "$signalled" 60
wait_job "$signalled_mpi" 60
t0=$(date +%s%N)
"$evovox" evolve "${long[@]}" --threads 1 --out "$tmp/threaded-long" > /dev/null
quarter_ms=$((($(date +%s%N) - t0) / 4000000))
stopped=$(STOP_AFTER=$((quarter_ms / 1000)).$(printf %03d $((quarter_ms % 1000)))s LAUNCHER=mpirun submit --nodes=1 \
  --ntasks-per-node=2 --cpus-per-task=1 "$repo/scripts/slurm/evolve-mpi.sbatch" "${long[@]}" --out stopped)
wait_job "$stopped" 90
for job in "$signalled" "$signalled_mpi" "$stopped"; do
  expect_completed "$job"
  scontrol show job "$job" | grep -q "Restarts=[1-9]" || fail "job $job was not requeued"
done
expect_same_results "$tmp/signalled" "$tmp/threaded-long"
expect_same_results "$tmp/signalled-mpi" "$tmp/threaded-long"
expect_same_results "$tmp/stopped" "$tmp/threaded-long"
grep -q "Slurm sent SIGUSR1" "$tmp/jobs/evovox-run-$signalled.log" || fail "job $signalled's log does not name the signal"
grep -q "Slurm sent SIGUSR1" "$tmp/jobs/evovox-mpi-$signalled_mpi.log" || fail "job $signalled_mpi's log does not name the signal"
grep -q "The last checkpoint of every run is intact" "$tmp/jobs/evovox-mpi-$signalled_mpi.log" ||
  fail "job $signalled_mpi's log lacks rank 0's note on SIGTERM"
grep -q "stopped by --stop-after at a generation boundary (exit status 6): requeueing" \
  "$tmp/jobs/evovox-mpi-$stopped.log" || fail "job $stopped's log does not say it was requeued"
echo "test_slurm: jobs $signalled (array) and $signalled_mpi (srun) by --signal, $stopped (mpirun) by --stop-after ($(scontrol show job "$stopped" | grep -o 'Restarts=[0-9]*')): requeued, COMPLETED, identical"
