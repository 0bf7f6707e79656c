#!/usr/bin/env bash
# ibis defaults: the shipped default controller file and docs/parameters.md are exactly what the
# field tables print; the printed robot is a valid robot file; bad use exits 2, a write error 1.
set -u
IBIS=$1; SRC=$2
cd "$SRC"
fail=0
tmp=$(mktemp -d)
"$IBIS" defaults controller > "$tmp/ctrl.yaml" || { echo "FAIL: defaults controller exit $?"; fail=1; }
if ! cmp -s "$tmp/ctrl.yaml" experiments/controllers/ibis_default.yaml; then
  echo "FAIL: experiments/controllers/ibis_default.yaml differs from 'ibis defaults controller' (regenerate it):"
  diff "$tmp/ctrl.yaml" experiments/controllers/ibis_default.yaml | head -20; fail=1
fi
"$IBIS" defaults --markdown > "$tmp/parameters.md" || { echo "FAIL: defaults --markdown exit $?"; fail=1; }
if ! cmp -s "$tmp/parameters.md" docs/parameters.md; then
  echo "FAIL: docs/parameters.md differs from 'ibis defaults --markdown' (regenerate it):"
  diff "$tmp/parameters.md" docs/parameters.md | head -20; fail=1
fi
# Every documented set has its section; a few rows checked by hand against the code's ranges.
for want in '## Controller' '## Robot' '## World' '## Faults' '## Sweep factors' \
            '| `speed.goal_slowdown_distance_m` | m | `3` | (0, 100] | [1, 8] |' \
            '| `mass_kg` | kg | required | (0, 100000] |' '### `jam`'; do
  grep -qF -- "$want" "$tmp/parameters.md" || { echo "FAIL: parameters.md lacks: $want"; fail=1; }
done
"$IBIS" defaults robot > "$tmp/robot.yaml" || { echo "FAIL: defaults robot exit $?"; fail=1; }
out=$("$IBIS" validate "$tmp/robot.yaml" 2>&1) || { echo "FAIL: printed robot rejected: $out"; fail=1; }
grep -q "^  mass_kg: 295  # mass of the robot; kg in (0, 100000\]" "$tmp/robot.yaml" || { echo "FAIL: robot file lacks the documented mass"; fail=1; }
[ "$(grep -c '{name: ' "$tmp/robot.yaml")" -eq 12 ] || { echo "FAIL: expected 7 rangefinders + 3 radars + 2 bumpers, one a line"; fail=1; }
# The controller file printed with a changed value reads back: the printed text is a controller file.
sed 's/^control_rate_hz: 20/control_rate_hz: 25/' "$tmp/ctrl.yaml" > "$tmp/ctrl25.yaml"
"$IBIS" validate "$tmp/ctrl25.yaml" > /dev/null 2>&1 || { echo "FAIL: edited default controller rejected"; fail=1; }
"$IBIS" defaults > /dev/null 2>&1; [ $? -eq 2 ] || { echo "FAIL: 'ibis defaults' without a kind should exit 2"; fail=1; }
"$IBIS" defaults world > /dev/null 2>&1; [ $? -eq 2 ] || { echo "FAIL: unknown kind should exit 2"; fail=1; }
if [ -w /dev/full ]; then
  "$IBIS" defaults controller > /dev/full 2>/dev/null; rc=$?
  [ $rc -eq 1 ] || { echo "FAIL: a write error should exit 1, got $rc"; fail=1; }
fi
rm -rf "$tmp"
[ $fail -eq 0 ] && echo "defaults: all checks passed"
exit $fail
