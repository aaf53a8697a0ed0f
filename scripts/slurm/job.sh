# shellcheck shell=bash
# What both sbatch scripts share (docs/cluster.md): finding evovox, completing the user's evolve
# arguments, the time limit (--stop-after before it, Slurm's --signal as the fallback) and the
# requeue. Sourced by the scripts from their checkout, not run.
#
# Variables (defaults in brackets; the MPI script also reads LAUNCHER, MPI_PLUGIN, MPI_TIMEOUT):
#   EVOVOX       the program [this checkout's build/evovox, else evovox on PATH]
#   CONFIG       the config, when the arguments have no --config [the script's paper config, in
#                this checkout's configs/]
#   OUT          the results folder, when the arguments have no --out [results/<config name>]
#   STOP_AFTER   evovox's --stop-after [the job's time left, from squeue, minus STOP_MARGIN]
#   STOP_MARGIN  seconds kept for the generation in progress and the checkpoints [300]
#   REQUEUE      1: requeue the job when evovox stopped early, 0: end it [1]

# Seconds in Slurm's time format (squeue %L: [D-]HH:MM:SS, MM:SS, or UNLIMITED/NOT_SET/INVALID: empty).
slurm_seconds() {
  local t=$1 days=0
  case $t in *[!0-9:-]* | "") return ;; esac
  if [[ $t == *-* ]]; then days=${t%%-*}; t=${t#*-}; fi
  local -a f
  IFS=: read -ra f <<< "$t"
  local s=0 x
  for x in "${f[@]}"; do s=$((s * 60 + 10#$x)); done
  echo $((days * 86400 + s))
}

# The --stop-after value: STOP_AFTER, or the time left minus STOP_MARGIN (half the time left when
# that is shorter than the margin); empty when the job has no limit.
stop_after_value() {
  if [ -n "${STOP_AFTER:-}" ]; then echo "$STOP_AFTER"; return; fi
  local left margin=${STOP_MARGIN:-300}
  # An array task by its own name: the array's job id alone lists every task.
  local job=$SLURM_JOB_ID
  [ -n "${SLURM_ARRAY_TASK_ID:-}" ] && job=${SLURM_ARRAY_JOB_ID}_$SLURM_ARRAY_TASK_ID
  left=$(slurm_seconds "$(squeue -h -j "$job" -o %L 2> /dev/null)")
  [ -n "$left" ] || return 0
  if [ "$left" -gt $((2 * margin)) ]; then echo "$((left - margin))s"; else echo "$((left / 2 + 1))s"; fi
}

# The checkout this file is in (its scripts/slurm/job.sh).
checkout=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

find_evovox() {
  if [ -n "${EVOVOX:-}" ]; then echo "$EVOVOX"; return; fi
  if [ -x "$checkout/build/evovox" ]; then echo "$checkout/build/evovox"; return; fi
  command -v evovox || { echo "evovox-job: no evovox: set EVOVOX, or build this checkout's build/evovox" >&2; return 1; }
}

# The user's evolve arguments, with --config CONFIG and --out OUT added when they are not given.
# Sets the array `evolve_args` and `evolve_out`, the results folder.
complete_args() {
  local default_config=$1; shift
  local config="" prev="" a
  evolve_out=""
  for a in "$@"; do
    case $a in --config=*) config=${a#--config=} ;; --out=*) evolve_out=${a#--out=} ;; esac
    [ "$prev" = --config ] && config=$a
    [ "$prev" = --out ] && evolve_out=$a
    prev=$a
  done
  evolve_args=("$@")
  if [ -z "$config" ]; then config=${CONFIG:-$default_config}; evolve_args+=(--config "$config"); fi
  if [ -z "$evolve_out" ]; then evolve_out=${OUT:-results/$(basename "$config" .toml)}; evolve_args+=(--out "$evolve_out"); fi
}

# Ends the launched command ($1 its first word, $2 its PID) as Slurm's time limit would. SIGTERM
# to srun would make it kill the tasks at once (SIGKILL), so Slurm signals the steps' tasks;
# evovox itself or mpirun gets the signal directly.
end_launched() {
  if [ "$1" = srun ]; then scancel --signal=TERM "$SLURM_JOB_ID"; else kill -TERM "$2"; fi
}

# Runs COMMAND... (evovox, or its launcher) in the background so that the shell can take Slurm's
# signal, then ends the job: done, requeued (stopped early), or failed with evovox's status.
run_and_requeue() {
  local pid status=0 signalled=0 marker
  marker=$(mktemp)  # a checkpoint newer than this one: the segment made progress
  local launcher=$1
  trap 'signalled=1; echo "evovox-job: $(date -u +%FT%TZ) the time limit is near (Slurm sent SIGUSR1) and evovox is still running: ending it with SIGTERM (every run keeps the checkpoint of its last generation)"; end_launched "$launcher" "$pid" 2> /dev/null || true' USR1
  "$@" &
  pid=$!
  # wait returns early when the trap runs; wait again for evovox itself.
  while :; do
    status=0
    wait "$pid" || status=$?
    kill -0 "$pid" 2> /dev/null || break
  done
  trap - USR1
  local progressed=0
  [ -n "$(find "$evolve_out" -name checkpoint.json -newer "$marker" -print -quit 2> /dev/null)" ] && progressed=1
  rm -f "$marker"
  if [ "$status" = 0 ]; then echo "evovox-job: $(date -u +%FT%TZ) done: every run is complete"; return 0; fi
  if [ "$status" = 6 ] || [ "$signalled" = 1 ]; then
    local why="stopped by --stop-after at a generation boundary (exit status 6)"
    [ "$signalled" = 1 ] && why="ended by SIGTERM before the time limit (exit status $status)"
    if [ "$progressed" = 0 ]; then
      echo "evovox-job: $(date -u +%FT%TZ) $why before any generation was completed: not requeued, as it would make no progress (give the job more time, or a smaller STOP_MARGIN)" >&2
      exit "$status"
    fi
    if [ "${REQUEUE:-1}" = 1 ]; then
      echo "evovox-job: $(date -u +%FT%TZ) $why: requeueing job $SLURM_JOB_ID, which continues with --resume"
      scontrol requeue "$SLURM_JOB_ID"
      exit 0
    fi
    echo "evovox-job: $(date -u +%FT%TZ) $why: not requeued (REQUEUE=0); submit again to continue"
    exit "$status"
  fi
  echo "evovox-job: $(date -u +%FT%TZ) evovox failed (exit status $status); see the lines above" >&2
  exit "$status"
}
