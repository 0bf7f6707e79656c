#!/usr/bin/env bash
# ibis suite on a four-episode suite: suite.csv is the same bytes for --jobs 1 and 2, rows are
# scored (score = reached x min(1, optimum / T)), the worlds are written, summary.md has its
# tables, scripts/plot_suite.py draws the figure, and bad input exits 2.
set -u
IBIS=$1; SRC=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cat > "$tmp/s.yaml" <<EOF2
name: tiny
experiment: $SRC/experiments/suite/base.yaml
controllers: {ibis: {type: ibis}, path_tracker: {type: path_tracker}}
worlds: [{kind: gap_wall, seed: 1, difficulty: 0}, {kind: long_wall, seed: 2, difficulty: 0}]
EOF2
"$IBIS" suite "$tmp/s.yaml" --seeds 1 --jobs 1 --out "$tmp/a" > /dev/null || fail "suite --jobs 1 exit $?"
"$IBIS" suite "$tmp/s.yaml" --seeds 1 --jobs 2 --out "$tmp/b" > /dev/null || fail "suite --jobs 2 exit $?"
cmp -s "$tmp/a/suite.csv" "$tmp/b/suite.csv" || fail "suite.csv differs between --jobs 1 and --jobs 2"
[ "$(wc -l < "$tmp/a/suite.csv")" -eq 5 ] || fail "want a header and 4 rows"
[ -s "$tmp/a/worlds/gap_wall_d0.00_s1.yaml" ] || fail "the generated world was not written"
"$IBIS" validate "$tmp/a/worlds/long_wall_d0.00_s2.yaml" > /dev/null || fail "a written world does not validate"
grep -q "^## Per kind and difficulty band" "$tmp/a/summary.md" || fail "summary.md lacks its tables"
# Columns: ... reached(7) ... T_s(13) optimum_time_s(14) score(15): recompute the score.
awk -F, 'NR > 1 { s = ($7 == 1) ? $14 / $13 : 0; if (s > 1) s = 1; d = s - $15; if (d > 1e-6 || d < -1e-6) { print "bad score: " $0; exit 1 } }' \
  "$tmp/a/suite.csv" || fail "score is not reached x min(1, optimum / T)"
PY=${IBIS_PYTHON:-}
if [ -z "$PY" ]; then if [ -x "$SRC/.venv/bin/python" ]; then PY="$SRC/.venv/bin/python"; else PY=python3; fi; fi
if "$PY" -c "import matplotlib" 2>/dev/null; then
  "$PY" "$SRC/scripts/plot_suite.py" "$tmp/a/suite.csv" --out "$tmp/fig.png" > /dev/null || fail "plot_suite.py exit $?"
  [ "$(head -c 4 "$tmp/fig.png" | od -An -c | tr -d ' ')" = "211PNG" ] || fail "not a PNG"
  "$PY" "$SRC/scripts/plot_suite.py" "$tmp/s.yaml" > /dev/null 2>&1; [ $? -eq 2 ] || fail "plot_suite.py on a non-csv must exit 2"
fi
expect2() { "$@" > /dev/null 2>&1; rc=$?; [ $rc -eq 2 ] || fail "exit $rc (want 2): $*"; }
expect2 "$IBIS" suite "$tmp/s.yaml" --controllers nobody --out "$tmp/c"
expect2 "$IBIS" suite "$tmp/s.yaml" --seeds 0 --out "$tmp/c"
expect2 "$IBIS" suite "$tmp/s.yaml"
sed 's/kind: gap_wall/kind: volcano/' "$tmp/s.yaml" > "$tmp/bad.yaml"
expect2 "$IBIS" suite "$tmp/bad.yaml" --out "$tmp/c"
printf 'conditions: [{name: healthy, faults: []}]\n' > "$tmp/f.yaml"
expect2 "$IBIS" suite "$tmp/s.yaml" --faults "$tmp/f.yaml" --out "$tmp/c"
echo "suite: ok"
