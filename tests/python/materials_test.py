#!/usr/bin/python3
"""femesh.materials gives `femesh materials`'s per-element values and bins.

The CT femur (shared data: the surface is registered to the CT, in mm, LPS)
meshed coarsely, then its materials from the CT by the CLI (from the .vtu) and
by Python (from the mesh in memory): HU, density, modulus and material of
every element equal, the bins and the summary the same.
"""
import json

import meshio
import numpy as np

import femesh
import python_support
from python_support import femesh as run_cli


class MaterialsLikeCli(python_support.TempDirCase):
    def test_femur(self):
        stl = python_support.data("surfaces", "ct_femur_right.stl")
        ct = python_support.data("ct", "example_ct.nii.gz")
        m = femesh.mesh(stl, element_size=6)
        m.write("femur.vtu")
        run_cli("materials", "femur.vtu", "--image", ct, "--alpha", "0", "--beta", "0.0008",
                "--bins", "6", "-o", "mat.vtu", "-o", "mat.json")
        got = femesh.materials(m, ct, alpha=0, beta=0.0008, binning={"num_bins": 6})
        cli = meshio.read("mat.vtu")
        n = len(m.hexes)
        for key, cli_key in (("hu", "hu"), ("density", "density"), ("modulus", "modulus"),
                             ("material", "material_id"), ("num_voxels", "num_voxels")):
            self.assertEqual(got[key].shape, (n,), key)
            self.assertTrue(np.array_equal(got[key], cli.cell_data[cli_key][0]), key)
        with open("mat.json") as f:
            summary = json.load(f)
        self.assertEqual(got["summary"], summary)
        self.assertLessEqual(len(got["bins"]), 6)
        self.assertEqual(sum(b["num_elements"] for b in got["bins"]), n)
        moduli = [b["modulus"] for b in got["bins"]]
        self.assertEqual(moduli, sorted(moduli))
        # Bone: densities within the calibration's range, moduli positive.
        self.assertTrue((got["modulus"] > 0).all())
        self.assertGreater(got["density"].max(), 0.1)


if __name__ == "__main__":
    python_support.main()
