#!/usr/bin/env bash
# The installed package works for a project of its own: `cmake --install` into a temporary
# prefix, then examples/downstream (find_package(ibis), ibis::ibis) is configured, built and run
# against it. The example registers its own speed sub-behaviour and drives the paper world with
# it; it exits 0 only when both runs reach the goal and its speed cap holds.
set -u
IBIS=$1; SRC=$2
BUILD=$(dirname "$(dirname "$IBIS")")
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cmake --install "$BUILD" --prefix "$tmp/prefix" > "$tmp/install.log" 2>&1 || { echo "FAIL: cmake --install"; cat "$tmp/install.log"; exit 1; }
for f in lib/cmake/ibis/ibisConfig.cmake include/ibis/control/sub_behaviour.h include/ibis/experiment/runner.h \
         bin/ibis share/ibis/experiments/paper/sim1.yaml share/ibis/maps/paper.yaml; do
  [ -e "$tmp/prefix/$f" ] || { echo "FAIL: not installed: $f"; exit 1; }
done
gen=(); command -v ninja > /dev/null && gen=(-G Ninja)
cmake -S "$SRC/examples/downstream" -B "$tmp/build" "${gen[@]}" -DCMAKE_PREFIX_PATH="$tmp/prefix" > "$tmp/configure.log" 2>&1 \
  || { echo "FAIL: configure the downstream project"; cat "$tmp/configure.log"; exit 1; }
cmake --build "$tmp/build" > "$tmp/build.log" 2>&1 || { echo "FAIL: build the downstream project"; tail -30 "$tmp/build.log"; exit 1; }
# Run it from elsewhere: it must find the installed experiment files by itself.
(cd / && "$tmp/build/cautious_ibis") || { echo "FAIL: the downstream example"; exit 1; }
"$tmp/prefix/bin/ibis" validate "$tmp/prefix/share/ibis/experiments/paper/paper.yaml" > /dev/null || { echo "FAIL: installed ibis"; exit 1; }
echo "install_downstream: all checks passed"
