#!/usr/bin/env bash
# Set-up, build, then the main job on its built-in default: `volohm navigate` on the warehouse
# (planner, learner and hybrid recover from a pallet dropped on the route).
# Extra arguments go to `volohm navigate` (default output: out/navigate).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >&2
if [ "$#" -eq 0 ]; then set -- --out out/navigate --force; fi
exec "${BUILD_DIR:-build}/bin/volohm" navigate "$@"
