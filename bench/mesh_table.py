#!/usr/bin/python3
"""The table of docs/benchmarks.md: every shared surface, default and O-grid.

  /usr/bin/python3 bench/mesh_table.py [--femesh build/femesh] [--data DIR]
      [--configs default,ogrid,axis_aligned,ogrid_axis_aligned] [--surfaces name,...] [-- EXTRA femesh mesh args]

Runs `femesh mesh SURFACE --scale S [options] -o OUT.vtu --json` and reads,
from the JSON: hexes, hexes not proven valid before and after optimization,
the minimum scaled Jacobian before and after, the final invalid count and mean
scaled Jacobian, the total time; from the .vtu (VTK's Python module): the
largest distance of an `on_surface` node to the input surface (closest point,
vtkCellLocator; femesh's own "fit" figures when its JSON has them: VTK's
triangulation of the lunate's polygons differs from femesh's), relative to the
surface's bounding-box diagonal, and the
summed Verdict hex volume over the surface's enclosed volume (`femesh info`).
Prints a Markdown table, one row per run, and writes the rows as JSON lines to
stderr's last line for scripts.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

import vtk
from vtk.util.numpy_support import vtk_to_numpy

SURFACES = [  # name, file, scale
    ("phalanx", "phalanx_index_proximal.vtp", 1000),
    ("phalanx_lowres_open", "phalanx_index_proximal_lowres_open.vtp", 1000),
    ("lunate", "lunate.vtp", 1000),
    ("femur_r", "femur_r.vtp", 1000),
    ("ct_femur_right", "ct_femur_right.stl", 1),
    ("iafemesh_surface2", "iafemesh_surface2.vtk", 1),
]
CONFIGS = {
    "default": [],
    "ogrid": ["--ogrid"],
    "axis_aligned": ["--axis-aligned"],
    "ogrid_axis_aligned": ["--ogrid", "--axis-aligned"],
    "oriented": ["--oriented"],
    "ogrid_oriented": ["--ogrid", "--oriented"],
    "harmonic": ["--interior", "harmonic"],
    "ogrid_harmonic": ["--ogrid", "--interior", "harmonic"],
}


def read_surface(path, scale):
    ext = os.path.splitext(path)[1].lower()
    if ext == ".stl":
        r = vtk.vtkSTLReader()
    elif ext == ".vtp":
        r = vtk.vtkXMLPolyDataReader()
    else:
        r = vtk.vtkPolyDataReader()
    r.SetFileName(path)
    r.Update()
    t = vtk.vtkTransform()
    t.Scale(scale, scale, scale)
    f = vtk.vtkTransformPolyDataFilter()
    f.SetInputConnection(r.GetOutputPort())
    f.SetTransform(t)
    tri = vtk.vtkTriangleFilter()
    tri.SetInputConnection(f.GetOutputPort())
    tri.Update()
    return tri.GetOutput()


def fit_figures(vtu, surface):
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(vtu)
    r.Update()
    g = r.GetOutput()
    on = vtk_to_numpy(g.GetPointData().GetArray("on_surface"))
    loc = vtk.vtkCellLocator()
    loc.SetDataSet(surface)
    loc.BuildLocator()
    worst = 0.0
    cp = [0.0, 0.0, 0.0]
    cell = vtk.reference(0)
    sub = vtk.reference(0)
    d2 = vtk.reference(0.0)
    for n in range(g.GetNumberOfPoints()):
        if on[n]:
            loc.FindClosestPoint(g.GetPoint(n), cp, cell, sub, d2)
            worst = max(worst, float(d2))
    b = surface.GetBounds()
    diag = math.sqrt(sum((b[2 * i + 1] - b[2 * i]) ** 2 for i in range(3)))
    volume = float(vtk_to_numpy(g.GetCellData().GetArray("volume")).sum())
    return math.sqrt(worst) / diag, volume


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--femesh", default="build/femesh")
    ap.add_argument("--data", default="../shared/data/surfaces")
    ap.add_argument("--configs", default="default,ogrid,axis_aligned,ogrid_axis_aligned")
    ap.add_argument("--surfaces", default="")
    ap.add_argument("extra", nargs="*")
    a = ap.parse_args()
    wanted = set(a.surfaces.split(",")) if a.surfaces else None
    print("| surface | options | block | hexes | invalid before → after | min SJ before → after | "
          "mean SJ before → after | max distance / diagonal | volume | time (s) |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for name, file, scale in SURFACES:
            if wanted and name not in wanted:
                continue
            path = os.path.join(a.data, file)
            if not os.path.exists(path):
                print(f"skip {path}: absent", file=sys.stderr)
                continue
            info = json.loads(subprocess.run(
                [a.femesh, "info", path, "--scale", str(scale), "--json"],
                check=True, capture_output=True, text=True).stdout)
            surface = read_surface(path, scale)
            for config in a.configs.split(","):
                opts = CONFIGS[config] + a.extra
                vtu = os.path.join(tmp, f"{name}_{config}.vtu")
                p = subprocess.run([a.femesh, "mesh", path, "--scale", str(scale), *opts, "-o",
                                    vtu, "--json", "--quiet"], capture_output=True, text=True)
                if p.returncode != 0:
                    print(f"| {name} | {' '.join(opts) or 'default'} | failed: "
                          f"{p.stderr.strip()} |")
                    continue
                j = json.loads(p.stdout)
                o = j["optimize"]
                ff = o["features_fixed"] if o["ran"] else None
                last = (o["vertices_released"] or o["features_released"] or ff) if ff else None
                q = j["quality"]
                sj = q["metrics"]["scaled_jacobian"]
                if "fit" in j:  # femesh's own closest points on the surface as it read it
                    dist = j["fit"]["relative_surface_distance"]
                    vol_ratio = j["fit"]["volume"] / info["enclosed_volume"]
                else:
                    dist, volume = fit_figures(vtu, surface)
                    vol_ratio = volume / info["enclosed_volume"]
                row = {
                    "surface": name, "options": " ".join(opts) or "default",
                    "block": j["block"].get("alignment", "?"),
                    "hexes": j["mesh"]["hexes"],
                    "invalid_before": o["invalid_before"] if ff else None,
                    "invalid_after": q["num_invalid"],
                    "min_sj_before": ff["min_scaled_jacobian_before"] if ff else None,
                    "min_sj_after": sj["min"],
                    "mean_sj_before": ff["mean_scaled_jacobian_before"] if ff else None,
                    "mean_sj_after": sj["mean"],
                    "distance": dist, "volume": vol_ratio, "seconds": j["phases"]["total"],
                }
                rows.append(row)

                def f(x, fmt):
                    return "–" if x is None else format(x, fmt)
                print(f"| {name} | {row['options']} | {row['block']} | {row['hexes']} | "
                      f"{f(row['invalid_before'], 'd')} → {row['invalid_after']} | "
                      f"{f(row['min_sj_before'], '.3f')} → {row['min_sj_after']:.3f} | "
                      f"{f(row['mean_sj_before'], '.3f')} → {row['mean_sj_after']:.3f} | "
                      f"{dist:.1e} | {vol_ratio:.3f} | {row['seconds']:.1f} |", flush=True)
    print(json.dumps(rows), file=sys.stderr)


if __name__ == "__main__":
    main()
