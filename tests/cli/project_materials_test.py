#!/usr/bin/python3
"""CT materials in a project, and the materials part of the quality report.

`femesh project materials` stores a part's settings (the image relative to
the project file) after proving them on the mesh; `femesh project build`
applies them: one *MATERIAL / *SOLID SECTION per bin in the .inp, the CT
values as .vtu cell data, the same table as `femesh materials` on the same
mesh. A failed verb leaves the file byte-identical. `femesh materials -o
x.html` writes the quality report with the moduli's histogram and the
materials table, checked as parsed and as rendered by headless Chromium.
"""
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import cli_support
from cli_support import femesh
from html.parser import HTMLParser

FEMESH = None
DATA = None
CALIBRATION = ["--alpha", "0", "--beta", "0.0008"]



class MaterialsPage(HTMLParser):
    """What the materials section of a report holds."""

    def __init__(self):
        super().__init__()
        self.modulus_bars = 0
        self.in_modulus_svg = False
        self.in_materials_table = False
        self.in_body = False
        self.material_rows = 0
        self.histograms = 0

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "svg" and "histogram" in (a.get("class") or ""):
            self.histograms += 1
            self.in_modulus_svg = a.get("data-metric") == "modulus"
        if tag == "rect" and self.in_modulus_svg and "bar" in (a.get("class") or "").split():
            self.modulus_bars += 1
        if tag == "table" and a.get("class") == "materials":
            self.in_materials_table = True
        if tag == "tbody" and self.in_materials_table:
            self.in_body = True
        if tag == "tr" and self.in_body:
            self.material_rows += 1

    def handle_endtag(self, tag):
        if tag == "svg":
            self.in_modulus_svg = False
        if tag == "table":
            self.in_materials_table = self.in_body = False


def parse(text):
    p = MaterialsPage()
    p.feed(text)
    p.close()
    return p


