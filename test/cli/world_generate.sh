#!/usr/bin/env bash
# ibis world generate: every kind writes a world the loader accepts (ibis validate), the same
# (kind, seed, difficulty) gives the same bytes, bad arguments exit 2.
set -u
IBIS=$1; SRC=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
for k in field corridor gap_wall u_trap long_wall ditch overhang reversed_start thin_wall_goal; do
  "$IBIS" world generate $k --seed 4 --difficulty 0.8 --out "$tmp/$k.yaml" > /dev/null || { echo "FAIL: generate $k exit $?"; exit 1; }
  "$IBIS" validate "$tmp/$k.yaml" > /dev/null || { echo "FAIL: $k.yaml does not validate"; exit 1; }
  grep -q "^generated: {kind: $k, seed: 4, difficulty: 0.800" "$tmp/$k.yaml" || { echo "FAIL: $k.yaml lacks its recipe"; exit 1; }
done
"$IBIS" world generate field --seed 4 --difficulty 0.8 --out "$tmp/again.yaml" > /dev/null
cmp -s "$tmp/field.yaml" "$tmp/again.yaml" || { echo "FAIL: same recipe, other bytes"; exit 1; }
"$IBIS" world generate field --seed 5 --difficulty 0.8 --out "$tmp/other.yaml" > /dev/null
cmp -s "$tmp/field.yaml" "$tmp/other.yaml" && { echo "FAIL: another seed gave the same world"; exit 1; }
expect2() { "$@" > /dev/null 2>&1; rc=$?; [ $rc -eq 2 ] || { echo "FAIL: exit $rc (want 2): $*"; exit 1; }; }
expect2 "$IBIS" world generate volcano --seed 1 --out "$tmp/x.yaml"
expect2 "$IBIS" world generate field --seed 1 --difficulty 1.5 --out "$tmp/x.yaml"
expect2 "$IBIS" world generate field --seed 1 --difficulty nan --out "$tmp/x.yaml"
expect2 "$IBIS" world generate field --seed -1 --out "$tmp/x.yaml"
expect2 "$IBIS" world generate field --out "$tmp/x.yaml"
expect2 "$IBIS" world generate field --seed 1
[ -e "$tmp/x.yaml" ] && { echo "FAIL: a refused command wrote a file"; exit 1; }
echo "world generate: ok"
