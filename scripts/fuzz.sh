#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, AddressSanitizer + UndefinedBehaviorSanitizer) into
# build-fuzz and runs each for FUZZ_SECONDS (default 30) from its seed corpus (fuzz/corpus/<target>
# and the real files of ../shared/data). A crash, leak, sanitizer report, uncaught exception or an
# input slower than 10 s fails the run; the input is left in build-fuzz/artifacts/ to add to
# fuzz/regressions/<target>/ once fixed (the unit tests replay that directory).
# FUZZ_TARGETS="a b" runs only those.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
export BUILD_DIR=build-fuzz
export BUILD_TYPE=RelWithDebInfo
export EXTRA_CMAKE_ARGS="-DCMAKE_CXX_COMPILER=clang++ -DVOLOHM_BUILD_FUZZERS=ON -DVOLOHM_BUILD_TESTS=OFF -DVOLOHM_BUILD_BENCH=OFF -DVOLOHM_BUILD_PYTHON=OFF"
export EXTRA_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
bash scripts/build.sh

SHARED="../shared/data"
ALL="frozen_lake_map movingai_map movingai_scen scenario_yaml replicate_config nav_config compare_logs octree_file map_image tune_logs"
seconds="${FUZZ_SECONDS:-30}"
artifacts="$BUILD_DIR/artifacts"
mkdir -p "$artifacts"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}"
failed=()
for target in ${FUZZ_TARGETS:-$ALL}; do
  work="$(mktemp -d)"
  extra=()
  case "$target" in
    movingai_map) extra=(-seed_inputs="$SHARED/movingai/room/8room_000.map,$SHARED/movingai/dao/arena.map") ;;
    movingai_scen) extra=(-seed_inputs="$SHARED/movingai/mapf/random-32-32-20-random-1.scen") ;;
    octree_file) extra=(-seed_inputs="$SHARED/octomap/geb079.bt") ;;
  esac
  echo "fuzz: $target for ${seconds} s" >&2
  if ! "$BUILD_DIR/bin/fuzz_$target" -max_total_time="$seconds" -timeout=10 \
      -rss_limit_mb=2048 -max_len=262144 -print_final_stats=1 \
      -artifact_prefix="$artifacts/$target-" "${extra[@]}" \
      "$work" "fuzz/corpus/$target" > "$artifacts/$target.log" 2>&1; then
    failed+=("$target")
    tail -40 "$artifacts/$target.log" >&2
  else
    grep -E "stat::number_of_executed_units|cov:" "$artifacts/$target.log" | tail -2 >&2 || true
  fi
  rm -rf "$work"
done
if [ "${#failed[@]}" -gt 0 ]; then
  echo "fuzz: failures in ${failed[*]}; inputs in $artifacts" >&2
  exit 1
fi
echo "fuzz: every target ran ${seconds} s without a finding" >&2
