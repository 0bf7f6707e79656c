#!/usr/bin/env bash
# Set up (packages, venv), build (Release), and run the main job, the paper reproduction:
#  1. a scripted teleoperation drive through the paper world (simulator and every sensor);
#  2. the study's Simulations 1-3 with the IBIS controller (experiments/paper/paper.yaml): the six
#     indices beside the study's Tables 1-3, and how many pairwise orderings match;
#  3. the study's Fig. 4 panels for each simulation (runs/paper/simN/fig4.png).
# Extra arguments go to `ibis run` (e.g. --seed 2).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
BUILD_DIR=${IBIS_BUILD_DIR:-build}
OUT=${IBIS_OUT:-runs/paper}
IBIS="$BUILD_DIR/apps/ibis"
echo
echo "== scripted teleoperation drive through the paper world (simulator and sensors) =="
"$IBIS" drive maps/paper.yaml --robot experiments/robots/ibis.yaml --teleop experiments/paper/teleop_drive.csv
echo
echo "== the study's Simulations 1-3 (IBIS semiautonomy controller) =="
"$IBIS" run experiments/paper/paper.yaml --out "$OUT" "$@"
echo
for sim in sim1 sim2 sim3; do
  .venv/bin/python scripts/plot_run.py "$OUT/$sim"
done
