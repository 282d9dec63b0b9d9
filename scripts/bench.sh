#!/usr/bin/env bash
# Set-up, build, then every speed figure (volohm_bench), 5 repetitions, medians reported.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >&2
exec "${BUILD_DIR:-build}/bin/volohm_bench" --benchmark_repetitions=5 \
  --benchmark_report_aggregates_only=true "$@"
