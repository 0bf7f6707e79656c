#!/usr/bin/env bash
# ibis validate: every shipped world/robot/experiment/controller file is accepted (exit 0);
# bad files are rejected with exit 2 and a "file:line: key: message" error.
set -u
IBIS=$1; SRC=$2
cd "$SRC"
fail=0
shipped=$(ls maps/*.yaml experiments/robots/*.yaml experiments/controllers/*.yaml experiments/paper/*.yaml 2>/dev/null)
for f in $shipped; do
  if ! out=$("$IBIS" validate "$f" 2>&1); then echo "FAIL: shipped file rejected: $f: $out"; fail=1; fi
done
for f in test/data/worlds/bad_*.yaml test/data/robots/bad_*.yaml; do
  [ -e "$f" ] || continue
  out=$("$IBIS" validate "$f" 2>&1); rc=$?
  if [ $rc -ne 2 ]; then echo "FAIL: $f: expected exit 2, got $rc: $out"; fail=1; continue; fi
  if ! echo "$out" | grep -Eq "^error: $f:[0-9]+: [A-Za-z_]"; then echo "FAIL: $f: message lacks file:line: key: $out"; fail=1; fi
done
# A file of unknown kind, a missing file, a YAML syntax error
tmp=$(mktemp -d)
printf 'foo: 1\n' > "$tmp/unknown.yaml"
printf 'obstacles: [1, 2\n' > "$tmp/syntax.yaml"
"$IBIS" validate "$tmp/unknown.yaml" >/dev/null 2>&1; [ $? -eq 2 ] || { echo "FAIL: unknown kind not rejected with 2"; fail=1; }
"$IBIS" validate "$tmp/syntax.yaml" 2>&1 | grep -q "syntax.yaml:.*YAML syntax error" || { echo "FAIL: syntax error message"; fail=1; }
"$IBIS" validate "$tmp/missing.yaml" >/dev/null 2>&1; [ $? -eq 2 ] || { echo "FAIL: missing file not exit 2"; fail=1; }
rm -rf "$tmp"
[ $fail -eq 0 ] && echo "validate: all checks passed"
exit $fail
