#!/usr/bin/python3
"""femesh quality --report: the HTML page and the --json figures.

The page is parsed here (always) and opened in headless Chromium (when the
`chromium` package is installed; skipped with a message otherwise): the DOM
the browser builds must hold one histogram per metric, with bars, and the
summary table. Element ids are checked against the mesh read by meshio, the
validity verdict against an element folded inside with positive corners.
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



class Structure(HTMLParser):
    """Counts what the report is made of, with nesting (to see bars inside histograms)."""

    VOID = {"meta", "br", "img", "input", "link", "hr", "line", "rect", "path", "circle"}

    def __init__(self):
        super().__init__()
        self.stack = []
        self.histograms = []  # data-metric of each svg.histogram
        self.bars = {}  # metric -> number of rect.bar inside its svg
        self.summary_rows = 0
        self.determinant_rows = 0
        self.worst_rows = 0
        self.scripts = 0
        self.verdict = None
        self.text = []

    def classes(self, attrs):
        return (dict(attrs).get("class") or "").split()

    def current(self, tag, cls=None):
        """The attributes of the innermost open `tag` (with class `cls`), or None."""
        return next((a for t, c, a in reversed(self.stack)
                     if t == tag and (cls is None or cls in c)), None)

    def handle_starttag(self, tag, attrs):
        cls, a = self.classes(attrs), dict(attrs)
        if tag == "script":
            self.scripts += 1
        if tag == "svg" and "histogram" in cls:
            self.histograms.append(a.get("data-metric"))
            self.bars[a.get("data-metric")] = 0
        if tag == "rect" and "bar" in cls:
            svg = self.current("svg", "histogram")
            if svg is not None:
                self.bars[svg["data-metric"]] += 1
        if tag == "tr" and self.current("table", "summary") is not None:
            self.summary_rows += "metric" in cls
            self.determinant_rows += "determinant" in cls
        if tag == "tr" and self.current("table", "worst") is not None and \
                self.current("tbody") is not None:
            self.worst_rows += 1
        if tag == "p" and "verdict" in cls:
            self.verdict = "valid" if "valid" in cls else "invalid"
        if tag not in self.VOID:
            self.stack.append((tag, cls, a))

    def handle_startendtag(self, tag, attrs):
        self.handle_starttag(tag, attrs)
        if tag not in self.VOID:
            self.stack.pop()

    def handle_endtag(self, tag):
        for i in range(len(self.stack) - 1, -1, -1):
            if self.stack[i][0] == tag:
                del self.stack[i:]
                return

    def handle_data(self, data):
        self.text.append(data)


def parse(html):
    s = Structure()
    s.feed(html)
    s.close()
    return s


def chromium():
    return shutil.which("chromium") or shutil.which("chromium-browser")


class QualityReportTest(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def finger(self):
        mesh = os.path.join(DATA, "meshes", "iafemesh_finger_hex.vtk")
        if not os.path.exists(mesh):
            self.skipTest(f"shared data absent: {mesh}")
        return mesh

    def report(self, mesh):
        html = os.path.join(self.dir, "report.html")
        p = femesh("quality", mesh, "--report", html, "--json", check=True)
        j = json.loads(p.stdout)
        with open(html, encoding="utf-8") as f:
            return html, f.read(), j

    def assert_structure(self, s, j, where):
        metrics = list(j["histograms"])
        self.assertEqual(len(metrics), 20, where)
        self.assertEqual(sorted(s.histograms), sorted(metrics), where)
        for m in metrics:
            self.assertGreater(s.bars[m], 0, f"{where}: no bars in the histogram of {m}")
        self.assertEqual(s.summary_rows, len(metrics), where)
        self.assertEqual(s.determinant_rows, 2, where)
        self.assertEqual(s.worst_rows, len(j["worst_elements"]), where)
        self.assertEqual(s.verdict, "valid" if j["valid"] else "invalid", where)

    def test_finger_report_and_json(self):
        mesh = self.finger()
        html, text, j = self.report(mesh)
        self.assertFalse(j["valid"])
        self.assertEqual(j["quality"]["num_invalid"], 4)
        self.assertEqual(j["quality"]["num_nonpositive_jacobian"], 4)
        self.assertEqual(j["report"], html)
        worst = j["worst_elements"]
        self.assertEqual(len(worst), 20)
        self.assertEqual([w["valid"] for w in worst[:5]], [False] * 4 + [True])
        sj = [w["scaled_jacobian"] for w in worst[4:]]
        self.assertEqual(sj, sorted(sj))
        # Every figure of the summary table is in the JSON, per metric.
        for name, m in j["quality"]["metrics"].items():
            for key in ("min", "mean", "max", "num_outside_acceptable", "num_undefined"):
                self.assertIn(key, m, name)
        self.assertEqual(j["quality"]["metrics"]["jacobian"]["num_outside_acceptable"], 4)
        # Self-contained: nothing to fetch, nothing to run.
        self.assertNotIn("<script", text)
        self.assertNotIn("http", text)
        self.assert_structure(parse(text), j, "parsed")

    def test_element_ids_are_one_based_as_in_the_file(self):
        mesh = self.finger()
        try:
            import meshio
            import numpy as np
        except ImportError:
            self.skipTest("python3-meshio / numpy absent")
        _, _, j = self.report(mesh)
        m = meshio.read(mesh)
        hexes = np.concatenate([c.data for c in m.cells if c.type == "hexahedron"])
        self.assertEqual(len(hexes), j["mesh"]["hexes"])
        frames = [(1, 3, 4), (2, 0, 5), (3, 1, 6), (0, 2, 7), (7, 5, 0), (4, 6, 1), (5, 7, 2),
                  (6, 4, 3)]
        for w in j["worst_elements"]:
            x = m.points[hexes[w["element_id"] - 1]].astype(np.float64)
            np.testing.assert_allclose(x.mean(axis=0), w["centroid"], rtol=0, atol=1e-9)
            dets = [np.linalg.det(np.array([x[f[0]] - x[c], x[f[1]] - x[c], x[f[2]] - x[c]]))
                    for c, f in enumerate(frames)]
            self.assertAlmostEqual(min(dets), w["min_corner_det"], places=9)
            self.assertEqual(w["valid"], min(dets) > 0 and w["min_jacobian_bound"] > 0)

    def test_opens_in_headless_chromium(self):
        mesh = self.finger()
        browser = chromium()
        if browser is None:
            self.skipTest("chromium is not installed (scripts/install-deps.sh installs it): "
                          "the page was only parsed, not rendered")
        html, _, j = self.report(mesh)
        profile = os.path.join(self.dir, "profile")
        base = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                f"--user-data-dir={profile}"]
        p = subprocess.run([*base, "--dump-dom", "file://" + html], capture_output=True,
                           text=True, timeout=180)
        self.assertEqual(p.returncode, 0, p.stderr[-2000:])
        dom = parse(p.stdout)
        self.assert_structure(dom, j, "chromium DOM")
        self.assertIn("INVALID", "".join(dom.text))
        png = os.path.join(self.dir, "report.png")
        p = subprocess.run([*base, f"--screenshot={png}", "--window-size=1280,3000",
                            "file://" + html], capture_output=True, text=True, timeout=180)
        self.assertEqual(p.returncode, 0, p.stderr[-2000:])
        with open(png, "rb") as f:
            data = f.read()
        self.assertEqual(data[:8], b"\x89PNG\r\n\x1a\n")
        self.assertGreater(len(data), 20000)  # a page with content, not a blank one

    def test_fold_inside_positive_corners_is_invalid(self):
        # Element 1: the unit cube; element 2: the unit cube with nodes 0 and 2
        # moved (tests/quality/jacobian_bernstein_test.cpp): every corner
        # determinant >= 0.1, det J < 0 inside.
        cube = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0), (0, 0, 1), (1, 0, 1), (1, 1, 1),
                (0, 1, 1)]
        folded = list(cube)
        folded[0] = (0.1, -0.8, 0.6)
        folded[2] = (0.1, 2.0, 0.9)
        folded = [(x + 3, y, z) for x, y, z in folded]
        lines = ["*NODE"]
        for i, p in enumerate(cube + folded):
            lines.append(f"{i + 1}, {p[0]}, {p[1]}, {p[2]}")
        lines.append("*ELEMENT, TYPE=C3D8, ELSET=EALL")
        lines.append("1, " + ", ".join(str(n) for n in range(1, 9)))
        lines.append("2, " + ", ".join(str(n) for n in range(9, 17)))
        inp = os.path.join(self.dir, "two.inp")
        with open(inp, "w") as f:
            f.write("\n".join(lines) + "\n")
        html = os.path.join(self.dir, "two.html")
        j = json.loads(femesh("quality", inp, "--json", "--report", html, check=True).stdout)
        q = j["quality"]
        self.assertEqual(q["num_invalid_at_corners"], 0)
        self.assertEqual(q["num_invalid"], 1)
        self.assertEqual(q["num_nonpositive_jacobian"], 1)
        self.assertFalse(j["valid"])
        self.assertEqual(j["worst_elements"][0]["element_id"], 2)
        self.assertFalse(j["worst_elements"][0]["valid"])
        self.assertGreater(j["worst_elements"][0]["min_corner_det"], 0.09)
        self.assertLess(j["worst_elements"][0]["min_jacobian_bound"], 0)
        self.assertIsNone(j["worst_elements"][0]["block"])  # an .inp has no block ids
        with open(html, encoding="utf-8") as f:
            s = parse(f.read())
        self.assertEqual(s.verdict, "invalid")
        self.assertEqual(s.worst_rows, 2)
        # The text output says it too.
        p = femesh("quality", inp, check=True)
        self.assertIn("INVALID", p.stdout)
        self.assertIn("not proven positive inside 1", p.stdout)

    def test_blocks_of_a_femesh_vtu_are_reported(self):
        surface = os.path.join(DATA, "surfaces", "phalanx_index_proximal.vtp")
        if not os.path.exists(surface):
            self.skipTest(f"shared data absent: {surface}")
        vtu = os.path.join(self.dir, "m.vtu")
        inp = os.path.join(self.dir, "m.inp")
        femesh("mesh", surface, "--scale", "1000", "--divisions", "6,6,20", "-o", vtu, "-o", inp,
               "-q", check=True)
        html = os.path.join(self.dir, "m.html")
        j = json.loads(femesh("quality", vtu, "--json", "--report", html, check=True).stdout)
        self.assertEqual(j["mesh"]["hexes"], 720)
        self.assertTrue(all(w["block"] == 0 for w in j["worst_elements"]))  # one block
        # The same mesh from the .inp: the same elements, ids and figures, no blocks.
        k = json.loads(femesh("quality", inp, "--json", check=True).stdout)
        self.assertEqual([w["element_id"] for w in k["worst_elements"]],
                         [w["element_id"] for w in j["worst_elements"]])
        self.assertTrue(all(w["block"] is None for w in k["worst_elements"]))
        for name, m in j["quality"]["metrics"].items():
            self.assertAlmostEqual(m["min"], k["quality"]["metrics"][name]["min"], places=6,
                                   msg=name)
        with open(html, encoding="utf-8") as f:
            self.assertIn("the building block it belongs to", f.read())

    def test_bad_input_is_one_line_naming_the_file(self):
        missing = os.path.join(self.dir, "missing.vtu")
        corrupt = os.path.join(self.dir, "corrupt.vtu")
        with open(corrupt, "w") as f:
            f.write("<VTKFile> this is not a mesh\n")
        for mesh, name in ((missing, "missing.vtu"), (corrupt, "corrupt.vtu")):
            html = os.path.join(self.dir, "r.html")
            p = femesh("quality", mesh, "--report", html)
            self.assertNotEqual(p.returncode, 0)
            lines = p.stderr.strip().splitlines()
            self.assertEqual(len(lines), 1, p.stderr)
            self.assertIn(name, lines[0])
            self.assertFalse(os.path.exists(html))

    def test_unwritable_report_fails_before_the_work(self):
        mesh = self.finger()
        html = os.path.join(self.dir, "no-such-dir", "r.html")
        p = femesh("quality", mesh, "--report", html)
        self.assertNotEqual(p.returncode, 0)
        lines = p.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, p.stderr)
        self.assertIn("r.html", lines[0])
        self.assertEqual(p.stdout, "")
        self.assertEqual(os.listdir(self.dir), [])


if __name__ == "__main__":
    cli_support.main(globals())
