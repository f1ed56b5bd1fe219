#!/bin/bash
# The grid method's scaling targets (issue 17): 10^5 hexes in < 10 s and 10^6
# in < 60 s, under 2 GB, with `femesh mesh --method grid` on the vertebra-like
# ring (src/femesh/surface/sample_shapes), Release build.
# Usage: bench/grid_scaling.sh [BUILD_DIR] [WORK_DIR] [SIZE...]
#   SIZE: element sizes in mm (default 0.55, about 10^5 hexes, and 0.25, about
#   10^6). Prints one table row per size: hexes, invalid, min scaled Jacobian,
#   wall time, peak RSS, and the five slowest phases of `--json`'s `phases`
#   (the grid's own stages are "cells inside", "manifold cells", "grid hexes",
#   "project"; the rest are the stages shared with the block methods).
set -u
BUILD=${1:-build}
WORK=${2:-$(mktemp -d)}
shift $(($# < 2 ? $# : 2))
SIZES=("$@")
[ ${#SIZES[@]} -eq 0 ] && SIZES=(0.55 0.25)
PY=/usr/bin/python3
mkdir -p "$WORK/stl"
"$BUILD/bench/write_grid_shapes" "$WORK/stl" > /dev/null
printf "| element size | hexes | invalid | min SJ | wall | peak RSS | grid's own stages | slowest phases |\n"
printf "|---|---|---|---|---|---|---|---|\n"
for h in "${SIZES[@]}"; do
  json="$WORK/vertebra_$h.json"
  /usr/bin/time -v -o "$WORK/vertebra_$h.time" "$BUILD/femesh" mesh "$WORK/stl/vertebra_like.stl" \
    --method grid --element-size "$h" -o "$WORK/vertebra_$h.vtu" --json --quiet --allow-invalid \
    > "$json" 2> "$WORK/vertebra_$h.err"
  $PY - "$json" "$WORK/vertebra_$h.time" "$h" <<'PY'
import json, re, sys
j = json.load(open(sys.argv[1])); t = open(sys.argv[2]).read()
w = re.search(r"Elapsed \(wall clock\) time.*: (\S+)", t).group(1).split(":")
wall = sum(float(x) * 60**i for i, x in enumerate(reversed(w)))
rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", t).group(1)) / 1024
q = j["quality"]
phases = {k: v for k, v in j["phases"].items() if k != "total"}
own = sum(phases.get(k, 0) for k in ["thinnest part", "cells inside", "manifold cells", "grid hexes", "project"])
slow = ", ".join(f"{k} {v:.1f} s" for k, v in sorted(phases.items(), key=lambda kv: -kv[1])[:5])
print(f'| {sys.argv[3]} mm | {j["mesh"]["hexes"]} | {q["num_invalid"]} | '
      f'{q["metrics"]["scaled_jacobian"]["min"]:.3f} | {wall:.1f} s | {rss:.0f} MB | {own:.2f} s | {slow} |')
PY
done
