#!/usr/bin/env bash
# Set up (packages, venv), build, and run the whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
BUILD_DIR=${IBIS_BUILD_DIR:-build}
export IBIS_PYTHON="$PWD/.venv/bin/python"
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" "$@"
