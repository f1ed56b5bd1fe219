#!/usr/bin/python3
"""femesh materials, run as a user runs it, on the shared CT and femur.

Good input: the femur meshed coarsely, materials from the NIfTI and the
MetaImage copy (same table), .vtu cell data read back with meshio, the .inp
with one *MATERIAL / *SOLID SECTION per bin. Bad input: a mesh outside the
image, a truncated image, a missing calibration: one line on stderr naming
the problem, non-zero exit, no output file.
"""
import json
import os
import tempfile
import unittest

import cli_support
from cli_support import femesh

FEMESH = None
DATA = None



def ct(name):
    return os.path.join(DATA, "ct", name)


CALIBRATION = ["--alpha", "0", "--beta", "0.0008"]

# One unit hex far from the CT (which spans about x -185..181, y -311..-11 in LPS).
FAR_HEX_INP = """*NODE
1, 1000, 1000, 1000
2, 1001, 1000, 1000
3, 1001, 1001, 1000
4, 1000, 1001, 1000
5, 1000, 1000, 1001
6, 1001, 1000, 1001
7, 1001, 1001, 1001
8, 1000, 1001, 1001
*ELEMENT, TYPE=C3D8, ELSET=EALL
1, 1, 2, 3, 4, 5, 6, 7, 8
"""


class Materials(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = cls.tmp.name
        cls.mesh = os.path.join(cls.dir, "femur.vtu")
        stl = os.path.join(DATA, "surfaces", "ct_femur_right.stl")
        if not os.path.exists(stl) or not os.path.exists(ct("example_ct.nii.gz")):
            raise unittest.SkipTest("shared CT / femur not found in " + DATA)
        p = femesh("mesh", stl, "--oriented", "--element-size", "6", "-o", cls.mesh, "--quiet")
        assert p.returncode == 0, p.stderr

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def out(self, name):
        return os.path.join(self.dir, name)

    def test_nifti_and_metaimage_give_the_same_materials(self):
        tables = []
        for image in ("example_ct.nii.gz", "example_ct_LPS.mha"):
            js = self.out(image + ".json")
            p = femesh("materials", self.mesh, "--image", ct(image), *CALIBRATION,
                       "--method", "voxel_mean", "--bins", "6", "-o", js, "--json", "--quiet")
            self.assertEqual(p.returncode, 0, p.stderr)
            summary = json.loads(p.stdout)
            with open(js) as f:
                self.assertEqual(json.load(f)["materials"], summary["materials"])
            tables.append(summary["materials"])
            self.assertLessEqual(len(summary["materials"]), 6)
            self.assertGreater(summary["modulus"]["max"], summary["modulus"]["min"])
            self.assertEqual(sum(m["num_elements"] for m in summary["materials"]),
                             summary["num_elements"])
        self.assertEqual(len(tables[0]), len(tables[1]))
        for a, b in zip(tables[0], tables[1]):
            self.assertEqual(a["num_elements"], b["num_elements"])
            self.assertAlmostEqual(a["modulus"], b["modulus"], delta=1e-6 * a["modulus"])

    def test_outputs_inp_and_vtu(self):
        import meshio
        import numpy as np
        inp, vtu = self.out("femur_mat.inp"), self.out("femur_mat.vtu")
        p = femesh("materials", self.mesh, "--image", ct("example_ct_LPS.mha"), *CALIBRATION,
                   "--power-law", "morgan2003_pooled", "--bins", "5", "--density",
                   "-o", inp, "-o", vtu, "--json", "--quiet")
        self.assertEqual(p.returncode, 0, p.stderr)
        summary = json.loads(p.stdout)
        n = len(summary["materials"])
        with open(inp) as f:
            text = f.read().upper()
        self.assertEqual(text.count("*MATERIAL"), n)
        self.assertEqual(text.count("*SOLID SECTION"), n)
        self.assertEqual(text.count("*DENSITY"), n)
        m = meshio.read(vtu)
        cells = {k: np.concatenate(v) for k, v in m.cell_data.items()}
        for name in ("hu", "density", "modulus", "material_id"):
            self.assertIn(name, cells)
        ids = cells["material_id"].astype(int)
        self.assertEqual(ids.min(), 0)
        self.assertEqual(ids.max(), n - 1)
        # E = 8920 rho^1.83 (clamped at 1 MPa) per element.
        rho, e = cells["density"], cells["modulus"]
        np.testing.assert_allclose(e, np.maximum(1.0, 8920.0 * rho ** 1.83), rtol=1e-9)

    def assert_fails(self, args, names, outputs):
        p = femesh(*args)
        self.assertNotEqual(p.returncode, 0, p.stdout)
        lines = [l for l in p.stderr.splitlines() if l.strip()]
        self.assertEqual(len(lines), 1, p.stderr)
        self.assertTrue(lines[0].startswith("femesh: error: "), lines[0])
        for name in names:
            self.assertIn(name, lines[0])
        for o in outputs:
            self.assertFalse(os.path.exists(o), o + " must not be written")

    def test_mesh_outside_the_image_is_refused(self):
        far = self.out("far.inp")
        with open(far, "w") as f:
            f.write(FAR_HEX_INP)
        out = self.out("far.vtu")
        self.assert_fails(["materials", far, "--image", ct("example_ct.nii.gz"), *CALIBRATION,
                           "-o", out], ["does not overlap", "image bounds"], [out])

    def test_truncated_image_is_refused(self):
        cut = self.out("cut.nii.gz")
        with open(ct("example_ct.nii.gz"), "rb") as f:
            data = f.read()
        with open(cut, "wb") as f:
            f.write(data[: len(data) // 2])
        out = self.out("cut.vtu")
        self.assert_fails(["materials", self.mesh, "--image", cut, *CALIBRATION, "-o", out],
                          [cut], [out])

    def test_calibration_is_required(self):
        out = self.out("nocal.vtu")
        self.assert_fails(["materials", self.mesh, "--image", ct("example_ct.nii.gz"), "-o", out],
                          ["--alpha"], [out])


if __name__ == "__main__":
    cli_support.main(globals())
