#!/usr/bin/env bash
# Installs the build at $1 into a scratch prefix, then builds and runs
# examples/consumer against it with find_package(volohm): the installed tree
# is a library another project can use. Run by ctest (InstallAndConsume).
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
