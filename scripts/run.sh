#!/usr/bin/env bash
# Set-up, build, then the main job on its built-in default: the paper's FrozenLake experiment.
# Extra arguments go to `volohm replicate` (default output: out/replicate).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >&2
if [ "$#" -eq 0 ]; then set -- --out out/replicate; fi
exec "${BUILD_DIR:-build}/bin/volohm" replicate "$@"
