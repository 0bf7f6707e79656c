#!/usr/bin/env bash
# ibis plan: outputs and their consistency, reproducibility with --seed/--iterations, exit codes,
# and the OMPL benchmark log through ompl_benchmark_statistics (Debian package ompl-demos) when
# it is installed (or OMPL_BENCHMARK_STATISTICS points at the script).
set -u
IBIS=$1; SRC=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
R=(--robot "$SRC/experiments/robots/ibis.yaml")

"$IBIS" plan "$SRC/maps/paper.yaml" "${R[@]}" --time 1 --out "$tmp/a" > "$tmp/a.txt" 2>&1; rc=$?
[ $rc -eq 0 ] || { cat "$tmp/a.txt"; fail "plan exit $rc"; }
for f in optimum rrtstar informed_rrtstar prmstar bitstar; do
  [ -s "$tmp/a/$f.csv" ] || fail "no $f.csv"
  [ "$(head -1 "$tmp/a/$f.csv")" = "x_m,y_m" ] || fail "$f.csv header"
done
grep -q "optimum (exact)" "$tmp/a.txt" || fail "no table"
python3 - "$tmp/a" <<'PY' || fail "plan.json inconsistent"
import csv, json, math, sys
d = sys.argv[1]
j = json.load(open(d + "/plan.json"))
opt = j["optimum_length_m"]
assert opt is not None and 25.5 < opt < 25.5 * 1.1, opt
def length(name):
    pts = [(float(r["x_m"]), float(r["y_m"])) for r in csv.DictReader(open(f"{d}/{name}.csv"))]
    assert pts[0] == (0.0, 0.0) and pts[-1] == (25.5, 0.0), (name, pts[0], pts[-1])
    return sum(math.dist(a, b) for a, b in zip(pts, pts[1:]))
assert opt <= length("optimum") <= opt * 1.001
for name in ["rrtstar", "informed_rrtstar", "prmstar", "bitstar"]:
    p = j["planners"][name]
    assert p["solved"], name
    assert abs(p["length_m"] - length(name)) < 1e-6 * p["length_m"], name
    assert abs(p["gap_to_optimum"] - (p["length_m"] / opt - 1)) < 1e-9, name
    assert 0 <= p["gap_to_optimum"] < 0.15, (name, p["gap_to_optimum"])
    assert p["time_s"] > 0
# --time 1 bounds the whole command: the four planners share what the exact search left (they
# used to get 1 s each); a little slack for a planner's last iteration on a loaded machine.
assert j["time_budget_s"] < 1.0 and not j["optimum_timed_out"]
assert j["optimum_time_s"] + sum(p["time_s"] for p in j["planners"].values()) < 1.25, j
PY

# Same seed and iteration budget: byte-identical paths; another seed: a different RRT* path.
for i in 1 2; do
  "$IBIS" plan "$SRC/maps/paper.yaml" "${R[@]}" --planner rrtstar bitstar --iterations 2000 --seed 5 --out "$tmp/s$i" > /dev/null 2>&1 || fail "seeded run $i"
done
cmp -s "$tmp/s1/rrtstar.csv" "$tmp/s2/rrtstar.csv" || fail "rrtstar not reproducible with --seed 5 --iterations 2000"
cmp -s "$tmp/s1/bitstar.csv" "$tmp/s2/bitstar.csv" || fail "bitstar not reproducible with --seed 5 --iterations 2000"
"$IBIS" plan "$SRC/maps/paper.yaml" "${R[@]}" --planner rrtstar --iterations 2000 --seed 6 --out "$tmp/s3" > /dev/null 2>&1 || fail "seed 6 run"
cmp -s "$tmp/s1/rrtstar.csv" "$tmp/s3/rrtstar.csv" && fail "seeds 5 and 6 gave the same rrtstar path"

# Exit codes: bad input 2, no path 1.
"$IBIS" plan "$SRC/maps/paper.yaml" "${R[@]}" --planner dubins > /dev/null 2>&1; [ $? -eq 2 ] || fail "unknown planner must exit 2"
"$IBIS" plan "$SRC/maps/paper.yaml" "${R[@]}" --benchmark 2 > /dev/null 2>&1; [ $? -eq 2 ] || fail "--benchmark without --out must exit 2"
"$IBIS" plan "$SRC/maps/paper.yaml" "${R[@]}" --seed 0 > /dev/null 2>&1; [ $? -eq 2 ] || fail "--seed 0 must exit 2"
cat > "$tmp/closed.yaml" <<'YAML'
name: closed
bounds: {x_min_m: -10, x_max_m: 10, y_min_m: -10, y_max_m: 10}
origin: {latitude_deg: 52.2297, longitude_deg: 21.0122, height_m: 100}
start: {x_m: -6, y_m: 0, yaw_deg: 0}
goal: {x_m: 3, y_m: 0}
obstacles:
  - {type: box, name: n, x_m: 3, y_m: 2, length_m: 4.2, width_m: 0.2, yaw_deg: 0, height_m: 1}
  - {type: box, name: s, x_m: 3, y_m: -2, length_m: 4.2, width_m: 0.2, yaw_deg: 0, height_m: 1}
  - {type: box, name: e, x_m: 5, y_m: 0, length_m: 0.2, width_m: 4.2, yaw_deg: 0, height_m: 1}
  - {type: box, name: w, x_m: 1, y_m: 0, length_m: 0.2, width_m: 4.2, yaw_deg: 0, height_m: 1}
