#!/usr/bin/env bash
# ibis sensitivity end to end (SALib design -> design-matrix sweep -> SALib analysis):
#  1. the Ishigami function: the indices match the analytic ones (S1 = 0.314, 0.442, 0;
#     ST = 0.558, 0.442, 0.244) within 0.05, and S13 = 0.244;
#  2. on the robot, a factor that cannot act (the front radar's failure time) gets ST = 0
#     within its interval while the scanner's does not;
#  3. a bad spec is refused with exit 2 naming the file and key;
#  4. the indices do not depend on --jobs (the analysis runs in that many processes).
set -u
IBIS=$1
SRC=$2
tmp=$(mktemp -d "${TMPDIR:-/tmp}/ibis_sensitivity_XXXXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
PY=${IBIS_PYTHON:-}
if [ -z "$PY" ]; then if [ -x "$SRC/.venv/bin/python" ]; then PY="$SRC/.venv/bin/python"; else PY=python3; fi; fi
"$PY" -c "import SALib, pandas, matplotlib, yaml" 2>/dev/null || fail "python with SALib not available (run scripts/setup.sh)"
export IBIS_PYTHON="$PY"

"$IBIS" sensitivity "$SRC/test/data/sensitivity/ishigami.yaml" --out "$tmp/ish" --jobs 2 > "$tmp/ish.txt" || fail "ishigami run"
[ "$(wc -l < "$tmp/ish/episodes/results.csv")" -eq $((1024 * 8 + 1)) ] || fail "ishigami: not N(2D+2) episodes"
"$PY" - "$tmp/ish" <<'PYEOF' || fail "ishigami indices"
import csv, sys
rows = {r["factor"]: r for r in csv.DictReader(open(sys.argv[1] + "/indices.csv"))}
exact = {"x1": (0.3139, 0.5576), "x2": (0.4424, 0.4424), "x3": (0.0, 0.2437)}
for f, (s1, st) in exact.items():
    r = rows[f]
    for name, want in (("S1", s1), ("ST", st)):
        got = float(r[name])
        if abs(got - want) > 0.05:
            sys.exit(f"{f} {name} = {got:.4f}, exact {want:.4f}")
s2 = {(r["factor_i"], r["factor_j"]): float(r["S2"]) for r in csv.DictReader(open(sys.argv[1] + "/S2.csv"))}
if abs(s2[("x1", "x3")] - 0.2437) > 0.08:
    sys.exit(f"S13 = {s2[('x1', 'x3')]:.4f}, exact 0.2437")
PYEOF
grep -q "^## y" "$tmp/ish/report.md" || fail "no report section for y"
[ "$(head -c 8 "$tmp/ish/y.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] || fail "no bar chart"
# The analysis runs in --jobs processes: one process gives the same indices and report.
"$IBIS" sensitivity "$SRC/test/data/sensitivity/ishigami.yaml" --out "$tmp/ish1" --jobs 1 > /dev/null || fail "ishigami --jobs 1"
for f in indices.csv S2.csv report.md; do
  cmp -s "$tmp/ish/$f" "$tmp/ish1/$f" || fail "ishigami $f differs between --jobs 2 and --jobs 1"
done

"$IBIS" sensitivity "$SRC/test/data/sensitivity/inert.yaml" --out "$tmp/inert" --jobs 2 > /dev/null || fail "inert run"
"$PY" - "$tmp/inert" <<'PYEOF' || fail "a factor that cannot act"
import csv, sys
rows = {(r["output"], r["factor"]): r for r in csv.DictReader(open(sys.argv[1] + "/indices.csv"))}
for out in ("T_s", "E_m2s"):
    radar, scanner = rows[(out, "radar_front")], rows[(out, "scanner")]
    if abs(float(radar["ST"])) > max(1e-9, float(radar["ST_conf"] or 0)):
        sys.exit(f"{out}: radar_front ST = {radar['ST']} ± {radar['ST_conf']}, expected 0")
    if float(scanner["ST"]) < 0.5:
        sys.exit(f"{out}: scanner ST = {scanner['ST']}, expected the variance")
PYEOF

printf 'name: bad\nanalytic: ishigami\nsamples: 100\n' > "$tmp/bad.yaml"
"$IBIS" sensitivity "$tmp/bad.yaml" --out "$tmp/bad" > /dev/null 2> "$tmp/err.txt"
[ $? -eq 2 ] || fail "a bad spec did not exit 2"
grep -qF "bad.yaml: samples:" "$tmp/err.txt" || fail "the error does not name the file and key: $(cat "$tmp/err.txt")"
echo ok
