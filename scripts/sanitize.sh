#!/usr/bin/env bash
# Builds ibis with AddressSanitizer + UndefinedBehaviorSanitizer (RelWithDebInfo, in build-asan/)
# and runs the whole test suite under them, with a longer mutation-fuzzing budget. Any report fails
# the run (halt_on_error). Run it before every stop; CI runs scripts/test.sh (see README "Robustness").
#   scripts/sanitize.sh [ctest args...]      IBIS_ASAN_BUILD_DIR overrides the folder,
#                                            IBIS_FUZZ_ITERATIONS the fuzzing budget (default 2000)
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh  # packages and the Python environment (.venv) the CLI tests use; idempotent
BUILD_DIR=${IBIS_ASAN_BUILD_DIR:-build-asan}
JOBS=${IBIS_JOBS:-$(nproc)}
FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer"
if [ ! -f "$BUILD_DIR/build.ninja" ]; then
  launcher=()
  if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launcher[@]}" \
    -DCMAKE_CXX_FLAGS="$FLAGS" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
fi
cmake --build "$BUILD_DIR" -j "$JOBS"
SUPP="$PWD/scripts/sanitize.supp"
# detect_leaks=0: MRPT, OMPL and Ceres keep process-lifetime singletons that LeakSanitizer lists;
# leaks are not what this run looks for. hard_rss_limit_mb: a loader that allocates without bound
# (the fuzzer's job to find) ends the test instead of the machine's memory.
# max_allocation_size_mb: a single allocation above it is an out-of-memory report, which the
# rawlog fuzzer (one forked child per mutant) counts as the normal build's bad_alloc.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=0:hard_rss_limit_mb=6000:max_allocation_size_mb=2048:strict_string_checks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:suppressions=$SUPP"
export IBIS_FUZZ_ITERATIONS=${IBIS_FUZZ_ITERATIONS:-2000}
export IBIS_PYTHON="$PWD/.venv/bin/python"
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$JOBS" --timeout 1800 "$@"