YAML
"$IBIS" plan "$tmp/closed.yaml" "${R[@]}" --planner rrtstar --time 0.05 --out "$tmp/c" > "$tmp/c.txt" 2>&1; rc=$?
[ $rc -eq 1 ] || { cat "$tmp/c.txt"; fail "enclosed goal must exit 1 (got $rc)"; }
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['optimum_length_m'] is None and not j['planners']['rrtstar']['solved']" "$tmp/c/plan.json" || fail "closed plan.json"

# --time bounds the whole command, the exact search included: the 1,000-obstacle field's optimum
# takes milliseconds; with a budget already spent on loading it is reported as timed out and,
# with no planner solution either, the exit code is 1 with a message naming --time.
F="$SRC/test/data/worlds/field1000.yaml"
"$IBIS" plan "$F" "${R[@]}" --planner rrtstar --time 2 --out "$tmp/f" > "$tmp/f.txt" 2>&1 || { cat "$tmp/f.txt"; fail "field1000 plan"; }
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert 72.1 < j['optimum_length_m'] < 76 and not j['optimum_timed_out'], j" "$tmp/f/plan.json" || fail "field1000 optimum"
"$IBIS" plan "$F" "${R[@]}" --planner rrtstar --time 0.001 --out "$tmp/t" > "$tmp/t.txt" 2>&1; rc=$?
[ $rc -eq 1 ] || { cat "$tmp/t.txt"; fail "a spent --time budget must exit 1 (got $rc)"; }
grep -q "within --time" "$tmp/t.txt" || fail "time-out message"
grep -q "optimum (exact) *timeout" "$tmp/t.txt" || fail "time-out row"
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['optimum_timed_out'] and j['optimum_length_m'] is None" "$tmp/t/plan.json" || fail "timed-out plan.json"

# OMPL benchmark log -> Planner Arena database.
"$IBIS" plan "$SRC/maps/paper.yaml" "${R[@]}" --planner rrtstar bitstar --time 0.1 --benchmark 2 --out "$tmp/b" > /dev/null 2>&1 || fail "benchmark run"
log="$tmp/b/benchmark.log"
[ -s "$log" ] || fail "no benchmark.log"
grep -q "^2 planners" "$log" || fail "benchmark.log: planner count"
grep -q "^2 runs per planner" "$log" || fail "benchmark.log: run count"
grep -q "^geometric_rrtstar$" "$log" && grep -q "^geometric_bitstar$" "$log" || fail "benchmark.log: planner names"
# BIT*'s progress properties race with its planning thread in OMPL 1.5 (a crash about once in 30
# runs): ibis removes them, so its block of the log has none; RRT*'s are still sampled.
python3 - "$log" <<'PY' || fail "benchmark.log: progress properties (none for BIT*, some for RRT*)"
import sys
blocks = {}
name = None
for line in open(sys.argv[1]):
    line = line.rstrip("\n")
    if line.startswith("geometric_"):
        name = line
        blocks[name] = []
    elif name:
        blocks[name].append(line)
has = {n: any(l.endswith("progress properties for each run") for l in b) for n, b in blocks.items()}
assert has == {"geometric_rrtstar": True, "geometric_bitstar": False}, has
PY
stats=${OMPL_BENCHMARK_STATISTICS:-$(command -v ompl_benchmark_statistics || true)}
if [ -n "$stats" ]; then
  python3 "$stats" "$log" -d "$tmp/b/bench.db" > "$tmp/b/stats.txt" 2>&1 || { cat "$tmp/b/stats.txt"; fail "ompl_benchmark_statistics rejected the log"; }
  python3 - "$tmp/b/bench.db" <<'PY' || fail "benchmark database content"
import sqlite3, sys
c = sqlite3.connect(sys.argv[1])
rows = c.execute("select p.name, count(*), sum(r.solved) from runs r join plannerConfigs p on r.plannerid = p.id group by p.name").fetchall()
assert sorted(r[0] for r in rows) == ["geometric_bitstar", "geometric_rrtstar"], rows
assert all(r[1] == 2 and r[2] == 2 for r in rows), rows
assert c.execute("select count(*) from progress").fetchone()[0] > 0
PY
  echo "plan: ok (benchmark log converted by $stats)"
else
  echo "plan: ok (ompl_benchmark_statistics not installed: package ompl-demos; log format checked only)"
fi
