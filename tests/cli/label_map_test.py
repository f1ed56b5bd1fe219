#!/usr/bin/python3
"""femesh info and femesh mesh on label maps, run as a user runs them.

The label maps are made here and written as NIfTI-1 (.nii.gz, the header
packed by hand, int16 labels or float32 values) in a shifted, anisotropic
frame: label 2 a ball, label 5 a second ball apart from it. Asserted: the label
table (voxel counts, volumes, LPS bounding boxes) is exact; meshing one label
or two gives valid hexes (none invalid) whose volume is within 4 % of the
label's voxels, two labels two parts in one deck; an absent label and a
non-integer image are one-line errors.
"""
import gzip
import json
import os
import struct
import unittest

import cli_support
from cli_support import femesh

FEMESH = None
DATA = None

DIMS = (40, 26, 24)
SPACING = (0.75, 0.875, 1.25)
ORIGIN_RAS = (10.5, -20.25, 4.0)  # centre of voxel (0, 0, 0), NIfTI's RAS
BALLS = {2: ((12.0, 12.5, 11.5), 7.0), 5: ((30.0, 13.0, 12.0), 6.0)}  # mm radii


def label_at(i, j, k):
    for label, (c, r) in BALLS.items():
        d = [(i - c[0]) * SPACING[0], (j - c[1]) * SPACING[1], (k - c[2]) * SPACING[2]]
        if sum(x * x for x in d) <= r * r:
            return label
    return 0


def write_nifti(path, value, dtype=4):
    """NIfTI-1, one file, gzip; dtype 4 int16 or 16 float32; sform = the RAS affine."""
    hdr = bytearray(348)
    struct.pack_into("<i", hdr, 0, 348)
    struct.pack_into("<8h", hdr, 40, 3, *DIMS, 1, 1, 1, 1)
    bitpix = 16 if dtype == 4 else 32
    struct.pack_into("<hh", hdr, 70, dtype, bitpix)
    struct.pack_into("<8f", hdr, 76, 1.0, *SPACING, 1, 1, 1, 1)
    struct.pack_into("<f", hdr, 108, 352.0)
    struct.pack_into("<ff", hdr, 112, 1.0, 0.0)
    hdr[123] = 2  # mm
    struct.pack_into("<hh", hdr, 252, 0, 1)  # qform_code 0, sform_code 1
    for r in range(3):
        row = [0.0, 0.0, 0.0, ORIGIN_RAS[r]]
        row[r] = SPACING[r]
        struct.pack_into("<4f", hdr, 280 + 16 * r, *row)
    hdr[344:348] = b"n+1\0"
    fmt = "<h" if dtype == 4 else "<f"
    data = bytearray()
    for k in range(DIMS[2]):
        for j in range(DIMS[1]):
            for i in range(DIMS[0]):
                data += struct.pack(fmt, value(i, j, k))
    with gzip.open(path, "wb") as f:
        f.write(bytes(hdr) + b"\0\0\0\0" + bytes(data))


def expected_labels():
    """label -> (voxels, volume, [min LPS], [max LPS]) by brute force."""
    out = {}
    voxel = SPACING[0] * SPACING[1] * SPACING[2]
    for k in range(DIMS[2]):
        for j in range(DIMS[1]):
            for i in range(DIMS[0]):
                label = label_at(i, j, k)
                if label == 0:
                    continue
                n, _, lo, hi = out.get(label, (0, 0, [1e30] * 3, [-1e30] * 3))
                for a, idx in enumerate((i, j, k)):
                    for h in (-0.5, 0.5):
                        ras = ORIGIN_RAS[a] + SPACING[a] * (idx + h)
                        lps = -ras if a < 2 else ras
                        lo[a], hi[a] = min(lo[a], lps), max(hi[a], lps)
                out[label] = (n + 1, (n + 1) * voxel, lo, hi)
    return out