class ProjectMaterials(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = cls.tmp.name
        cls.stl = os.path.join(DATA, "surfaces", "ct_femur_right.stl")
        cls.nii = os.path.join(DATA, "ct", "example_ct.nii.gz")
        if not os.path.exists(cls.stl) or not os.path.exists(cls.nii):
            raise unittest.SkipTest("shared CT / femur not found in " + DATA)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def out(self, name):
        return os.path.join(self.dir, name)

    def run_ok(self, *args):
        p = femesh(*args)
        self.assertEqual(p.returncode, 0, p.stderr)
        return p

    def new_project(self, name):
        # The project in a folder of its own: paths in it are relative to it.
        folder = self.out(name)
        os.makedirs(folder, exist_ok=True)
        project = os.path.join(folder, name + ".femesh.json")
        self.run_ok("project", "new", self.stl, "-o", project, "--oriented", "--element-size",
                    "6", "--quiet")
        return project

    def test_build_applies_the_project_materials(self):
        import meshio
        import numpy as np
        project = self.new_project("femur")
        p = self.run_ok("project", "materials", project, "--image", self.nii, *CALIBRATION,
                        "--bins", "4", "--method", "voxel_mean", "--json", "--quiet")
        stored = json.loads(p.stdout)["materials"]
        with open(project) as f:
            part = json.load(f)["parts"][0]
        # Stored relative to the project file, and it resolves to the image.
        image = part["materials"]["image"]
        self.assertFalse(os.path.isabs(image), image)
        self.assertTrue(os.path.samefile(os.path.join(os.path.dirname(project), image), self.nii))
        self.assertEqual(part["materials"]["binning"]["num_bins"], 4)

        # Changing one option keeps the rest.
        self.run_ok("project", "materials", project, "--bins", "3", "--quiet")
        with open(project) as f:
            m = json.load(f)["parts"][0]["materials"]
        self.assertEqual(m["binning"]["num_bins"], 3)
        self.assertEqual(m["method"], "voxel_mean")
        self.assertEqual(m["calibration"]["beta"], 0.0008)
        # --density on, then off again; the two together are refused.
        for flag, expected in (("--density", True), ("--no-density", False)):
            self.run_ok("project", "materials", project, flag, "--quiet")
            with open(project) as f:
                self.assertIs(json.load(f)["parts"][0]["materials"]["density"], expected, flag)
        both = femesh("project", "materials", project, "--density", "--no-density")
        self.assertNotEqual(both.returncode, 0)
        self.assertIn("--density", both.stderr)

        inp, vtu = self.out("femur_ct.inp"), self.out("femur_ct.vtu")
        p = self.run_ok("project", "build", project, "-o", inp, "-o", vtu, "--json", "--quiet")
        built = json.loads(p.stdout)
        table = built["parts"][0]["materials"]["materials"]
        self.assertLessEqual(len(table), 3)
        self.assertGreaterEqual(len(table), 2)
        self.assertEqual(sum(t["num_elements"] for t in table), built["elements"])
        self.assertLess(len(table), len(stored["materials"]) + 1)
        with open(inp) as f:
            text = f.read().upper()
        self.assertEqual(text.count("*MATERIAL"), len(table))
        self.assertEqual(text.count("*SOLID SECTION"), len(table))
        name = part["name"].upper()
        for t in table:
            line = f"*ELSET, ELSET={name}_CT{t['id']}\n"
            self.assertTrue(line in text, line + " missing from the .inp")
            line = f"*SOLID SECTION, ELSET={name}_CT{t['id']}, MATERIAL={name}_CT{t['id']}_MAT"
            self.assertTrue(line in text, line + " missing from the .inp")
        mesh = meshio.read(vtu)
        cells = {k: np.concatenate(v) for k, v in mesh.cell_data.items()}
        for name in ("hu", "density", "modulus", "material_id", "num_voxels"):
            self.assertIn(name, cells)
        ids = cells["material_id"].astype(int)
        for t in table:
            self.assertEqual(int((ids == t["id"]).sum()), t["num_elements"])
        # E = 6850 rho^1.49 (the default preset), clamped at 1 MPa.
        np.testing.assert_allclose(cells["modulus"],
                                   np.maximum(1.0, 6850.0 * cells["density"] ** 1.49), rtol=1e-9)

        # The same table as femesh materials on the same project.
        p = self.run_ok("materials", project, "--image", self.nii, *CALIBRATION, "--bins", "3",
                        "--method", "voxel_mean", "-o", self.out("same.json"), "--json",
                        "--quiet")
        direct = json.loads(p.stdout)["materials"]
        self.assertEqual(len(direct), len(table))
        for a, b in zip(direct, table):
            self.assertEqual(a["num_elements"], b["num_elements"])
            self.assertAlmostEqual(a["modulus"], b["modulus"], delta=1e-9 * a["modulus"])

        # --clear removes them; the build then has no CT sections.
        self.run_ok("project", "materials", project, "--clear", "--quiet")
        with open(project) as f:
            self.assertNotIn("materials", json.load(f)["parts"][0])

    def assert_refused(self, project, args, names):
        with open(project, "rb") as f:
            before = f.read()
        p = femesh("project", "materials", project, *args)
        self.assertNotEqual(p.returncode, 0, p.stdout)
        lines = [l for l in p.stderr.splitlines() if l.strip()]
        self.assertEqual(len(lines), 1, p.stderr)
        self.assertTrue(lines[0].startswith("femesh: error: "), lines[0])
        for n in names:
            self.assertIn(n, lines[0])
        with open(project, "rb") as f:
            self.assertEqual(f.read(), before, "a failed verb must leave the file as it was")

    def test_bad_settings_leave_the_file_as_it_was(self):
        project = self.new_project("bad")
        self.run_ok("project", "materials", project, "--image", self.nii, *CALIBRATION,
                    "--bins", "2", "--quiet")
        missing = self.out("missing.nii.gz")
        self.assert_refused(project, ["--method", "nearest"], ["method", "voxel_mean"])
        self.assert_refused(project, ["--image", missing], ["missing.nii.gz"])
        # The femur read as RAS lies outside the (LPS) image.
        self.assert_refused(project, ["--surface-frame", "ras"],
                            ["#/parts/0/materials", "does not overlap", "image bounds"])
        self.assert_refused(project, ["--part", "tibia", "--bins", "3"], ["--part", "tibia"])
        # A hand-edited file with a bad materials object is refused when read.
        with open(project) as f:
            j = json.load(f)
        j["parts"][0]["materials"]["calibration"]["beta"] = "high"
        broken = self.out("broken.femesh.json")
        with open(broken, "w") as f:
            json.dump(j, f)
        p = femesh("project", "build", broken, "-o", self.out("broken.inp"))
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("broken.femesh.json#/parts/0/materials/calibration/beta", p.stderr)
        self.assertFalse(os.path.exists(self.out("broken.inp")))

    def test_quality_report_shows_the_moduli(self):
        mesh = self.out("femur.vtu")
        self.run_ok("mesh", self.stl, "--oriented", "--element-size", "6", "-o", mesh, "--quiet")
        html = self.out("report.html")
        p = self.run_ok("materials", mesh, "--image", self.nii, *CALIBRATION, "--bins", "5",
                        "-o", html, "--json", "--quiet")
        n = len(json.loads(p.stdout)["materials"])
        with open(html, encoding="utf-8") as f:
            page = parse(f.read())
        self.assertEqual(page.histograms, 21)  # 20 metrics and the modulus
        self.assertGreater(page.modulus_bars, 0)
        self.assertEqual(page.material_rows, n)
        browser = shutil.which("chromium")
        if browser is None:
            self.skipTest("chromium is not installed (scripts/install-deps.sh installs it)")
        profile = self.out("profile")
        p = subprocess.run([browser, "--headless", "--no-sandbox", "--disable-gpu",
                            "--no-first-run", "--disable-background-networking",
                            "--disable-component-update", "--disable-sync",
                            f"--user-data-dir={profile}", "--dump-dom", "file://" + html],
                           capture_output=True, text=True, timeout=180)
        self.assertEqual(p.returncode, 0, p.stderr[-2000:])
        dom = parse(p.stdout)
        self.assertGreater(dom.modulus_bars, 0, "chromium DOM")
        self.assertEqual(dom.material_rows, n, "chromium DOM")


if __name__ == "__main__":
    cli_support.main(globals())
