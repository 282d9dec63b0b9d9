#!/usr/bin/env bash
# Set-up, build, then the whole test suite (GoogleTest through ctest, 2 jobs).
# SANITIZE=1 builds into build-asan with AddressSanitizer and UndefinedBehaviorSanitizer
# (any report fails the test that triggered it) and leaves out the tests labelled
# `slow` (A* on every Moving AI problem), which the plain run covers.
set -euo pipefail
CTEST_ARGS=()
cd "$(dirname "$0")/.."
if [ "${SANITIZE:-0}" = "1" ]; then
  export BUILD_DIR="${BUILD_DIR:-build-asan}"
  export BUILD_TYPE=RelWithDebInfo
  # The Python module is left out: an ASan extension loads only into an
  # interpreter started with the ASan runtime preloaded.
  export EXTRA_CMAKE_ARGS="-DVOLOHM_BUILD_BENCH=OFF -DVOLOHM_BUILD_PYTHON=OFF"
  export EXTRA_CXX_FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
  export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
  CTEST_ARGS=(-LE slow)
fi
bash scripts/build.sh
cd "${BUILD_DIR:-build}"
ctest -j "${JOBS:-2}" --output-on-failure "${CTEST_ARGS[@]}"
