"""Helpers the Python tests share: running a command, a generated torus,
reading the nodes and node sets of a femesh .inp and writing a node set (tests/solver, tests/cli).

Import from a test in another folder with
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "support"))
"""
import math
import os
import subprocess
import sys

# Whether the tests run under AddressSanitizer + UndefinedBehaviorSanitizer
# (`make sanitize` sets FEMESH_TEST_SANITIZED=1): the whole-pipeline tests then
# run smaller but real cases and check what holds at any size, not the
# figures pinned for the Release build (as support/sanitized_run.hpp).
SANITIZED = os.environ.get("FEMESH_TEST_SANITIZED", "") not in ("", "0")


def run(cmd, cwd=None):
    """Runs `cmd`; a non-zero exit ends the test with its output."""
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"FAIL: {' '.join(cmd)} exited {p.returncode}\n{p.stdout}\n{p.stderr}")
    return p


def write_torus_stl(path, R=20.0, r=7.0, n=48):
    """A ring torus about z (genus 1) as ASCII STL, 2n x n quads split in two,
    triangles counter-clockwise seen from outside."""
    def point(a, t):
        phi, theta = 2 * math.pi * a / (2 * n), 2 * math.pi * t / n
        rho = R + r * math.cos(theta)
        return (rho * math.cos(phi), rho * math.sin(phi), r * math.sin(theta))
    with open(path, "w") as f:
        f.write("solid torus\n")
        for a in range(2 * n):
            for t in range(n):
                p00, p10 = point(a, t), point(a + 1, t)
                p01, p11 = point(a, t + 1), point(a + 1, t + 1)
                for tri in ((p00, p11, p01), (p00, p10, p11)):
                    f.write(" facet normal 0 0 0\n  outer loop\n")
                    for v in tri:
                        f.write("   vertex %.9g %.9g %.9g\n" % v)
                    f.write("  endloop\n endfacet\n")
        f.write("endsolid torus\n")


def nset(name, ids):
    """A *NSET block of the ids, 16 to a line."""
    lines = [f"*NSET, NSET={name}"]
    ids = sorted(ids)
    for i in range(0, len(ids), 16):
        lines.append(", ".join(str(n) for n in ids[i:i + 16]))
    return "\n".join(lines) + "\n"


def read_inp(inp, nset=None):
    """Nodes (id -> (x, y, z)) of a femesh .inp's *NODE block and, if `nset`
    names one, that *NSET's node ids (a list)."""
    nodes, ids, block = {}, [], None
    wanted = None if nset is None else "*NSET,NSET=" + nset.upper()
    with open(inp) as f:
        for line in f:
            if line.startswith("*"):
                u = line.upper().replace(" ", "").rstrip()
                block = ("node" if u.startswith("*NODE") and "PRINT" not in u else
                         "nset" if wanted is not None and (u == wanted or u.startswith(wanted + ",")) else None)
                continue
            if not line.strip():
                continue
            if block == "node":
                v = line.split(",")
                nodes[int(v[0])] = tuple(float(x) for x in v[1:4])
            elif block == "nset":
                ids += [int(x) for x in line.split(",") if x.strip()]
    return nodes, ids


def lattice_hex_grid(n):
    """The points (x fastest, unit spacing, as a float (n+1)^3 x 3 array) and
    the hexes (n^3 x 8, VTK's corner order) of an n x n x n grid of cubes."""
    import numpy as np
    m = n + 1
    i, j, k = np.meshgrid(np.arange(m), np.arange(m), np.arange(m), indexing="ij")
    pts = np.stack([i.T.ravel(), j.T.ravel(), k.T.ravel()], axis=1).astype(float)
    node = lambda a, b, c: a + m * (b + m * c)  # noqa: E731
    a, b, c = np.meshgrid(np.arange(n), np.arange(n), np.arange(n), indexing="ij")
    a, b, c = a.T.ravel(), b.T.ravel(), c.T.ravel()
    hexes = np.stack([node(a, b, c), node(a + 1, b, c), node(a + 1, b + 1, c), node(a, b + 1, c),
                      node(a, b, c + 1), node(a + 1, b, c + 1), node(a + 1, b + 1, c + 1),
                      node(a, b + 1, c + 1)], axis=1)
    return pts, hexes


def write_vtu_grid(path, pts, hexes, compress=False):
    """Writes hexes (an #H x 8 array of point ids) on pts (#N x 3) as a .vtu
    with VTK's own writer: raw appended data (the layout femesh's fast reader
    takes), zlib-compressed if `compress` (the layout it leaves to VTK)."""
    import numpy as np
    import vtk
    from vtk.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    g = vtk.vtkUnstructuredGrid()
    p = vtk.vtkPoints()
    p.SetData(numpy_to_vtk(np.ascontiguousarray(pts, dtype=float), deep=True))
    g.SetPoints(p)
    cells = np.hstack([np.full((len(hexes), 1), 8), hexes]).astype(np.int64).ravel()
    ca = vtk.vtkCellArray()
    ca.SetCells(len(hexes), numpy_to_vtkIdTypeArray(cells, deep=True))
    g.SetCells(vtk.VTK_HEXAHEDRON, ca)
    w = vtk.vtkXMLUnstructuredGridWriter()
    w.SetFileName(path)
    w.SetInputData(g)
    w.SetDataModeToAppended()
    w.EncodeAppendedDataOff()
    if compress:
        w.SetCompressorTypeToZLib()
    else:
        w.SetCompressorTypeToNone()
    if w.Write() != 1:
        raise OSError(f"VTK could not write {path}")
