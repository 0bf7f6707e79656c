#!/usr/bin/env bash
# Set up (packages, venv), build, and run the whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
BUILD_DIR=${IBIS_BUILD_DIR:-build}
export IBIS_PYTHON="$PWD/.venv/bin/python"
# IBIS_SLURM=1: a one-node Slurm cluster for cli.slurm to submit to (installs slurm-wlm and munge);
# when it cannot start, cli.slurm runs the array tasks by hand instead.
if [ "${IBIS_SLURM:-0}" = 1 ]; then
  scripts/slurm-local.sh up || echo "[test] no Slurm cluster: cli.slurm runs the job files by hand"
  trap 'scripts/slurm-local.sh down' EXIT
fi
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" "$@"
