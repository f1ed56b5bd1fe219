#!/usr/bin/python3
"""`femesh quality` of 10^6 hexes against VTK reading the same file and computing one metric.

  /usr/bin/python3 bench/quality_vs_vtk.py [--femesh build/femesh] [--n 100] [--runs 5]

Writes a 100 x 100 x 100 grid of hexes (1 030 301 nodes, each moved by up to
20 % of a cell, the boundary fixed) as a .vtu (VTK's XML writer, raw binary,
no compression) to a temporary folder, then times, alternating, RUNS times
each (after one warm-up of each):
  A: femesh quality GRID.vtu --json   (every metric, validity, topology)
  B: VTK: vtkXMLUnstructuredGridReader + vtkMeshQuality (hex scaled Jacobian)
     in one Python process (the interpreter's start and `import vtk` included)
and prints the medians and the median of the pairwise ratios A/B.
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tests",
                                "support"))
from fe_testing import lattice_hex_grid, write_vtu_grid  # noqa: E402

PEER = r"""
import sys, vtk
r = vtk.vtkXMLUnstructuredGridReader(); r.SetFileName(sys.argv[1]); r.Update()
q = vtk.vtkMeshQuality(); q.SetInputConnection(r.GetOutputPort())
q.SetHexQualityMeasureToScaledJacobian(); q.Update()
a = q.GetOutput().GetCellData().GetArray("Quality")
print(a.GetNumberOfTuples(), a.GetRange()[0])
"""


def write_grid(path, n):
    rng = np.random.default_rng(1)
    pts, hexes = lattice_hex_grid(n)
    inner = np.all((pts > 0) & (pts < n), axis=1)
    pts[inner] += rng.uniform(-0.2, 0.2, size=(inner.sum(), 3))
    write_vtu_grid(path, pts * 0.5, hexes)


def timed(cmd):
    t = time.perf_counter()
    p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    if p.returncode != 0:
        sys.exit(f"quality_vs_vtk: {' '.join(cmd)} failed: {p.stderr.decode()[-300:]}")
    return time.perf_counter() - t


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--femesh", default="build/femesh")
    ap.add_argument("--n", type=int, default=100)
    ap.add_argument("--runs", type=int, default=5)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        grid = os.path.join(tmp, "grid.vtu")
        write_grid(grid, a.n)
        peer = os.path.join(tmp, "peer.py")
        with open(peer, "w") as f:
            f.write(PEER)
        A = [a.femesh, "quality", grid, "--json"]
        B = [sys.executable, peer, grid]
        timed(A), timed(B)
        ta, tb = [], []
        for _ in range(a.runs):
            ta.append(timed(A))
            tb.append(timed(B))
    ratio = statistics.median(x / y for x, y in zip(ta, tb))
    print(f"{a.n ** 3} hexes, {a.runs} runs each, alternating")
    print(f"femesh quality (every metric, validity, topology): median {statistics.median(ta):.2f} s")
    print(f"VTK read + vtkMeshQuality scaled Jacobian:        median {statistics.median(tb):.2f} s")
    print(f"ratio femesh / VTK (median of pairs): {ratio:.2f}")


if __name__ == "__main__":
    main()
