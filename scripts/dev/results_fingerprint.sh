#!/usr/bin/env bash
# Developer tool: regenerates every shipped result (the paper experiment, the per-world
# experiments, the shipped sweeps, the comparison, the drive, the plan) into OUT and prints one
# sha256 per result file. Run it before and after a change that must not change results and
# diff the two listings (provenance.json and timings.csv are left out: they name the revision
# and the wall clock).
#   scripts/dev/results_fingerprint.sh OUT [--quick]      (--quick: no multi_failures sweep)
set -euo pipefail
cd "$(dirname "$0")/../.."
OUT=${1:?usage: results_fingerprint.sh OUT [--quick]}
QUICK=${2:-}
IBIS=${IBIS:-${IBIS_BUILD_DIR:-build}/apps/ibis}
rm -rf "$OUT"; mkdir -p "$OUT"
run() { local name=$1; shift; mkdir -p "$OUT/$name"; "$IBIS" run "$@" --out "$OUT/$name" > "$OUT/$name/table.txt"; }
run paper experiments/paper/paper.yaml
run sim1 experiments/paper/sim1.yaml
for w in experiments/world_runs/*.yaml; do
  n=$(basename "$w" .yaml)
  run "world_$n" "$w"
done
sweeps="single_failures onset_times fault_types gps_failures"
[ "$QUICK" = "--quick" ] || sweeps="$sweeps multi_failures"
for s in $sweeps; do
  "$IBIS" sweep "experiments/paper/$s.yaml" --out "$OUT/sweep_$s" --jobs 2 --no-progress > /dev/null
done
"$IBIS" compare experiments/paper/compare.yaml --out "$OUT/compare" > "$OUT/compare_table.txt"
"$IBIS" drive maps/paper.yaml --robot experiments/robots/ibis.yaml --teleop experiments/paper/teleop_drive.csv > "$OUT/drive.txt"
"$IBIS" plan maps/paper.yaml --out "$OUT/plan" --planner rrtstar bitstar --iterations 2000 --seed 1 > /dev/null; rm -f "$OUT/plan/plan.json"
cd "$OUT"
find . -name "*table*.txt" -exec sed -i "s|$OUT|OUT|g" {} +
find . -type f ! -name provenance.json ! -name timings.csv ! -name '*.log' -print0 | sort -z | xargs -0 sha256sum
