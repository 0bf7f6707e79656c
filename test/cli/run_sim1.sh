#!/usr/bin/env bash
# ibis run on the study's Simulation 1: the run reaches the goal without collision, writes the
# documented files, is byte-identical for the same seed, and plot_run.py draws it.
set -u
IBIS=$1; SRC=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$IBIS" run "$SRC/experiments/paper/sim1.yaml" --out "$tmp/a" --rawlog "$tmp/a.rawlog" --navlog "$tmp/a.navlog" > "$tmp/out.txt" || { echo "FAIL: run exit $?"; cat "$tmp/out.txt"; exit 1; }
cat "$tmp/out.txt"
for f in summary.json timeseries.csv provenance.json; do [ -s "$tmp/a/sim1/$f" ] || { echo "FAIL: missing $f"; exit 1; }; done
[ -s "$tmp/a.rawlog" ] || { echo "FAIL: no rawlog"; exit 1; }
[ -s "$tmp/a.navlog" ] || { echo "FAIL: no navlog"; exit 1; }
grep -q '"reached": true' "$tmp/a/sim1/summary.json" || { echo "FAIL: goal not reached"; cat "$tmp/a/sim1/summary.json"; exit 1; }
grep -q '"collisions": 0,' "$tmp/a/sim1/summary.json" || { echo "FAIL: collisions"; exit 1; }
grep -q "study Table 1" "$tmp/out.txt" || { echo "FAIL: table lacks the study's reference row"; exit 1; }
"$IBIS" run "$SRC/experiments/paper/sim1.yaml" --out "$tmp/b" > /dev/null || exit 1
for f in summary.json timeseries.csv provenance.json; do
  cmp -s "$tmp/a/sim1/$f" "$tmp/b/sim1/$f" || { echo "FAIL: $f differs between two runs with the same seed"; exit 1; }
done
"$IBIS" run "$SRC/experiments/paper/sim1.yaml" --out "$tmp/c" --seed 2 > /dev/null || exit 1
cmp -s "$tmp/a/sim1/timeseries.csv" "$tmp/c/sim1/timeseries.csv" && { echo "FAIL: another seed gave identical noise"; exit 1; }
# The project venv (scripts/setup.sh) unless IBIS_PYTHON names another interpreter.
PY=${IBIS_PYTHON:-}
if [ -z "$PY" ]; then if [ -x "$SRC/.venv/bin/python" ]; then PY="$SRC/.venv/bin/python"; else PY=python3; fi; fi
if "$PY" -c "import matplotlib, pandas, yaml" 2>/dev/null; then
  "$PY" "$SRC/scripts/plot_run.py" "$tmp/a/sim1" --out "$tmp/fig4.png" || { echo "FAIL: plot_run.py"; exit 1; }
  [ -s "$tmp/fig4.png" ] || { echo "FAIL: no PNG"; exit 1; }
else
  echo "FAIL: python with matplotlib/pandas/yaml not available (run scripts/setup.sh)"; exit 1
fi
echo "run sim1: ok"
