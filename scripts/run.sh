#!/usr/bin/env bash
# Set up (packages, venv), build (Release), and run the main job: the study's Simulation 1 on the
# paper world with the IBIS controller, printing the quality indices beside the study's Table 1,
# then draw its Fig. 4 panels. Extra arguments go to `ibis run`.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
BUILD_DIR=${IBIS_BUILD_DIR:-build}
OUT=${IBIS_OUT:-runs/paper}
echo
echo "== scripted teleoperation drive through the paper world (simulator and sensors) =="
"$BUILD_DIR/apps/ibis" drive maps/paper.yaml --robot experiments/robots/ibis.yaml --teleop experiments/paper/teleop_drive.csv
echo
echo "== the study's Simulation 1 (IBIS semiautonomy controller) =="
"$BUILD_DIR/apps/ibis" run experiments/paper/sim1.yaml --out "$OUT" "$@"
.venv/bin/python scripts/plot_run.py "$OUT/sim1"
