#!/usr/bin/env bash
# scripts/plot_sweep.py on a small sweep (3 failure sets x 2 onsets of Simulation 1): the title is
# the sweep's name from --sweep (not the output folder's), the panels are lettered without gaps,
# PNG/SVG/PDF carry their magic bytes, and bad input exits 2.
set -u
IBIS=$1; SRC=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
PY=${IBIS_PYTHON:-}
if [ -z "$PY" ]; then if [ -x "$SRC/.venv/bin/python" ]; then PY="$SRC/.venv/bin/python"; else PY=python3; fi; fi
"$PY" -c "import matplotlib, pandas, yaml" 2>/dev/null || fail "python with matplotlib/pandas/yaml not available (run scripts/setup.sh)"
PLOT=("$PY" "$SRC/scripts/plot_sweep.py")

cat > "$tmp/plot_check.yaml" <<EOF
name: plot_check
description: "three failure sets at two onsets"
experiment: $SRC/experiments/paper/sim1.yaml
factors:
  failed_sensors: {sets: [[], [FR], [scanner]]}
  onset_s: [1, 5]
  seeds: [1]
EOF
"$IBIS" sweep "$tmp/plot_check.yaml" --out "$tmp/out" --jobs 1 --no-progress > "$tmp/sweep.txt" 2>&1 || { cat "$tmp/sweep.txt"; fail "sweep"; }
[ "$(($(wc -l < "$tmp/out/results.csv") - 1))" -eq 6 ] || fail "expected 6 episodes in results.csv"

# SVG at the default path; the text is kept as text, so the title and panel letters can be read
"${PLOT[@]}" "$tmp/out" --sweep "$tmp/plot_check.yaml" --format svg > /dev/null || fail "plot_sweep.py --format svg"
svg="$tmp/out/sensitivity_T_s.svg"
[ "$(head -c 5 "$svg")" = "<?xml" ] && grep -q "<svg" "$svg" || fail "$svg is not an SVG"
grep -qF "plot_check: 6 episodes" "$svg" || fail "the title is not the sweep's name"
grep -qF "three failure sets at two onsets" "$svg" || fail "the title lacks the sweep's description"
grep -qF "out: 6 episodes" "$svg" && fail "the title is the folder's name"
# one failed sensor at most and two onsets: (a) per failure set, (b) T_s vs onset, (c) the
# failure set x onset table, nothing else
grep -qF "(a) change per failure set" "$svg" || fail "no panel (a)"
grep -qF "(b) T_s vs onset time" "$svg" || fail "the onset panel is not (b)"
grep -qF "(c) failure set × onset" "$svg" || fail "the two-factor table is not (c)"
grep -qF "(d)" "$svg" && fail "a panel (d) without a fourth panel"

magic() { head -c "$2" "$1" | od -An -tx1 | tr -d ' \n'; }
"${PLOT[@]}" "$tmp/out" --sweep "$tmp/plot_check.yaml" --out "$tmp/s.png" > /dev/null || fail "plot_sweep.py png"
[ "$(magic "$tmp/s.png" 8)" = "89504e470d0a1a0a" ] || fail "s.png is not a PNG"
"${PLOT[@]}" "$tmp/out" --title "My title" --format pdf --out "$tmp/s.pdf" > /dev/null || fail "plot_sweep.py --format pdf"
[ "$(head -c 5 "$tmp/s.pdf")" = "%PDF-" ] || fail "s.pdf is not a PDF"

"${PLOT[@]}" "$tmp/out" --metric no_such_column > /dev/null 2> "$tmp/err.txt"; rc=$?
[ $rc -eq 2 ] && grep -q "no column no_such_column" "$tmp/err.txt" || fail "unknown --metric: exit $rc"
"${PLOT[@]}" "$tmp/nothing" > /dev/null 2> "$tmp/err.txt"; rc=$?
[ $rc -eq 2 ] && grep -q "results.csv not found" "$tmp/err.txt" || fail "missing sweep dir: exit $rc"
"${PLOT[@]}" "$tmp/out" --format svg --out "$tmp/x.png" > /dev/null 2>&1; rc=$?
[ $rc -eq 2 ] || fail "conflicting --format/--out: exit $rc"
echo "plot_sweep: ok"
