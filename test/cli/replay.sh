#!/usr/bin/env bash
# ibis replay / ibis rawlog: a recorded run replays exactly, a stock mrpt-common dataset replays
# with the shipped label map, inject writes a readable faulted copy, bad logs exit as documented.
set -u
IBIS=$1; SRC=$2
cd "$SRC"
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
err() { echo "FAIL: $*"; fail=1; }
R=experiments/robots/ibis.yaml
"$IBIS" run experiments/paper/sim1.yaml --out "$tmp/run" --rawlog "$tmp/sim1.rawlog" > /dev/null || err "run"
"$IBIS" replay "$tmp/sim1.rawlog" --robot $R --experiment experiments/paper/sim1.yaml --out "$tmp/rep" > "$tmp/o.txt" || err "replay exit $?"
# The replay's commands, behaviours and modes are those of the run (timeseries.csv columns)
python3 - "$tmp/run/sim1/timeseries.csv" "$tmp/rep/timeseries.csv" <<'PY' || err "round trip differs"
import csv, sys
a = list(csv.DictReader(open(sys.argv[1]))); b = list(csv.DictReader(open(sys.argv[2])))
assert len(a) == len(b) and len(a) > 100, (len(a), len(b))
for x, y in zip(a, b):
    for c in ("t_s", "u_L_mps", "u_R_mps", "c1", "c2", "c3", "c4", "water_tank", "behaviour", "mode"):
        assert x[c] == y[c], (c, x["t_s"], x[c], y[c])
PY
grep -q '"steps": ' "$tmp/rep/summary.json" || err "summary lacks steps"
# Faulted replay: divergence fields
printf 'faults:\n  - {sensor: scanner, type: comm_error, onset_s: 5}\n' > "$tmp/f.yaml"
"$IBIS" replay "$tmp/sim1.rawlog" --robot $R --experiment experiments/paper/sim1.yaml --faults "$tmp/f.yaml" --out "$tmp/frep" > /dev/null || err "faulted replay"
python3 -c "import json,sys; s=json.load(open('$tmp/frep/summary.json')); assert s['divergence_rms_mps']>0 and s['first_divergence_s']>=5 and s['detection']['detected']==1, s" || err "faulted summary"
# Inject, then validate and replay the copy
"$IBIS" rawlog inject "$tmp/sim1.rawlog" --robot $R --faults "$tmp/f.yaml" --out "$tmp/faulted.rawlog" > /dev/null || err "inject"
[ -s "$tmp/faulted_ledger.csv" ] || err "no ledger"
"$IBIS" validate "$tmp/faulted.rawlog" | grep -q "MRPT rawlog" || err "validate rawlog"
# Stock dataset of mrpt-common with the shipped label map
DS=/usr/share/mrpt/datasets/localization_demo.rawlog
"$IBIS" validate experiments/replay/mrpt_laser_labels.yaml | grep -q "label map" || err "validate label map"
"$IBIS" replay $DS --robot $R --labels experiments/replay/mrpt_laser_labels.yaml --goal 20,0 --out "$tmp/ds" > /dev/null || err "stock dataset replay"
# Bad input
"$IBIS" replay experiments/paper/sim1.yaml --robot $R --out "$tmp/x" > /dev/null 2>&1; [ $? -eq 2 ] || err "not a rawlog: exit 2"
out=$("$IBIS" replay $DS --robot $R --out "$tmp/x" 2>&1); rc=$?
[ $rc -eq 2 ] && echo "$out" | grep -q "CObservation2DRangeScan ''" || err "no match: exit 2 with the classes found ($rc): $out"
head -c 600000 "$tmp/sim1.rawlog" > "$tmp/cut.rawlog"
out=$("$IBIS" replay "$tmp/cut.rawlog" --experiment experiments/paper/sim1.yaml --out "$tmp/c" 2>&1); rc=$?
[ $rc -eq 1 ] && echo "$out" | grep -q "warning: .*entry [0-9]" || err "truncated: exit 1 with the entry index ($rc): $out"
"$IBIS" replay "$tmp/cut.rawlog" --experiment experiments/paper/sim1.yaml --allow-truncated --out "$tmp/c" > /dev/null 2>&1 || err "--allow-truncated"
{ printf '\x1f\x8b\x08\x00\x00\x00\x00\x00\x00\x03'; head -c 3000 /dev/urandom; } > "$tmp/garbage.rawlog"
"$IBIS" replay "$tmp/garbage.rawlog" --robot $R --out "$tmp/g" > /dev/null 2>&1; [ $? -eq 2 ] || err "gzip garbage: exit 2"
printf 'bindings:\n  scanner: {label: LASER}\n  sonar9: {label: S}\n' > "$tmp/bad_map.yaml"
out=$("$IBIS" replay $DS --robot $R --labels "$tmp/bad_map.yaml" --out "$tmp/x" 2>&1); rc=$?
[ $rc -eq 2 ] && echo "$out" | grep -q "bad_map.yaml:3: bindings.sonar9: unknown sensor" || err "bad label map ($rc): $out"
[ $fail -eq 0 ] && echo "replay: all checks passed"
exit $fail
