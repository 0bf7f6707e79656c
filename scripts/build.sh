#!/usr/bin/env bash
# Configures (Release, out of tree in build/) and builds everything. Used by run.sh and test.sh.
# IBIS_BUILD_DIR overrides the folder, IBIS_JOBS the parallelism; ccache is used when installed.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${IBIS_BUILD_DIR:-build}
JOBS=${IBIS_JOBS:-$(nproc)}
if [ ! -f "$BUILD_DIR/build.ninja" ]; then
  launcher=()
  if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release "${launcher[@]}"
fi
cmake --build "$BUILD_DIR" -j "$JOBS" "$@"
