#!/usr/bin/env bash
# Command-line values and paths: bad input is exit 2 with a message naming it, a write failure is
# exit 1 "error: cannot write PATH: ...", never "internal error", never a hang, never a torn file.
set -u
IBIS=$1; SRC=$2
cd "$SRC"
fail=0
tmp=$(mktemp -d)
small="$tmp/small"
cleanup() { mountpoint -q "$small" 2>/dev/null && umount "$small"; rm -rf "$tmp"; }
trap cleanup EXIT

# expect RC PATTERN CMD...: exit code RC, PATTERN in the output, no "internal error", within 60 s.
expect() {
  local want=$1 pattern=$2 out rc; shift 2
  out=$(timeout 60 "$@" 2>&1); rc=$?
  if [ $rc -ne "$want" ]; then echo "FAIL: $*: expected exit $want, got $rc: $(echo "$out" | tail -n 3)"; fail=1; return; fi
  if ! echo "$out" | grep -q -- "$pattern"; then echo "FAIL: $*: expected '$pattern' in: $(echo "$out" | tail -n 3)"; fail=1; fi
  if echo "$out" | grep -q "internal error"; then echo "FAIL: $*: internal error: $out"; fail=1; fi
}
EXP=experiments/paper/sim1.yaml

# Integers: decimal digits only (CLI11 alone reads -1 as 2^64 - 1 and 0x10 as 16).
expect 2 "must be >= 0, got -1" "$IBIS" run "$EXP" --seed -1 --out "$tmp/o"
expect 2 "must be a decimal integer" "$IBIS" run "$EXP" --seed 0x10 --out "$tmp/o"
expect 2 "integer out of range" "$IBIS" run "$EXP" --seed 99999999999999999999 --out "$tmp/o"
expect 2 "must be >= 0, got -1" "$IBIS" plan maps/paper.yaml --seed -1
expect 2 "must be a decimal integer" "$IBIS" sweep test/data/sweeps/tiny.yaml --jobs 010 --out "$tmp/s"
expect 2 "expected an integer, got '1e3'" "$IBIS" compare experiments/paper/compare.yaml --iterations 1e3 --out "$tmp/c"
# Numbers: finite decimals only (a NaN passes CLI11's range checks).
expect 2 "must be a finite number, got 'nan'" "$IBIS" drive maps/paper.yaml --teleop experiments/paper/teleop_drive.csv --dt nan
expect 2 "must be a decimal number" "$IBIS" drive maps/paper.yaml --teleop experiments/paper/teleop_drive.csv --dt 0x1p-7
expect 2 "must be a finite number" "$IBIS" plan maps/paper.yaml --margin inf
expect 2 "must be a finite number" "$IBIS" world export maps/paper.yaml --octomap "$tmp/w.bt" --resolution -nan

# Inputs that are not regular files: refused at once (a FIFO would block a reader forever).
mkfifo "$tmp/fifo.yaml"
ln -s "$tmp/loop_b.yaml" "$tmp/loop_a.yaml"; ln -s "$tmp/loop_a.yaml" "$tmp/loop_b.yaml"
expect 2 "not a regular file" "$IBIS" run "$tmp/fifo.yaml"
expect 2 "not a regular file" "$IBIS" plan maps/paper.yaml --robot /dev/zero
expect 2 "too many levels of symbolic links" "$IBIS" sweep "$tmp/loop_a.yaml"
expect 2 "is a directory" "$IBIS" drive maps/paper.yaml --teleop "$tmp"
expect 2 "not a regular file" "$IBIS" validate "$tmp/fifo.yaml"
# ... and the same when an experiment names them.
absolute() { sed -E "s#^(world|robot|controller): (\.\./[^ ]*)#\1: $PWD/experiments/paper/\2#" "$EXP"; }
absolute | sed "s|^world: .*|world: $tmp/fifo.yaml|" > "$tmp/fifo_world.yaml"
expect 2 "fifo_world.yaml:[0-9]*: world: .*not a regular file" "$IBIS" validate "$tmp/fifo_world.yaml"
absolute | sed "s|^robot: .*|robot: $tmp/loop_a.yaml|" > "$tmp/loop_robot.yaml"
expect 2 "loop_robot.yaml:[0-9]*: robot: .*symbolic links" "$IBIS" run "$tmp/loop_robot.yaml" --out "$tmp/o"

# Outputs that cannot be written: exit 1 naming the path, before any work is done.
touch "$tmp/file"
expect 1 "error: cannot write $tmp/file" "$IBIS" run "$EXP" --out "$tmp/file/sub"
expect 1 "error: cannot write .*symbolic links" "$IBIS" run "$EXP" --out "$tmp/loop_a.yaml/x"
expect 1 "error: cannot write $tmp/file" "$IBIS" sweep test/data/sweeps/tiny.yaml --out "$tmp/file/s" --no-progress
expect 1 "error: cannot write $tmp/file" "$IBIS" plan maps/paper.yaml --out "$tmp/file/p" --iterations 100 --planner rrtstar
expect 1 "error: cannot write $tmp/file" "$IBIS" world export maps/paper.yaml --octomap "$tmp/file/w.bt"
expect 1 "error: cannot write $tmp/file" "$IBIS" calibrate "$EXP" --out "$tmp/file/c.yaml" --seeds 1 --starts 1 --max-iterations 0

# A full disk (a 32 KiB tmpfs, where this machine lets root mount one): exit 1, and neither the
# target nor a temporary is left behind.
mkdir -p "$small"
if mount -t tmpfs -o size=32k tmpfs "$small" 2>/dev/null; then
  expect 1 "error: cannot write $small/w.bt" "$IBIS" world export test/data/worlds/field1000.yaml --octomap "$small/w.bt" --resolution 0.05
  expect 1 "error: cannot write $small/w.3Dscene" "$IBIS" world export test/data/worlds/field1000.yaml --scene "$small/w.3Dscene"
  expect 1 "error: cannot write $small/r.rawlog" "$IBIS" run "$EXP" --out "$tmp/run_full" --rawlog "$small/r.rawlog"
  left=$(ls -A "$small")
  [ -z "$left" ] || { echo "FAIL: files left on the full disk: $left"; fail=1; }
  umount "$small"
else
  echo "note: cannot mount a tmpfs here; full-disk checks skipped"
fi

# The outputs that were written are complete (their temporaries renamed, none left over).
"$IBIS" world export maps/paper.yaml --octomap "$tmp/ok/w.bt" --scene "$tmp/ok/w.3Dscene" > /dev/null
[ -s "$tmp/ok/w.bt" ] && [ -s "$tmp/ok/w.3Dscene" ] || { echo "FAIL: world export wrote nothing"; fail=1; }
if ls -A "$tmp/ok" | grep -q 'tmp-'; then echo "FAIL: a temporary was left: $(ls -A "$tmp/ok")"; fail=1; fi

[ $fail -eq 0 ] && echo "args: all checks passed"
exit $fail
