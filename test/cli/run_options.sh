#!/usr/bin/env bash
# ibis run's options and the defaults of the other commands (README "Commands"):
# --jobs gives the same bytes as one process, --timeseries control|none, the whole command line in
# provenance.json, per-run rawlog names printed, the fitted reference labelled, calibrate's --out
# required, plan's default robot found from any directory, compare's folders without parentheses.
set -u
IBIS=$(readlink -f "$1"); SRC=$2
cd "$SRC"
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
check() { if ! eval "$2"; then echo "FAIL: $1"; fail=1; fi; }

EXP=experiments/paper/paper.yaml
"$IBIS" run "$EXP" --out "$tmp/j1" --jobs 1 > "$tmp/j1.txt" || { echo "FAIL: run --jobs 1"; fail=1; }
"$IBIS" run "$EXP" --out "$tmp/j2" --jobs 2 --rawlog "$tmp/log.rawlog" > "$tmp/j2.txt" || { echo "FAIL: run --jobs 2"; fail=1; }
for r in sim1 sim2 sim3; do
  check "--jobs 2 changes $r/summary.json" "cmp -s $tmp/j1/$r/summary.json $tmp/j2/$r/summary.json"
  check "--jobs 2 changes $r/timeseries.csv" "cmp -s $tmp/j1/$r/timeseries.csv $tmp/j2/$r/timeseries.csv"
  check "rawlog of $r not at ${tmp}/log_$r.rawlog" "[ -s $tmp/log_$r.rawlog ]"
  check "rawlog of $r not printed" "grep -q 'log_$r.rawlog' $tmp/j2.txt"
done
# The table is the same whichever process ran the run (the worker hands back exact values).
check "--jobs 2 changes the table" "diff <(sed -n '/^run /,/pairwise/p' $tmp/j1.txt) <(sed -n '/^run /,/pairwise/p' $tmp/j2.txt) > /dev/null"
check "provenance lacks --out" "grep -q -- '--out $tmp/j2' $tmp/j2/sim1/provenance.json"
check "provenance lacks --rawlog" "grep -q -- '--rawlog $tmp/log.rawlog' $tmp/j2/sim1/provenance.json"
check "provenance lacks --jobs" "grep -q -- '--jobs 2' $tmp/j2/sim1/provenance.json"
# Simulation 1 is the calibration target: its difference row says so, once; the others do not.
check "fitted label not once" "[ \$(grep -c 'difference (fitted)' $tmp/j1.txt) -eq 1 ]"
check "prediction rows lost" "[ \$(grep -c '^  difference *[-+]' $tmp/j1.txt) -eq 2 ]"

SIM1=experiments/paper/sim1.yaml
"$IBIS" run "$SIM1" --out "$tmp/full" > /dev/null
"$IBIS" run "$SIM1" --out "$tmp/ctl" --timeseries control > /dev/null
"$IBIS" run "$SIM1" --out "$tmp/none" --timeseries none > "$tmp/none.txt"
check "control keeps sensor columns" "! head -1 $tmp/ctl/sim1/timeseries.csv | grep -Eq 'scan_|rf_|u_L1_mps'"
check "control lost the weights" "head -1 $tmp/ctl/sim1/timeseries.csv | grep -q ',c1,c2,c3,c4,'"
check "control has another row count" "[ \$(wc -l < $tmp/ctl/sim1/timeseries.csv) -eq \$(wc -l < $tmp/full/sim1/timeseries.csv) ]"
check "control is not smaller" "[ \$(stat -c %s $tmp/ctl/sim1/timeseries.csv) -lt \$(stat -c %s $tmp/full/sim1/timeseries.csv) ]"
# The shared columns hold the same values: t_s..nearest_obstacle_m are the first 15 of both.
check "control changes shared columns" "cmp -s <(cut -d, -f1-15 $tmp/ctl/sim1/timeseries.csv) <(cut -d, -f1-15 $tmp/full/sim1/timeseries.csv)"
check "none wrote a time series" "[ ! -e $tmp/none/sim1/timeseries.csv ]"
check "none changes the summary" "cmp -s $tmp/none/sim1/summary.json $tmp/full/sim1/summary.json"
check "none still lists timeseries.csv" "! grep -q timeseries.csv $tmp/none.txt"
out=$("$IBIS" run "$SIM1" --timeseries some --out "$tmp/x" 2>&1); rc=$?
check "bad --timeseries not exit 2 ($rc)" "[ $rc -eq 2 ]"

# A navlog is the IBIS navigator's: asking one of a baseline is refused before anything runs.
sed -e "s|^baseline:.*||" -e "s|\.\./\.\./maps|$SRC/maps|; s|\.\./robots|$SRC/experiments/robots|; s|\.\./controllers|$SRC/experiments/controllers|" \
  "$SIM1" > "$tmp/tracker.yaml"
echo "baseline: {type: path_tracker}" >> "$tmp/tracker.yaml"
out=$("$IBIS" run "$tmp/tracker.yaml" --navlog "$tmp/t.navlog" --out "$tmp/t" 2>&1); rc=$?
check "navlog of a baseline: exit $rc" "[ $rc -eq 2 ] && echo \"\$out\" | grep -q 'only the ibis controller writes a navlog'"
"$IBIS" run "$SIM1" --navlog "$tmp/n.navlog" --out "$tmp/n" > /dev/null
check "navlog not written" "[ -s $tmp/n.navlog ]"

# calibrate never writes the shipped file by default: --out is required.
out=$("$IBIS" calibrate "$SIM1" --seeds 1 --starts 1 --max-iterations 0 2>&1); rc=$?
check "calibrate without --out: exit $rc" "[ $rc -eq 2 ] && echo \"\$out\" | grep -q -- '--out FILE is required'"

# plan's default robot file does not depend on the current directory.
(cd "$tmp" && "$IBIS" plan "$SRC/maps/paper.yaml" --planner rrtstar --iterations 200 > plan.txt 2>&1); rc=$?
check "plan from another directory: exit $rc" "[ $rc -eq 0 ]"
out=$(IBIS_DATA_DIR="$tmp/nowhere" "$IBIS" plan maps/paper.yaml --planner rrtstar --iterations 200 2>&1); rc=$?
check "IBIS_DATA_DIR not honoured (exit $rc)" "[ $rc -eq 2 ] && echo \"\$out\" | grep -q nowhere"

# compare: one folder per controller, named without parentheses.
"$IBIS" compare "$SIM1" --controllers 'path_tracker(optimum)' --out "$tmp/cmp" > "$tmp/cmp.txt" || { echo "FAIL: compare"; fail=1; }
check "compare folder name" "[ -s $tmp/cmp/sim1/path_tracker_optimum/summary.json ]"
check "compare heading does not say where the optimum ends" "grep -q 'to the goal circle of radius' $tmp/cmp.txt"

[ $fail -eq 0 ] && echo "run_options: all checks passed"
exit $fail
