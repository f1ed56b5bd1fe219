#!/bin/bash
# The grid method (`femesh mesh --method grid`) at its default element size on
# every shared surface and generated shape, and snappyHexMesh on the same
# surfaces at the same cell size in the same run (../shared/peers/README.md).
# Release build figures; one run each (run it several times for medians).
# Usage: [ONLY="torus lunate"] bench/grid_bench.sh [BUILD_DIR] [WORK_DIR]
#   ONLY: the surfaces (file names without .stl) to run; all by default.
#   prints one table row per surface: femesh hexes, element size, invalid,
#   min scaled Jacobian, volume over the surface's, Euler characteristic
#   (surface -> mesh boundary), worst distance (% of the diagonal), wall time,
#   peak RSS; then snappyHexMesh (level 0, background cubes of the same size):
#   cells, hex share, hexes with scaled Jacobian <= 0 (VTK's, on foamToVTK's
#   cells), volume over the surface's, its boundary's Euler characteristic,
#   wall time (blockMesh + surfaceFeatureExtract + snappyHexMesh), peak RSS.
#   The 10^5 and 10^6 hex timings are bench/grid_scaling.sh.
set -u
BUILD=${1:-build}
WORK=${2:-$(mktemp -d)}
FEMESH=$BUILD/femesh
DATA=../shared/data/surfaces
PEERS=../shared/peers/snappy
export WM_PROJECT_DIR=/usr/share/openfoam
# Debian's python3 (python3-vtk9): VTK for the conversions and snappy's figures.
PY=/usr/bin/python3
mkdir -p "$WORK/stl"
# The generated shapes, and the shared surfaces in mm (OpenSim's are in
# metres), as femesh reads and cleans them, as STL for both meshers.
shared=()
for f in phalanx_index_proximal.vtp:1000 lunate.vtp:1000 femur_r.vtp:1000 ct_femur_right.stl:1 \
         iafemesh_surface2.vtk:1; do
  [ -f "$DATA/${f%%:*}" ] && shared+=("$DATA/${f%%:*}" "${f##*:}")
