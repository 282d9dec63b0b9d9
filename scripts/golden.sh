#!/usr/bin/env bash
# Golden outputs: runs a fixed list of volohm commands and keeps what they
# print and write, with wall-clock timings and the version stripped, so that a
# change that should not move any result can be checked byte for byte.
#
#   scripts/golden.sh record DIR [VOLOHM]   run the list into DIR
#   scripts/golden.sh check REFERENCE [VOLOHM]
#                                           run it again into a temporary
#                                           directory and diff it against
#                                           REFERENCE (exit 1 on a difference)
#
# VOLOHM defaults to build/bin/volohm. Record the reference before the change
# (from a build of the old commit), check after it. The commands run in a
# scratch directory whose ../shared/data is this checkout's ../shared/data, so
# every relative path they print is the same from run to run. Takes about
# three minutes on the project's 2-core VM.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
MODE="${1:-}"
TARGET="${2:-}"
VOLOHM="$(realpath "${3:-$ROOT/build/bin/volohm}")"
PYTHON=/usr/bin/python3
if [ "$MODE" != record ] && [ "$MODE" != check ] || [ -z "$TARGET" ]; then
  sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
SHARED="$(realpath "$ROOT/../shared")"

# The commands: one per line, NAME then the arguments (--out goes to NAME).
COMMANDS=$(cat <<'EOF'
replicate-default replicate
replicate-all replicate --agents all --trials 200
navigate-frozenlake4x4 navigate --scenario builtin:frozenlake4x4 --seed 1
navigate-frozenlake8x8 navigate --scenario builtin:frozenlake8x8 --seed 1
navigate-blocking-maze navigate --scenario builtin:blocking-maze --seed 1
navigate-shortcut-maze navigate --scenario builtin:shortcut-maze --seed 1
navigate-warehouse navigate --scenario builtin:warehouse --seed 1
compare-sutton-barto compare --suite sutton-barto --trials 5
compare-grid compare --scenarios builtin:frozenlake4x4,builtin:warehouse --trials 2
tune-sweep tune --sweep
plan-arena plan --map ../shared/data/movingai/dao/arena.map --scen ../shared/data/movingai/dao/arena.map.scen
EOF
)

# Runs every command into $1 (raw outputs, then normalised in place).
run_all() {
  local out="$1" scratch
  scratch="$(mktemp -d)"
  ln -s "$SHARED" "$scratch/shared"
  mkdir -p "$scratch/run" "$out"
  while read -r name args; do
    [ -z "$name" ] && continue
    echo "golden: $name" >&2
    # shellcheck disable=SC2086  # $args is a list of words
    (cd "$scratch/run" && "$VOLOHM" $args --quiet --out "$name" \
      >"$name.stdout" 2>"$name.stderr"; echo "exit $?" >"$name.exit")
    mv "$scratch/run/$name" "$out/$name"
    mv "$scratch/run/$name".{stdout,stderr,exit} "$out/$name/"
  done <<<"$COMMANDS"
  rm -rf "$scratch"
  "$PYTHON" "$ROOT/scripts/golden_normalize.py" "$out"
}

if [ "$MODE" = record ]; then
  rm -rf "$TARGET"
  run_all "$TARGET"
  echo "golden: recorded in $TARGET" >&2
else
  fresh="$(mktemp -d)/golden"
  run_all "$fresh"
  if diff -r "$TARGET" "$fresh"; then
    echo "golden: identical to $TARGET" >&2
  else
    echo "golden: outputs differ from $TARGET (new ones in $fresh)" >&2
    exit 1
  fi
fi
