#!/usr/bin/env bash
# Set up (packages, venv), build, and run the whole test suite with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
BUILD_DIR=${IBIS_BUILD_DIR:-build}
export IBIS_PYTHON="$PWD/.venv/bin/python"
# A one-node Slurm cluster for cli.slurm to submit to (scripts/slurm-local.sh: installs slurm-wlm
# and munge) when run as root; IBIS_SLURM=0 skips it. When it cannot start, cli.slurm runs the
# array tasks by hand instead. A cluster that was already up is left up (another clone may be
# using it); one started here is stopped at the end.
if [ "${IBIS_SLURM:-1}" = 1 ] && [ "$(id -u)" -eq 0 ]; then
  if command -v sinfo > /dev/null && sinfo -h > /dev/null 2>&1; then
    echo "[test] Slurm cluster already up: cli.slurm submits to it"
  elif scripts/slurm-local.sh up; then
    trap 'scripts/slurm-local.sh down' EXIT
  else
    echo "[test] no Slurm cluster: cli.slurm runs the job files by hand"
  fi
fi
ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" "$@"
