#!/usr/bin/env bash
# ibis run on the study's Simulation 1: the run reaches the goal without collision, writes the
# documented files, is byte-identical for the same seed, and plot_run.py draws it as PNG, PDF and
# SVG (the right magic bytes, text kept as text, the same bytes twice) and rejects bad options.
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
for f in summary.json timeseries.csv; do
  cmp -s "$tmp/a/sim1/$f" "$tmp/b/sim1/$f" || { echo "FAIL: $f differs between two runs with the same seed"; exit 1; }
done
# provenance.json records the command line, which names each run's own --out: the rest is identical.
cmp -s <(grep -v '"command_line"' "$tmp/a/sim1/provenance.json") <(grep -v '"command_line"' "$tmp/b/sim1/provenance.json") ||
  { echo "FAIL: provenance.json differs between two runs with the same seed"; exit 1; }
grep -q -- "--navlog $tmp/a.navlog" "$tmp/a/sim1/provenance.json" || { echo "FAIL: provenance lacks the command line"; exit 1; }
"$IBIS" run "$SRC/experiments/paper/sim1.yaml" --out "$tmp/c" --seed 2 > /dev/null || exit 1
cmp -s "$tmp/a/sim1/timeseries.csv" "$tmp/c/sim1/timeseries.csv" && { echo "FAIL: another seed gave identical noise"; exit 1; }
# The project venv (scripts/setup.sh) unless IBIS_PYTHON names another interpreter.
PY=${IBIS_PYTHON:-}
if [ -z "$PY" ]; then if [ -x "$SRC/.venv/bin/python" ]; then PY="$SRC/.venv/bin/python"; else PY=python3; fi; fi
"$PY" -c "import matplotlib, pandas, yaml" 2>/dev/null || { echo "FAIL: python with matplotlib/pandas/yaml not available (run scripts/setup.sh)"; exit 1; }
PLOT=("$PY" "$SRC/scripts/plot_run.py")
magic() { head -c "$2" "$1" | od -An -tx1 | tr -d ' \n'; }
# PNG by default (format from --out's extension), SVG and PDF on request; each file with its magic bytes.
"${PLOT[@]}" "$tmp/a/sim1" --out "$tmp/fig4.png" > /dev/null || { echo "FAIL: plot_run.py png"; exit 1; }
[ "$(magic "$tmp/fig4.png" 8)" = "89504e470d0a1a0a" ] || { echo "FAIL: fig4.png is not a PNG"; exit 1; }
"${PLOT[@]}" "$tmp/a/sim1" --format pdf --out "$tmp/fig4.pdf" > /dev/null || { echo "FAIL: plot_run.py --format pdf"; exit 1; }
[ "$(head -c 5 "$tmp/fig4.pdf")" = "%PDF-" ] || { echo "FAIL: fig4.pdf is not a PDF"; exit 1; }
# --format svg without --out writes RUN_DIR/fig4.svg: an SVG document whose text is text (title, panels)
"${PLOT[@]}" "$tmp/a/sim1" --format svg > /dev/null || { echo "FAIL: plot_run.py --format svg"; exit 1; }
svg="$tmp/a/sim1/fig4.svg"
[ "$(head -c 5 "$svg")" = "<?xml" ] && grep -q "<svg" "$svg" || { echo "FAIL: $svg is not an SVG"; exit 1; }
for text in "sim1 / sim1 (seed 1): no faults" "(a) trajectory" "(i) weights" "L+50" "start (with"; do
  grep -qF "$text" "$svg" || { echo "FAIL: the SVG lacks the text '$text'"; exit 1; }
done
# the same run gives the same SVG bytes (no date, fixed ids)
"${PLOT[@]}" "$tmp/a/sim1" --out "$tmp/again.svg" > /dev/null || { echo "FAIL: plot_run.py svg again"; exit 1; }
cmp -s "$svg" "$tmp/again.svg" || { echo "FAIL: two SVGs of one run differ"; exit 1; }
# bad input: exit 2 with a message
"${PLOT[@]}" "$tmp/a/sim1" --format svg --out "$tmp/x.pdf" > /dev/null 2> "$tmp/err.txt"; rc=$?
[ $rc -eq 2 ] && grep -q "extension .pdf but --format is svg" "$tmp/err.txt" || { echo "FAIL: conflicting --format/--out: exit $rc"; cat "$tmp/err.txt"; exit 1; }
"${PLOT[@]}" "$tmp/a/sim1" --format gif > /dev/null 2>&1; rc=$?
[ $rc -eq 2 ] || { echo "FAIL: --format gif: exit $rc, expected 2"; exit 1; }
"${PLOT[@]}" "$tmp/nonexistent" > /dev/null 2> "$tmp/err.txt"; rc=$?
[ $rc -eq 2 ] && grep -q "timeseries.csv not found" "$tmp/err.txt" || { echo "FAIL: missing run dir: exit $rc"; exit 1; }
echo "run sim1: ok"
