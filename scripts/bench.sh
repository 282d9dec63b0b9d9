#!/usr/bin/env bash
# Set-up, build, then every speed figure (volohm_bench), 5 repetitions, medians reported.
# Writes the table (with the machine it ran on) into README.md between the bench markers;
# BENCH_README=0 leaves the README alone. Extra arguments go to volohm_bench
# (--benchmark_filter=... for a subset; the README then shows that subset).
# The table's date and version are those of the table, the figures those of bench.json.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh >&2
BUILD_DIR="${BUILD_DIR:-build}"
json="$BUILD_DIR/bench.json"
# BENCH_TABLE_ONLY=1: rewrite the README's table from the last run's JSON.
if [ "${BENCH_TABLE_ONLY:-0}" != "1" ]; then
  "$BUILD_DIR/bin/volohm_bench" --benchmark_repetitions=5 \
    --benchmark_report_aggregates_only=true \
    --benchmark_out="$json" --benchmark_out_format=json "$@"
fi
[ "${BENCH_README:-1}" = "1" ] || exit 0

table="$BUILD_DIR/bench_table.md"
{
  cpu="$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
  mem="$(awk '/MemTotal/ {printf "%.0f GiB", $2 / 1048576}' /proc/meminfo)"
  os="$(. /etc/os-release && echo "$PRETTY_NAME")"
  cxx="$(c++ --version | head -1)"
  echo "Measured $(date -u +%Y-%m-%d) by \`./scripts/bench.sh\` (medians of 5) on $(nproc) x $cpu,"
  echo "$mem, $os, $cxx, Release build, version $(git describe --tags --always --dirty)."
  echo
  "$BUILD_DIR/bin/volohm_bench_table" "$json"
} > "$table"
awk -v table="$table" '
  /<!-- bench:begin -->/ { print; while ((getline line < table) > 0) print line; skip = 1; next }
  /<!-- bench:end -->/ { skip = 0 }
  !skip { print }
' README.md > README.md.tmp && mv README.md.tmp README.md
echo "bench: table written into README.md" >&2
