#!/usr/bin/env bash
# Installs the dependencies (once) and builds volohm into ${BUILD_DIR:-build} with 2 jobs.
# BUILD_TYPE (default Release), EXTRA_CXX_FLAGS and EXTRA_CMAKE_ARGS adjust the configuration.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
BUILD_DIR="${BUILD_DIR:-build}"
# shellcheck disable=SC2086  # EXTRA_CMAKE_ARGS is a list of words
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" \
  -DCMAKE_CXX_FLAGS="${EXTRA_CXX_FLAGS:-}" ${EXTRA_CMAKE_ARGS:-} >/dev/null
cmake --build "$BUILD_DIR" -j "${JOBS:-2}"
