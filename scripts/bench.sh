#!/usr/bin/env bash
# Build and run the Google Benchmark suites (test/bench/) with repetitions; medians are printed
# and the full JSON goes to build/bench/*.json. These machines are shared and noisy: compare
# ratios measured in the same run (ibis vs Bullet, ibis vs MRPT), not absolute times across runs.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
BUILD_DIR=${IBIS_BUILD_DIR:-build}
REPS=${IBIS_BENCH_REPETITIONS:-5}
mkdir -p "$BUILD_DIR/bench"
for b in bench_sensors bench_closed_loop bench_planning; do
  echo "== $b"
  "$BUILD_DIR/test/$b" --benchmark_repetitions="$REPS" --benchmark_report_aggregates_only=true \
    --benchmark_out="$BUILD_DIR/bench/$b.json" --benchmark_out_format=json 2>&1 | grep -E "median|Benchmark|----" || true
done
