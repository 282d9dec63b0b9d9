#!/usr/bin/env bash
# The README's Slurm recipe, run for real (CI runs this): a single-node
# cluster on this machine (scripts/slurm_cluster.sh), the documented job array
# (sbatch --array=1-4 scripts/slurm_sweep.sh) of a small compare sweep, one
# task killed half-way and submitted again alone (it resumes), a lone task
# without SHARDS refused, the shards merged, and the merged summary.json and
# the shards' runs checked against the unsharded run's, wall-clock figures
# aside. Needs root; exits 1 on any difference.
#
#   scripts/slurm_test.sh [VOLOHM]     VOLOHM defaults to build/bin/volohm
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
VOLOHM="$(realpath "${1:-$ROOT/build/bin/volohm}")"
PYTHON=/usr/bin/python3
WORK="$(mktemp -d /tmp/volohm-slurm.XXXXXX)"
cleanup() {
  bash "$ROOT/scripts/slurm_cluster.sh" stop "$WORK/cluster" || true
  rm -rf "$WORK" || true
}
trap cleanup EXIT
trap 'exit 130' INT TERM

SLURM_CONF="$(bash "$ROOT/scripts/slurm_cluster.sh" start "$WORK/cluster")"
export SLURM_CONF
# 8 runs: 2 a shard.
SWEEP="--scenarios builtin:frozenlake4x4,builtin:blocking-maze --trials 4"
SWEEP="$SWEEP --controllers planner,hybrid,volitional"
submit() {  # submit ARRAY [SHARDS]: waits for the tasks; fails if one did
  # The settings go through the environment (--export=ALL): sbatch's
  # --export=NAME=VALUE list splits at the commas of a scenario list.
  (cd "$ROOT" && VOLOHM="$VOLOHM" SWEEP_DIR="$WORK/sweep" COMPARE_ARGS="$SWEEP" \
    SHARDS="${2:-}" sbatch --wait --quiet --array="$1" --export=ALL \
    --output="$WORK/task_%a.out" scripts/slurm_sweep.sh)
}
if ! submit 1-4; then
  echo "slurm_test: a task failed:" >&2
  tail -n 20 "$WORK"/task_*.out >&2
  exit 1
fi
for k in 1 2 3 4; do
  [ -s "$WORK/sweep/shard$k/summary.json" ] || {
    echo "slurm_test: shard $k wrote no summary.json" >&2
    exit 1
  }
done

# Task 3 as if killed after its first run: the run it finished stays; it is
# submitted again alone and runs the other.
shard3="$WORK/sweep/shard3"
runs=$(grep -c . "$shard3/runs.jsonl")
[ "$runs" -ge 2 ] || {
  echo "slurm_test: shard 3 holds $runs runs; the test needs 2 or more" >&2
  exit 1
}
head -n 1 "$shard3/runs.jsonl" > "$WORK/first_run"
cp "$WORK/first_run" "$shard3/runs.jsonl"
rm -f "$shard3/summary.json" "$shard3/report.md"
submit 3 4
resumed=$(grep -c . "$shard3/runs.jsonl")
[ "$resumed" = "$runs" ] && [ "$(head -n 1 "$shard3/runs.jsonl")" = "$(cat "$WORK/first_run")" ] || {
  echo "slurm_test: shard 3 holds $resumed runs after its retry, expected" \
    "$runs with the first kept" >&2
  exit 1
}
# A lone task without SHARDS is refused: it would run another slicing.
if (cd "$ROOT" && SWEEP_DIR="$WORK/sweep" COMPARE_ARGS="$SWEEP" VOLOHM="$VOLOHM" \
  sbatch --wait --quiet --array=2 --export=ALL --output="$WORK/lone.out" \
  scripts/slurm_sweep.sh); then
  echo "slurm_test: a lone task without SHARDS ran" >&2
  exit 1
fi
grep -q "SHARDS" "$WORK/lone.out" || {
  echo "slurm_test: the lone task's refusal does not name SHARDS:" >&2
  cat "$WORK/lone.out" >&2
  exit 1
}

"$VOLOHM" compare --merge "$WORK"/sweep/shard* --out "$WORK/merged" --quiet >/dev/null
# shellcheck disable=SC2086
"$VOLOHM" compare $SWEEP --threads 2 --out "$WORK/whole" --quiet >/dev/null
mkdir -p "$WORK/cmp/merged" "$WORK/cmp/whole"
cp "$WORK/merged/summary.json" "$WORK/cmp/merged/"
cp "$WORK/whole/summary.json" "$WORK/cmp/whole/"
cat "$WORK"/sweep/shard*/runs.jsonl > "$WORK/cmp/merged/runs.jsonl"
cp "$WORK/whole/runs.jsonl" "$WORK/cmp/whole/runs.jsonl"
"$PYTHON" "$ROOT/scripts/golden_normalize.py" "$WORK/cmp"
for kind in merged whole; do  # runs in index order, as the sweep numbers them
  "$PYTHON" -c 'import json, sys
lines = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
lines.sort(key=lambda j: j["run"])
open(sys.argv[1], "w").write("".join(json.dumps(j, sort_keys=True) + "\n" for j in lines))' \
    "$WORK/cmp/$kind/runs.jsonl"
done
for file in summary.json runs.jsonl; do
  if ! diff -u "$WORK/cmp/whole/$file" "$WORK/cmp/merged/$file"; then
    echo "slurm_test: the shards' $file differs from the unsharded run's" >&2
    exit 1
  fi
done
echo "slurm_test: 4 array tasks (one killed and resumed) merged into the unsharded summary" >&2
