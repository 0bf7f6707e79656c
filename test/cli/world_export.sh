#!/usr/bin/env bash
# ibis world export: the .bt opens in octomap-tools, the .3Dscene is written.
set -u
IBIS=$1; SRC=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$IBIS" world export "$SRC/maps/paper.yaml" --octomap "$tmp/paper.bt" --scene "$tmp/paper.3Dscene" || { echo "FAIL: export exit $?"; exit 1; }
[ -s "$tmp/paper.bt" ] || { echo "FAIL: no .bt"; exit 1; }
[ -s "$tmp/paper.3Dscene" ] || { echo "FAIL: no .3Dscene"; exit 1; }
# octomap-tools: convert_octree reads the binary tree and writes the full-probability format.
if command -v convert_octree >/dev/null; then
  convert_octree "$tmp/paper.bt" "$tmp/paper.ot" > "$tmp/conv.log" 2>&1 || { echo "FAIL: convert_octree rejected the .bt"; cat "$tmp/conv.log"; exit 1; }
  [ -s "$tmp/paper.ot" ] || { echo "FAIL: convert_octree wrote nothing"; exit 1; }
else
  echo "FAIL: octomap-tools (convert_octree) not installed"; exit 1
fi
"$IBIS" world export "$SRC/maps/paper.yaml" >/dev/null 2>&1; [ $? -eq 2 ] || { echo "FAIL: export without outputs must exit 2"; exit 1; }
echo "world export: ok"
