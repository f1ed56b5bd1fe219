#!/usr/bin/python3
"""`femesh quality` against VTK on a distorted mesh, end to end.

femesh reads a raw-appended .vtu without VTK (io/read_vtu_appended) and
computes every metric, the topology and the histograms its own way. Here a
distorted grid (some hexes folded) with a duplicate hex is written by VTK's
own XML writer; then
  * every metric's min, max and mean in `femesh quality --json` equal
    vtkMeshQuality's on the same file (VTK's reader, one metric at a time),
    except where VTK 9.1's Verdict contradicts its definition
    (hex_element_quality.hpp: edge ratio, aspect Frobenius, condition of a
    folded corner; there femesh's value must be the larger);
  * the topology counts equal those of a face table built with numpy;
  * the report of the raw file (femesh's reader) equals that of the same
    grid zlib-compressed (which femesh leaves to VTK's reader).
"""
import json
import os
import sys
import tempfile
import unittest

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

import cli_support
from cli_support import femesh

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from fe_testing import lattice_hex_grid, write_vtu_grid  # noqa: E402

FEMESH = None
DATA = None

N = 14  # hexes per side
FACES = [(0, 4, 7, 3), (1, 2, 6, 5), (0, 1, 5, 4), (3, 7, 6, 2), (0, 3, 2, 1), (4, 5, 6, 7)]
MEASURES = {
    "volume": "Volume", "jacobian": "Jacobian", "scaled_jacobian": "ScaledJacobian",
    "edge_ratio": "EdgeRatio", "max_aspect_frobenius": "MaxAspectFrobenius",
    "mean_aspect_frobenius": "MedAspectFrobenius", "max_edge_ratio": "MaxEdgeRatios",
    "condition": "Condition", "shape": "Shape", "relative_size_squared": "RelativeSizeSquared",
    "shape_and_size": "ShapeAndSize", "shear": "Shear", "shear_and_size": "ShearAndSize",
    "skew": "Skew", "taper": "Taper", "stretch": "Stretch", "diagonal": "Diagonal",
    "dimension": "Dimension", "oddy": "Oddy", "distortion": "Distortion",
}
# VTK 9.1's Verdict misses edges (edge ratio) and divides its "undefined" for
# a folded corner (aspect Frobenius, condition): femesh's value is the larger.
VTK_DEFECTS = {"edge_ratio", "max_aspect_frobenius", "mean_aspect_frobenius", "condition"}


def distorted_grid():
    rng = np.random.default_rng(3)
    pts, hexes = lattice_hex_grid(N)
    pts += rng.uniform(-0.42, 0.42, size=pts.shape)  # enough to fold some hexes
    hexes = np.vstack([hexes, hexes[N * N * N // 2]])  # a duplicate of an interior hex
    return pts * 1.5, hexes


def vtk_metric(path, measure):
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    q = vtk.vtkMeshQuality()
    q.SetInputConnection(r.GetOutputPort())
    getattr(q, "SetHexQualityMeasureTo" + measure)()
    q.Update()
    return vtk_to_numpy(q.GetOutput().GetCellData().GetArray("Quality")).astype(float)


def topology(hexes, num_nodes):
    faces = np.sort(np.concatenate([hexes[:, list(f)] for f in FACES]), axis=1)
    _, counts = np.unique(faces, axis=0, return_counts=True)
    unique_hexes = np.unique(np.sort(hexes, axis=1), axis=0)
    return {"num_faces": len(counts), "num_boundary_faces": int(np.sum(counts == 1)),
            "num_faces_shared_by_more_than_two": int(np.sum(counts > 2)),
            "num_duplicate_hexes": len(hexes) - len(unique_hexes),
            "num_unused_nodes": num_nodes - len(np.unique(hexes))}


class QualityVsVtk(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.pts, cls.hexes = distorted_grid()
        cls.raw = os.path.join(cls.tmp.name, "raw.vtu")
        cls.zlib = os.path.join(cls.tmp.name, "zlib.vtu")
        write_vtu_grid(cls.raw, cls.pts, cls.hexes, compress=False)
        write_vtu_grid(cls.zlib, cls.pts, cls.hexes, compress=True)
        cls.report = json.loads(femesh("quality", cls.raw, "--json", check=True).stdout)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_every_metric_is_vtk_mesh_qualitys(self):
        metrics = self.report["quality"]["metrics"]
        self.assertGreater(self.report["quality"]["num_invalid"], 0)  # the mesh is distorted
        for name, measure in MEASURES.items():
            theirs = vtk_metric(self.raw, measure)
            self.assertEqual(len(theirs), len(self.hexes))
            if name == "scaled_jacobian":
                theirs = np.where(theirs >= 1e30, -1.0, theirs)  # femesh's summary: degenerate -1
            ours = metrics[name]
            tol = 1e-9 * max(1.0, np.max(np.abs(theirs[np.abs(theirs) < 1e30])))
            if name in VTK_DEFECTS:
                self.assertGreaterEqual(ours["max"], np.max(theirs) - tol, name)
                continue
            defined = theirs[np.abs(theirs) < 1e30]
            self.assertAlmostEqual(ours["min"], np.min(theirs), delta=tol, msg=name)
            self.assertAlmostEqual(ours["max"], np.max(theirs), delta=tol, msg=name)
            self.assertAlmostEqual(ours["mean"], np.mean(defined), delta=tol, msg=name)
            self.assertEqual(ours["num_undefined"], int(np.sum(np.abs(theirs) >= 1e30)), name)
            acceptable = ours["acceptable"]
            if acceptable is not None:
                outside = np.sum((theirs < acceptable[0] - tol) | (theirs > acceptable[1] + tol))
                self.assertEqual(ours["num_outside_acceptable"], int(outside), name)

    def test_topology_is_the_face_tables(self):
        got = self.report["topology"]
        for key, value in topology(self.hexes, len(self.pts)).items():
            self.assertEqual(got[key], value, key)
        self.assertGreater(got["num_faces_shared_by_more_than_two"], 0)  # the duplicate's faces
        self.assertFalse(self.report["valid"])

    def test_femeshs_reader_and_vtks_give_the_same_report(self):
        other = json.loads(femesh("quality", self.zlib, "--json", check=True).stdout)
        for r in (self.report, other):
            del r["phases"], r["file"]
        self.assertEqual(self.report, other)


if __name__ == "__main__":
    cli_support.main(globals())