class LabelMaps(cli_support.TempDirCase):
    @classmethod
    def setUpClass(cls):
        cls.expected = expected_labels()

    def setUp(self):
        super().setUp()
        self.seg = self.path("seg.nii.gz")
        write_nifti(self.seg, label_at)

    def test_info_lists_labels_exactly(self):
        info = json.loads(self.run_ok("info", self.seg, "--json").stdout)
        self.assertTrue(info["label_map"])
        got = {l["label"]: l for l in info["labels"]}
        self.assertEqual(sorted(got), [2, 5])
        for label, (n, volume, lo, hi) in self.expected.items():
            self.assertEqual(got[label]["voxels"], n)
            self.assertAlmostEqual(got[label]["volume"], volume, places=6)
            for a in range(3):
                self.assertAlmostEqual(got[label]["bounds"][0][a], lo[a], places=4)
                self.assertAlmostEqual(got[label]["bounds"][1][a], hi[a], places=4)
        total = sum(n for n, *_ in self.expected.values())
        self.assertEqual(info["background_voxels"] + total, DIMS[0] * DIMS[1] * DIMS[2])
        text = self.run_ok("info", self.seg).stdout
        self.assertIn("labels       2", text)
        row = next(l for l in text.splitlines() if l.split()[:1] == ["5"])
        self.assertEqual(int(row.split()[1]), self.expected[5][0])

    def test_mesh_one_label_is_valid_with_its_volume(self):
        out = self.path("ball.vtu")
        r = json.loads(self.run_ok("mesh", self.seg, "--label", "2", "-o", out, "--json").stdout)
        self.assertTrue(os.path.getsize(out) > 0)
        self.assertEqual(r["quality"]["num_invalid"], 0)
        self.assertEqual(len(r["parts"]), 1)
        self.assertEqual(r["parts"][0]["extraction"]["mask_voxels"], self.expected[2][0])
        self.assertAlmostEqual(r["fit"]["volume"] / self.expected[2][1], 1.0, delta=0.04)
        # The mesh lies where the label is, in LPS.
        self.assertEqual(r["surface"]["euler_characteristic"], 2)
        # The smoothed surface lies within the label's voxel boxes (LPS), within half a voxel.
        _, _, lo, hi = self.expected[2]
        b = r["surface"]["bounds"]
        for a in range(3):
            self.assertGreater(b["min"][a], lo[a] - 0.5 * SPACING[a])
            self.assertLess(b["min"][a], lo[a] + 0.5 * SPACING[a])
            self.assertLess(b["max"][a], hi[a] + 0.5 * SPACING[a])
            self.assertGreater(b["max"][a], hi[a] - 0.5 * SPACING[a])

    def test_two_labels_give_two_parts(self):
        inp = self.path("two.inp")
        r = json.loads(self.run_ok("mesh", self.seg, "--label", "5", "--label", "2",
                                   "-o", inp, "--json").stdout)
        self.assertEqual([p["label"] for p in r["parts"]], [5, 2])
        for p in r["parts"]:
            self.assertEqual(p["quality"]["num_invalid"], 0)
            self.assertAlmostEqual(p["fit"]["volume"] / self.expected[p["label"]][1], 1.0,
                                   delta=0.04)
        with open(inp) as f:
            deck = f.read()
        self.assertEqual(deck.count("*ELEMENT"), 2)
        for name in ("label_5_elements", "label_2_elements", "label_2_boundary"):
            self.assertIn(name, deck)

    def test_project_from_a_label(self):
        project = self.path("ball.femesh.json")
        self.run_ok("project", "new", self.seg, "--label", "5", "-o", project)
        stl = self.path("seg_label_5.stl")
        self.assertTrue(os.path.exists(stl))
        with open(project) as f:
            self.assertIn("seg_label_5.stl", f.read())
        r = json.loads(self.run_ok("project", "build", project, "-o", self.path("p.vtu"),
                                   "--json").stdout)
        self.assertEqual(r["quality"]["num_invalid"], 0)
        # The other label as a second part: one deck, two parts.
        self.run_ok("project", "part", "add", project, "--surface", self.seg, "--label", "2")
        self.assertTrue(os.path.exists(self.path("seg_label_2.stl")))
        deck = self.path("both.inp")
        self.run_ok("project", "build", project, "-o", deck)
        with open(deck) as f:
            text = f.read()
        self.assertEqual(text.count("*ELEMENT"), 2)
        self.assertIn("seg_label_2", text)
        # The surface is not overwritten without --force; an absent label is refused.
        p = femesh("project", "new", self.seg, "--label", "5", "-o", self.path("again.femesh.json"))
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("seg_label_5.stl: exists", p.stderr)
        p = femesh("project", "new", self.seg, "--label", "3", "-o", self.path("x.femesh.json"))
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("labels present: 2, 5", p.stderr)

    def test_absent_label_is_a_one_line_error(self):
        out = self.path("none.vtu")
        p = femesh("mesh", self.seg, "--label", "7", "-o", out)
        self.assertNotEqual(p.returncode, 0)
        lines = p.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, p.stderr)
        self.assertIn(self.seg, lines[0])
        self.assertIn("no label 7", lines[0])
        self.assertIn("labels present: 2, 5", lines[0])
        self.assertFalse(os.path.exists(out))
        p = femesh("mesh", self.seg, "-o", out)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("--label", p.stderr)

    def test_non_integer_image_is_refused(self):
        bad = self.path("float.nii.gz")
        write_nifti(bad, lambda i, j, k: 0.5 * label_at(i, j, k), dtype=16)
        for args in (("info", bad, "--labels"), ("mesh", bad, "--label", "1", "-o",
                                                   self.path("f.vtu"))):
            p = femesh(*args)
            self.assertNotEqual(p.returncode, 0, args)
            self.assertIn("not a label map", p.stderr)
            self.assertIn(bad, p.stderr)
        # Without --labels, info describes it as an image.
        info = json.loads(self.run_ok("info", bad, "--json").stdout)
        self.assertNotIn("labels", info)


if __name__ == "__main__":
    cli_support.main(globals())
