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
# The installed static libraries carry the build's instrumentation (scripts/sanitize.sh builds
# with -fsanitize=...): the downstream project is built with the same compiler and linker flags.
cache_value() { sed -n "s/^$1:[A-Z]*=//p" "$BUILD/CMakeCache.txt"; }
flags=(-DCMAKE_CXX_FLAGS="$(cache_value CMAKE_CXX_FLAGS)" -DCMAKE_EXE_LINKER_FLAGS="$(cache_value CMAKE_EXE_LINKER_FLAGS)")
cmake -S "$SRC/examples/downstream" -B "$tmp/build" "${gen[@]}" "${flags[@]}" -DCMAKE_PREFIX_PATH="$tmp/prefix" > "$tmp/configure.log" 2>&1 \
  || { echo "FAIL: configure the downstream project"; cat "$tmp/configure.log"; exit 1; }
cmake --build "$tmp/build" > "$tmp/build.log" 2>&1 || { echo "FAIL: build the downstream project"; tail -30 "$tmp/build.log"; exit 1; }
# Run it from elsewhere: it must find the installed experiment files by itself.
(cd / && "$tmp/build/cautious_ibis") || { echo "FAIL: the downstream example"; exit 1; }
"$tmp/prefix/bin/ibis" validate "$tmp/prefix/share/ibis/experiments/paper/paper.yaml" > /dev/null || { echo "FAIL: installed ibis"; exit 1; }
echo "install_downstream: all checks passed"
