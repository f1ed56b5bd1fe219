#!/usr/bin/env bash
# Issue 18's femur target: `femesh mesh femur_r.vtp --divisions N` writing
# .inp and .vtu (defaults otherwise) against blockMesh writing a plain N^3
# box (bench/of/blockMeshDict.box), pairs alternating, with farm-bench
# (medians, ratios). Usage: bench/femur_vs_blockmesh_box.sh [FEMESH] [N] [RUNS]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
femesh="$(realpath "${1:-$here/../build/femesh}")"
n="${2:-100}"
runs="${3:-3}"
femur="$(realpath "$here/../../shared/data/surfaces/femur_r.vtp")"
export WM_PROJECT_DIR="${WM_PROJECT_DIR:-/usr/share/openfoam}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/box/system"
cp "$here/../../shared/peers/of/template/system/"* "$work/box/system/"
sed "s/@N@/$n/g" "$here/of/blockMeshDict.box" > "$work/box/system/blockMeshDict"
cd "$work"
farm-bench -n "$runs" --vs "sh -c 'cd $work/box && exec blockMesh > /dev/null'" -- \
  "$femesh" mesh "$femur" --divisions "$n" -o "$work/f.inp" -o "$work/f.vtu" --quiet
"$femesh" quality "$work/f.vtu" | head -3
