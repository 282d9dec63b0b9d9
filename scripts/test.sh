#!/usr/bin/env bash
# Set-up, build, then the whole test suite (GoogleTest through ctest, 2 jobs).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
cd "${BUILD_DIR:-build}"
ctest -j "${JOBS:-2}" --output-on-failure
