#!/usr/bin/env bash
# Meshes the whole femur at about 1e4, 1e5 and 1e6 hexes and prints the time of
# each phase (femesh's --json) and the peak resident memory (/usr/bin/time -v).
# A benchmark, not a test: run it on a quiet machine, Release build.
#   bench/femur_scaling.sh [build/femesh] [runs]
set -euo pipefail
femesh=${1:-build/femesh}
runs=${2:-3}
surface=${FEMESH_FEMUR:-../shared/data/surfaces/femur_r.vtp}
[ -f "$surface" ] || { echo "femur surface not found: $surface" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# Block of the femur (mm), then the element size that gives N hexes.
extent=$("$femesh" info "$surface" --scale 1000 --json |
  /usr/bin/python3 -c 'import json,sys; b=json.load(sys.stdin)["bounds"]; print(*[x-y for x,y in zip(b["max"],b["min"])])')

printf '%-9s %-12s %-9s' target divisions hexes
phases="read surface,build closest-point index,project,smooth,interpolate interior,smooth interior,untangle,quality,write"
IFS=, read -ra names <<<"$phases"
for n in "${names[@]}"; do printf ' %-8.8s' "$n"; done
printf ' %-8s %-8s %-8s %-8s\n' total peakMB invalid minSJ

for target in 10000 100000 1000000; do
  h=$(/usr/bin/python3 -c "import sys; e=[float(x) for x in '$extent'.split()]; print((e[0]*e[1]*e[2]/$target)**(1/3))")
  rows=()
  for ((r = 0; r < runs; r++)); do
    /usr/bin/time -v -o "$out/time.txt" "$femesh" mesh "$surface" --scale 1000 --element-size "$h" \
      -o "$out/femur.inp" -o "$out/femur.vtu" --json --quiet >"$out/run.json" 2>"$out/err.txt" || true
    wall=$(grep "Elapsed (wall" "$out/time.txt" | awk '{print $NF}')
    rss=$(grep "Maximum resident" "$out/time.txt" | awk '{print $NF}')
    rows+=("$(/usr/bin/python3 - "$out/run.json" "$rss" "$phases" "$wall" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
rss_mb = int(sys.argv[2]) / 1024
ph = j["phases"]
names = sys.argv[3].split(",")
d = j["block"]["divisions"]
wall = sys.argv[4].split(":")
wall_s = sum(float(x) * 60 ** i for i, x in enumerate(reversed(wall)))
q = j["quality"]
print("{}x{}x{}".format(*d), j["mesh"]["hexes"], *["%.3f" % ph.get(n, 0.0) for n in names], "%.3f" % wall_s,
      "%.0f" % rss_mb, q["num_nonpositive_jacobian"], "%.3f" % q["metrics"]["scaled_jacobian"]["min"])
PY
)")
  done
  # Median of the runs, by wall time.
  median=$(printf '%s\n' "${rows[@]}" | sort -t' ' -k12 -g | sed -n "$(((runs + 1) / 2))p")
  read -ra f <<<"$median"
  printf '%-9s %-12s %-9s' "$target" "${f[0]}" "${f[1]}"
  for ((i = 2; i < ${#f[@]}; i++)); do printf ' %-8s' "${f[$i]}"; done
  printf '\n'
done
echo "(median of $runs runs by wall time; phase columns in seconds, total = whole command wall time)"
