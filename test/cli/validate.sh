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
for f in test/data/worlds/bad_*.yaml test/data/robots/bad_*.yaml test/data/yaml/bad_*.yaml test/data/experiments/bad_*.yaml; do
  [ -e "$f" ] || continue
  out=$("$IBIS" validate "$f" 2>&1); rc=$?
  if [ $rc -ne 2 ]; then echo "FAIL: $f: expected exit 2, got $rc: $out"; fail=1; continue; fi
  if ! echo "$out" | grep -Eq "^error: $f:[0-9]+: [A-Za-z_]"; then echo "FAIL: $f: message lacks file:line: key: $out"; fail=1; fi
  # A fixture whose first line says "(line N)" or "; line N)" must be reported at line N.
  want=$(head -n1 "$f" | grep -Eo 'line [0-9]+\)' | grep -Eo '[0-9]+')
  if [ -n "$want" ] && ! echo "$out" | grep -q "^error: $f:$want: "; then echo "FAIL: $f: expected line $want: $out"; fail=1; fi
done
# A file of unknown kind, a missing file, a YAML syntax error
tmp=$(mktemp -d)
printf 'foo: 1\n' > "$tmp/unknown.yaml"
printf 'obstacles: [1, 2\n' > "$tmp/syntax.yaml"
"$IBIS" validate "$tmp/unknown.yaml" >/dev/null 2>&1; [ $? -eq 2 ] || { echo "FAIL: unknown kind not rejected with 2"; fail=1; }
"$IBIS" validate "$tmp/syntax.yaml" 2>&1 | grep -q "syntax.yaml:.*YAML syntax error" || { echo "FAIL: syntax error message"; fail=1; }
"$IBIS" validate "$tmp/missing.yaml" >/dev/null 2>&1; [ $? -eq 2 ] || { echo "FAIL: missing file not exit 2"; fail=1; }
# Binary input and what is not a regular file: exit 2 at once, naming the file, one printable line.
expect2() {  # expect2 FILE PATTERN: exit 2 and an error line "error: FILE...PATTERN"
  local out rc
  out=$(timeout 60 "$IBIS" validate "$1" 2>&1); rc=$?
  if [ $rc -ne 2 ]; then echo "FAIL: $1: expected exit 2, got $rc: $(printf '%s' "$out" | head -c 300)"; fail=1; return; fi
  if ! printf '%s\n' "$out" | grep -q "$1.*$2"; then echo "FAIL: $1: expected '$2' in: $(printf '%s' "$out" | head -c 300)"; fail=1; fi
  if [ "$(printf '%s\n' "$out" | wc -l)" -ne 1 ] || [ "$(printf '%s' "$out" | wc -c)" -gt 1200 ] ||
     printf '%s' "$out" | LC_ALL=C grep -q '[^[:print:]]'; then
    echo "FAIL: $1: the message is not one short printable line"; fail=1
  fi
}
printf 'name: x\nbounds: {x_min_m: 0\0\0\0}\n' > "$tmp/nul.yaml"; expect2 "$tmp/nul.yaml" ":2: not a text file: NUL byte"
printf 'name: caf\xe9\n' > "$tmp/latin1.yaml"; expect2 "$tmp/latin1.yaml" ":1: not a text file: invalid UTF-8 byte 0xe9"
head -c 4096 /dev/urandom > "$tmp/random.yaml"; printf '\0' >> "$tmp/random.yaml"; expect2 "$tmp/random.yaml" "not a text file"
printf 't_s,left_mps,right_mps\n0,0.1,\x01\n' > "$tmp/ctl.csv"; expect2 "$tmp/ctl.csv" ":2: not a text file: control character 0x01"
printf 't_s,left_mps,right_mps\n0,0x1p-3,0\n' > "$tmp/hex.csv"; expect2 "$tmp/hex.csv" ":2: left_mps: must be a decimal number"
{ printf 'name: x\nbounds: '; head -c 2000000 /dev/zero | tr '\0' 'x'; printf '\n'; } > "$tmp/long.yaml"; expect2 "$tmp/long.yaml" ":2: bounds: expected a map"
mkfifo "$tmp/fifo.yaml"; expect2 "$tmp/fifo.yaml" "not a regular file"
ln -s "$tmp/loop_b.yaml" "$tmp/loop_a.yaml"; ln -s "$tmp/loop_a.yaml" "$tmp/loop_b.yaml"
out=$("$IBIS" validate "$tmp/loop_a.yaml" 2>&1); rc=$?
[ $rc -eq 2 ] && ! echo "$out" | grep -q "internal error" || { echo "FAIL: symlink loop: rc $rc: $out"; fail=1; }
out=$("$IBIS" validate "$tmp" 2>&1); rc=$?
[ $rc -eq 2 ] && ! echo "$out" | grep -q "internal error" || { echo "FAIL: directory: rc $rc: $out"; fail=1; }
expect2 /dev/null "not a regular file"
rm -rf "$tmp"
[ $fail -eq 0 ] && echo "validate: all checks passed"
exit $fail
