#!/usr/bin/env bash
# Throughput of `femesh batch` (docs/batch.md): N subjects (default 20, not
# the issue's 100: the machine is shared; the per-subject figures do not
# depend on N) of about 10^4 hexes each, made from the four lunates of
# ../shared/data/cohort under distinct ids, meshed
#   a) one after another by a shell loop of `femesh mesh` (the user's own loop),
#   b) `femesh batch --jobs 1` (each subject with every core's threads),
#   c) `femesh batch --jobs 2` (two subjects at once, cores / 2 threads each),
# each from an empty output folder; then d) a rerun of c) with everything up
# to date. Prints wall times, the speed-up c/b and the per-subject overhead
# (b - a) / N of the batch over the plain loop.
#   bench/batch_throughput.sh [FEMESH] [N] [ELEMENT_SIZE]
# BONES="surface:scale ..." meshes those surfaces in turn instead (paths
# relative to ../shared/data), e.g. the phalanx at about 10^4 hexes:
#   BONES=surfaces/phalanx_index_proximal.vtp:1000 bench/batch_throughput.sh build/femesh 100 0.55
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
femesh=${1:-$here/../build/femesh}
n=${2:-20}
h=${3:-0.75}
data=$here/../../shared/data
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
read -r -a bones <<< "${BONES:-cohort/ControlSample1_R_Lunate.vtk:1 cohort/ControlSample2_L_Lunate.vtk:1 cohort/InjurySample1_R_Lunate.vtk:1 cohort/InjurySample2_R_Lunate.vtk:1}"
manifest=$work/cohort.csv
echo "id,surface,scale,element_size" > "$manifest"
for i in $(seq 0 $((n - 1))); do
  b=${bones[$((i % ${#bones[@]}))]}
  echo "s$i,$data/${b%:*},${b##*:},$h" >> "$manifest"
done
now() { date +%s.%N; }
t0=$(now)
mkdir -p "$work/loop"
for i in $(seq 0 $((n - 1))); do
  b=${bones[$((i % ${#bones[@]}))]}
  "$femesh" mesh "$data/${b%:*}" --scale "${b##*:}" --element-size "$h" --quiet \
    -o "$work/loop/s$i.inp" -o "$work/loop/s$i.vtu" > /dev/null
done
t1=$(now)
"$femesh" batch "$manifest" -o "$work/j1" --jobs 1 --quiet > /dev/null
t2=$(now)
"$femesh" batch "$manifest" -o "$work/j2" --jobs 2 --quiet > /dev/null
t3=$(now)
"$femesh" batch "$manifest" -o "$work/j2" --jobs 2 --quiet > /dev/null
t4=$(now)
hexes=$(awk -F, 'NR > 1 {s += $3; n++} END {printf "%.0f", s / n}' "$work/j2/summary.csv")
ok=$(awk -F, 'NR > 1 && $2 == "ok"' "$work/j2/summary.csv" | wc -l)
python3 - "$n" "$hexes" "$ok" "$t0" "$t1" "$t2" "$t3" "$t4" <<'PY'
import sys
n, hexes, ok = int(sys.argv[1]), int(sys.argv[2]), int(sys.argv[3])
t0, t1, t2, t3, t4 = map(float, sys.argv[4:])
loop, j1, j2, rerun = t1 - t0, t2 - t1, t3 - t2, t4 - t3
print(f"{n} subjects, {hexes} hexes each on average, {ok} ok")
print(f"shell loop of femesh mesh : {loop:7.2f} s  ({loop / n:.2f} s a subject)")
print(f"femesh batch --jobs 1     : {j1:7.2f} s  ({j1 / n:.2f} s a subject)")
print(f"femesh batch --jobs 2     : {j2:7.2f} s  ({j2 / n:.2f} s a subject)")
print(f"rerun, all up to date     : {rerun:7.2f} s")
print(f"speed-up --jobs 2 over --jobs 1: {j1 / j2:.2f}")
print(f"per-subject overhead of batch over the loop: {(j1 - loop) / n * 1000:.0f} ms")
PY
