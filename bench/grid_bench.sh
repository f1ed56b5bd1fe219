#!/bin/bash
# The grid method (`femesh mesh --method grid`) at its default element size on
# every shared surface and generated shape, and snappyHexMesh on the same
# surfaces at the same cell size in the same run (../shared/peers/README.md).
# Release build figures; one run each (run it several times for medians).
# Usage: bench/grid_bench.sh [BUILD_DIR] [WORK_DIR]
#   prints one table row per surface: femesh hexes, invalid, min scaled
#   Jacobian, volume ratio, Euler kept, worst distance (% of the diagonal),
#   wall time, peak RSS; then snappyHexMesh's cells, hex share, volume ratio,
#   wall time, peak RSS. A last row times a grid of about 10^5 hexes.
set -u
BUILD=${1:-build}
WORK=${2:-$(mktemp -d)}
FEMESH=$BUILD/femesh
DATA=../shared/data/surfaces
PEERS=../shared/peers/snappy
export WM_PROJECT_DIR=/usr/share/openfoam
mkdir -p "$WORK/stl"
"$BUILD/bench/write_grid_shapes" "$WORK/stl" > /dev/null
# The shared surfaces in mm, as STL, for both meshers (OpenSim's are in metres).
python3 - "$DATA" "$WORK/stl" <<'PY'
import sys, os, vtk
data, out = sys.argv[1], sys.argv[2]
for name, scale in [("phalanx_index_proximal.vtp", 1000), ("lunate.vtp", 1000), ("femur_r.vtp", 1000),
                    ("ct_femur_right.stl", 1), ("iafemesh_surface2.vtk", 1)]:
    path = os.path.join(data, name)
    if not os.path.exists(path):
        continue
    ext = name.rsplit(".", 1)[1]
    r = {"vtp": vtk.vtkXMLPolyDataReader, "stl": vtk.vtkSTLReader, "vtk": vtk.vtkUnstructuredGridReader}[ext]()
    r.SetFileName(path); r.Update()
    src = r.GetOutputPort()
    if ext == "vtk":
        g = vtk.vtkGeometryFilter(); g.SetInputConnection(src); g.Update(); src = g.GetOutputPort()
    t = vtk.vtkTransform(); t.Scale(scale, scale, scale)
    f = vtk.vtkTransformPolyDataFilter(); f.SetTransform(t); f.SetInputConnection(src)
    tri = vtk.vtkTriangleFilter(); tri.SetInputConnection(f.GetOutputPort())
    w = vtk.vtkSTLWriter(); w.SetFileName(os.path.join(out, name.rsplit(".", 1)[0] + ".stl"))
    w.SetInputConnection(tri.GetOutputPort()); w.SetFileTypeToBinary(); w.Write()
PY
printf "| surface | hexes | h | invalid | min SJ | volume | Euler kept | worst distance | wall | RSS | snappy cells | hex share | snappy volume | snappy wall | snappy RSS |\n"
printf "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n"
row() {  # surface.stl [extra femesh args]
  local stl=$1; shift
  local name; name=$(basename "$stl" .stl)
  local json="$WORK/$name.json"
  /usr/bin/time -v -o "$WORK/$name.time" "$FEMESH" mesh "$stl" --method grid -o "$WORK/$name.vtu" \
    --json --quiet --allow-invalid "$@" > "$json" 2> "$WORK/$name.err"
  python3 - "$json" "$WORK/$name.time" <<'PY'
import json, re, sys
j = json.load(open(sys.argv[1])); t = open(sys.argv[2]).read()
wall = re.search(r"Elapsed \(wall clock\) time.*: (\S+)", t).group(1)
rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", t).group(1)) / 1024
q = j["quality"]
sj = q["metrics"]["scaled_jacobian"]["min"]
print(f'{j["mesh"]["hexes"]}\t{j["grid"]["element_size"]:.3g}\t{q["num_invalid"]}\t{sj:.3f}\t{j["fit"]["volume_ratio"]:.4f}\t{j["topology"]["kept"]}\t{100*j["fidelity"]["worst_relative"]:.2f} %\t{wall}\t{rss:.0f} MB')
PY
}
snappy() {  # surface.stl h
  local stl=$1 h=$2 name; name=$(basename "$stl" .stl)
  local case="$WORK/snappy_$name"
  local loc; loc=$(python3 "$PEERS/findloc.py" "$stl" 2>/dev/null | tail -1)
  python3 "$PEERS/mkcase.py" "$case" "$stl" 0 $loc "$h" > /dev/null 2>&1 || { echo "-\t-\t-\t-\t-"; return; }
  bash "$PEERS/runcase.sh" "$case" > "$case/run.log" 2>&1
  python3 - "$case" "$stl" <<'PY'
import re, sys, os, vtk
case, stl = sys.argv[1], sys.argv[2]
log = open(os.path.join(case, "log.checkMesh")).read()
cells = int(re.search(r"cells:\s+(\d+)", log).group(1))
hexes = int(re.search(r"hexahedra:\s+(\d+)", log).group(1))
vol = float(re.search(r"Total volume = (\S+)\.?", log).group(1).rstrip("."))
r = vtk.vtkSTLReader(); r.SetFileName(stl); r.Update()
m = vtk.vtkMassProperties(); m.SetInputData(r.GetOutput()); m.Update()
t = open(os.path.join(case, "time.snappy")).read()
wall = re.search(r"Elapsed \(wall clock\) time.*: (\S+)", t).group(1)
rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", t).group(1)) / 1024
print(f"{cells}\t{100*hexes/cells:.1f} %\t{vol/m.GetVolume():.4f}\t{wall}\t{rss:.0f} MB")
PY
}
for stl in "$WORK"/stl/*.stl; do
  name=$(basename "$stl" .stl)
  f=$(row "$stl")
  h=$(echo "$f" | cut -f2)
  s=$(snappy "$stl" "$h")
  printf "| %s | %s | %s |\n" "$name" "$(echo "$f" | sed 's/\t/ | /g')" "$(echo "$s" | sed 's/\t/ | /g')"
done
# About 10^5 hexes: the vertebra-like ring at 0.9 mm.
f=$(row "$WORK/stl/vertebra_like.stl" --element-size 0.9)
printf "| vertebra_like, 0.9 mm | %s | |\n" "$(echo "$f" | sed 's/\t/ | /g')"
