#!/usr/bin/env bash
# Installs the build at $1 into a scratch prefix, then builds and runs
# examples/consumer against it with find_package(volohm): the installed tree
# is a library another project can use. With a Python module built (its
# site-packages path as $2), the installed package imports and runs too.
# Run by ctest (InstallAndConsume).
set -euo pipefail
build_dir="$1"
source_dir="$(cd "$(dirname "$0")/.." && pwd)"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
cmake --install "$build_dir" --prefix "$scratch/prefix" > "$scratch/install.log"
cmake -S "$source_dir/examples/consumer" -B "$scratch/build" \
  -DCMAKE_PREFIX_PATH="$scratch/prefix" -DCMAKE_BUILD_TYPE=Release \
  > "$scratch/configure.log"
cmake --build "$scratch/build" -j "${JOBS:-2}" > "$scratch/build.log"
"$scratch/build/consumer"
if [ -n "${2:-}" ]; then
  (cd "$scratch" && PYTHONPATH="$scratch/prefix/$2" /usr/bin/python3 -c '
import volohm
env = volohm.NavEnv("builtin:geb079")
print("python: installed package at", volohm.__file__.rsplit("/", 2)[0],
      "data", volohm.data_dir(), "first step", env.reset(seed=0))')
fi