done
"$BUILD/bench/write_grid_shapes" "$WORK/stl" "${shared[@]}" > /dev/null || exit 1
printf "| surface | hexes | h (mm) | invalid | min SJ | volume | Euler χ | worst distance | wall | RSS | snappy cells | hex share | snappy SJ ≤ 0 | snappy volume | snappy χ | snappy wall | snappy RSS |\n"
printf "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n"
row() {  # surface.stl [extra femesh args]
  local stl=$1; shift
  local name; name=$(basename "$stl" .stl)
  local json="$WORK/$name.json"
  /usr/bin/time -v -o "$WORK/$name.time" "$FEMESH" mesh "$stl" --method grid -o "$WORK/$name.vtu" \
    --json --quiet --allow-invalid "$@" > "$json" 2> "$WORK/$name.err"
  $PY - "$json" "$WORK/$name.time" <<'PY'
import json, re, sys
try:
    j = json.load(open(sys.argv[1]))
except Exception:
    print("failed\t-\t-\t-\t-\t-\t-\t-\t-"); sys.exit()
t = open(sys.argv[2]).read()
wall = re.search(r"Elapsed \(wall clock\) time.*: (\S+)", t).group(1).split(":")
wall = sum(float(x) * 60**i for i, x in enumerate(reversed(wall)))
rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", t).group(1)) / 1024
q = j["quality"]; topo = j["topology"]
sj = q["metrics"]["scaled_jacobian"]["min"]
chi = f'{topo["surface_euler_characteristic"]} → {topo["boundary_euler_characteristic"]}'
print(f'{j["mesh"]["hexes"]}\t{j["grid"]["element_size"]:.3g}\t{q["num_invalid"]}\t{sj:.3f}\t{j["fit"]["volume_ratio"]:.4f}\t{chi}\t{100*j["fidelity"]["worst_relative"]:.2f} %\t{wall:.1f} s\t{rss:.0f} MB')
PY
}
snappy() {  # surface.stl h
  local stl=$1 h=$2 name; name=$(basename "$stl" .stl)
  local case="$WORK/snappy_$name"
  local loc; loc=$($PY "$PEERS/findloc.py" "$stl" 2>/dev/null | tail -1 | awk '{print $2, $3, $4}')
  # mkcase.py refuses a location on a grid plane: nudge it by a few tenths of
  # a cell (the point is deep inside) until it is off every plane.
  local made=0 k
  for k in 0 1 2 3; do
    local at; at=$(echo "$loc" | awk -v h="$h" -v k="$k" '{d = 0.13 * h * k; print $1 + d, $2 + d, $3 + d}')
    if $PY "$PEERS/mkcase.py" "$case" "$stl" 0 $at "$h" > /dev/null 2>&1; then made=1; break; fi
  done
  [ $made = 1 ] || { printf -- "-\t-\t-\t-\t-\t-\t-\n"; return; }
  bash "$PEERS/runcase.sh" "$case" > "$case/run.log" 2>&1
  (cd "$case" && foamToVTK -constant -noFunctionObjects > log.foamToVTK 2>&1)
  $PY - "$case" "$stl" 2>/dev/null <<'PY'
import glob, re, sys, os, vtk
case, stl = sys.argv[1], sys.argv[2]
log = open(os.path.join(case, "log.checkMesh")).read()
cells = int(re.search(r"cells:\s+(\d+)", log).group(1))
hexes = int(re.search(r"hexahedra:\s+(\d+)", log).group(1))
vol = float(re.search(r"Total volume = (\S+)", log).group(1).rstrip("."))
r = vtk.vtkSTLReader(); r.SetFileName(stl); r.Update()
m = vtk.vtkMassProperties(); m.SetInputData(r.GetOutput()); m.Update()
# The hexes' scaled Jacobian and the boundary's Euler characteristic, from foamToVTK's output.
d = sorted(p for p in glob.glob(os.path.join(case, "VTK", "*")) if os.path.isdir(p))[-1]
u = vtk.vtkXMLUnstructuredGridReader(); u.SetFileName(os.path.join(d, "internal.vtu")); u.Update()
g = u.GetOutput()
bad = sum(1 for c in range(g.GetNumberOfCells())
          if g.GetCellType(c) == 12 and vtk.vtkMeshQuality.HexScaledJacobian(g.GetCell(c)) <= 0)
b = vtk.vtkXMLPolyDataReader(); b.SetFileName(os.path.join(d, "boundary", "bone.vtp"))
cl = vtk.vtkCleanPolyData(); cl.SetInputConnection(b.GetOutputPort()); cl.Update(); s = cl.GetOutput()
e = vtk.vtkExtractEdges(); e.SetInputData(s); e.Update()
chi = s.GetNumberOfPoints() - e.GetOutput().GetNumberOfLines() + s.GetNumberOfPolys()
wall, rss = 0.0, 0
for f in ["time.blockMesh", "time.sfe", "time.snappy"]:
    t = open(os.path.join(case, f)).read()
    w = re.search(r"Elapsed \(wall clock\) time.*: (\S+)", t).group(1).split(":")
    wall += sum(float(x) * 60**i for i, x in enumerate(reversed(w)))
    rss = max(rss, int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", t).group(1)))
print(f"{cells}\t{100*hexes/cells:.1f} %\t{bad}\t{vol/m.GetVolume():.4f}\t{chi}\t{wall:.1f} s\t{rss/1024:.0f} MB")
PY
}
for stl in "$WORK"/stl/*.stl; do
  name=$(basename "$stl" .stl)
  [ -n "${ONLY:-}" ] && [[ " $ONLY " != *" $name "* ]] && continue
  f=$(row "$stl")
  h=$(echo "$f" | cut -f2)
  s=$(snappy "$stl" "$h")
  printf "| %s | %s | %s |\n" "$name" "$(echo "$f" | sed 's/\t/ | /g')" "$(echo "$s" | sed 's/\t/ | /g')"
done
