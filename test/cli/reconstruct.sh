#!/usr/bin/env bash
# ibis reconstruct with a tiny budget (one free gain, one seed, one start, one iteration): the
# outputs exist and are sorted, the calibrated controller files load, the bytes are the same on 1
# and 2 workers, bad readings files exit 2 naming file:line: key, an unwritable --out exits 1, and
# scripts/plot_reconstruct.py draws the figure.
set -u
IBIS=$1; SRC=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
EXP="$SRC/experiments/paper/paper.yaml"

cat > "$tmp/r.yaml" <<YAML
base: $SRC/experiments/controllers/ibis_default.yaml
budget: {seeds: 1, starts: 1, max_iterations: 1}
readings:
  - name: study
    rests_on: "today's law"
    params: [semiautonomy_speed_max_mps]
  - name: cap
    rests_on: "a failed sensor lowers the top speed"
    controller: {sub_behaviours: {speed: failure_cap_rf}}
    params: [semiautonomy_speed_max_mps]
YAML
"$IBIS" reconstruct "$EXP" --readings "$tmp/r.yaml" --out "$tmp/a" > "$tmp/a.txt" 2>&1 || { cat "$tmp/a.txt"; fail "reconstruct"; }
for f in reconstruct.md reconstruct.csv predictions.csv study/controller.yaml cap/controller.yaml; do
  [ -s "$tmp/a/$f" ] || fail "no $f"
done
[ "$(wc -l < "$tmp/a/reconstruct.csv")" -eq 3 ] || fail "reconstruct.csv: expected a header and 2 rows"
# 2 readings x 3 runs x 6 indices
[ "$(($(wc -l < "$tmp/a/predictions.csv") - 1))" -eq 36 ] || fail "predictions.csv: expected 36 rows"
grep -q "^| 1 | " "$tmp/a/reconstruct.md" && grep -q "^| 2 | " "$tmp/a/reconstruct.md" || fail "no ranked rows"
grep -q "/18 |" "$tmp/a/reconstruct.md" || fail "orderings are not counted of 18"
# sorted: target first, then more orderings (columns: 3 orderings, last target)
o1=$(sed -n 2p "$tmp/a/reconstruct.csv" | cut -d, -f3); o2=$(sed -n 3p "$tmp/a/reconstruct.csv" | cut -d, -f3)
t1=$(sed -n 2p "$tmp/a/reconstruct.csv" | awk -F, '{print $NF}'); t2=$(sed -n 3p "$tmp/a/reconstruct.csv" | awk -F, '{print $NF}')
[ "$t1" -gt "$t2" ] || { [ "$t1" -eq "$t2" ] && [ "$o1" -ge "$o2" ]; } || fail "table not sorted ($t1/$o1 before $t2/$o2)"
"$IBIS" validate "$tmp/a/cap/controller.yaml" > /dev/null 2>&1 || fail "calibrated controller does not load"
grep -q "speed: failure_cap_rf" "$tmp/a/cap/controller.yaml" || fail "the reading's variant is not in its controller file"

"$IBIS" reconstruct "$EXP" --readings "$tmp/r.yaml" --out "$tmp/b" --jobs 2 > /dev/null 2>&1 || fail "reconstruct --jobs 2"
for f in reconstruct.md reconstruct.csv predictions.csv study/controller.yaml cap/controller.yaml; do
  cmp -s "$tmp/a/$f" "$tmp/b/$f" || fail "$f differs between 1 and 2 workers"
done

expect2() {  # file, message fragment
  "$IBIS" reconstruct "$EXP" --readings "$1" --out "$tmp/bad" > "$tmp/e.txt" 2>&1; rc=$?
  [ $rc -eq 2 ] || { cat "$tmp/e.txt"; fail "$1: exit $rc, expected 2"; }
  grep -qF "$2" "$tmp/e.txt" || { cat "$tmp/e.txt"; fail "$1: message lacks '$2'"; }
}
printf 'readings:\n  - name: x\n    rests_on: "y"\n    controller: {sub_behaviours: {speed: nope}}\n' > "$tmp/bad1.yaml"
expect2 "$tmp/bad1.yaml" "bad1.yaml:4"
printf 'readings:\n  - name: x\n    rests_on: "y"\n    params: [warp_drive]\n' > "$tmp/bad2.yaml"
expect2 "$tmp/bad2.yaml" "warp_drive"
printf 'readings:\n  - name: x\n    rests_on: "y"\n  - name: x\n    rests_on: "z"\n' > "$tmp/bad3.yaml"
expect2 "$tmp/bad3.yaml" "bad3.yaml:4"
printf 'budget: {starts: -1}\nreadings:\n  - name: x\n    rests_on: "y"\n' > "$tmp/bad4.yaml"
expect2 "$tmp/bad4.yaml" "budget.starts"
"$IBIS" reconstruct "$EXP" --readings "$tmp/r.yaml" --out "$tmp/c" --only nobody > "$tmp/e.txt" 2>&1
[ $? -eq 2 ] && grep -qF "nobody" "$tmp/e.txt" || fail "--only with an unknown reading is not exit 2"
"$IBIS" reconstruct "$EXP" --readings "$tmp/r.yaml" --out /proc/ibis_reconstruct > /dev/null 2>&1
[ $? -eq 1 ] || fail "an unwritable --out is not exit 1"

PY=${IBIS_PYTHON:-}
if [ -z "$PY" ]; then if [ -x "$SRC/.venv/bin/python" ]; then PY="$SRC/.venv/bin/python"; else PY=python3; fi; fi
if "$PY" -c "import matplotlib" 2>/dev/null; then
  "$PY" "$SRC/scripts/plot_reconstruct.py" "$tmp/a" --format svg > /dev/null || fail "plot_reconstruct.py"
  grep -qF "study (" "$tmp/a/reconstruct.svg" || fail "the figure lacks the readings' legend"
  "$PY" "$SRC/scripts/plot_reconstruct.py" "$tmp/nowhere" > /dev/null 2>&1
  [ $? -eq 2 ] || fail "plot_reconstruct.py on a missing folder is not exit 2"
fi
echo "OK"
