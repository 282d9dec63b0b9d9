#!/usr/bin/env bash
# A `volohm compare` sweep as a Slurm job array: each array task runs its shard
# of the run list into SWEEP_DIR/shardK. Submit it:
#
#   sbatch --array=1-8 scripts/slurm_sweep.sh
#   COMPARE_ARGS="--scenarios builtin:warehouse,builtin:blocking-maze --trials 8" \
#     sbatch --array=1-4 --export=ALL scripts/slurm_sweep.sh
#
# (from any directory: the binary and sweep/ are the checkout's unless VOLOHM
# and SWEEP_DIR say otherwise); then, once every task has finished, merge the
# shards:
#
#   build/bin/volohm compare --merge sweep/shard* --out sweep/all
#
# A task that failed (or was killed) is submitted again alone, saying how many
# shards there are, and resumes where it stopped (every task runs with
# --resume, which skips the runs its shard already holds):
#
#   SHARDS=8 sbatch --array=3 --export=ALL scripts/slurm_sweep.sh
#
# Settings (environment): VOLOHM, the binary (build/bin/volohm of the
# checkout); SWEEP_DIR, where the shards go (sweep); COMPARE_ARGS, the sweep
# ("--suite builtin --trials 20"); SHARDS, how many (the array's last index);
# THREADS, runs in parallel within a task (the CPUs Slurm gave it). Set them
# in sbatch's environment with --export=ALL (its --export=NAME=VALUE list
# splits at commas); every task of a sweep must see the same settings.
#SBATCH --job-name=volohm-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail
# Under sbatch the script runs from a copy in Slurm's spool: the checkout is
# the one the submitted script lies in (the job's Command), wherever it was
# submitted from.
script="$0"
if [ -n "${SLURM_JOB_ID:-}" ]; then
  # An array's tasks share its first job's record, which holds the Command.
  submitted="$(scontrol show job -o "${SLURM_ARRAY_JOB_ID:-$SLURM_JOB_ID}" \
    2>/dev/null | sed -n 's/.* Command=\([^ ]*\).*/\1/p' | head -n 1)"
  if [ -f "$submitted" ]; then
    script="$submitted"
  elif [ -f "${SLURM_SUBMIT_DIR:-}/scripts/slurm_sweep.sh" ]; then
    script="$SLURM_SUBMIT_DIR/scripts/slurm_sweep.sh"
  fi
fi
ROOT="$(cd "$(dirname "$script")/.." && pwd)"
VOLOHM="${VOLOHM:-$ROOT/build/bin/volohm}"
if [ ! -x "$VOLOHM" ]; then
  echo "slurm_sweep: $VOLOHM is not an executable; set VOLOHM to the volohm" \
    "binary (the checkout's build/bin/volohm by default)" >&2
  exit 2
fi
SWEEP_DIR="${SWEEP_DIR:-$ROOT/sweep}"
COMPARE_ARGS="${COMPARE_ARGS:---suite builtin --trials 20}"
THREADS="${THREADS:-${SLURM_CPUS_PER_TASK:-1}}"
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "slurm_sweep: not an array task; submit it with sbatch --array=1-N" >&2
  exit 2
fi
SHARD="$SLURM_ARRAY_TASK_ID"
if [ -z "${SHARDS:-}" ] && [ "${SLURM_ARRAY_TASK_COUNT:-1}" -le 1 ]; then
  echo "slurm_sweep: a lone task (--array=$SHARD) needs SHARDS, the sweep's" \
    "number of shards (SHARDS=8 sbatch --array=$SHARD --export=ALL ...)" >&2
  exit 2
fi
COUNT="${SHARDS:-$SLURM_ARRAY_TASK_MAX}"
# shellcheck disable=SC2086  # COMPARE_ARGS is a list of flags
exec "$VOLOHM" compare $COMPARE_ARGS --threads "$THREADS" \
  --shard "$SHARD/$COUNT" --out "$SWEEP_DIR/shard$SHARD" --resume --quiet
