"""`femesh batch`: a 7-subject cohort (6 real bones, 1 missing file) meshed two
at once; the summary, report and per-subject files; a rerun that skips
everything in under 2 s; a run killed in the middle and rerun, with no subject
meshed twice; manifest errors naming line and column (docs/batch.md)."""
import csv
import json
import os
import signal
import subprocess
import sys
import time
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cli_support  # noqa: E402
from cli_support import TempDirCase, femesh  # noqa: E402

FEMESH = DATA = None
COLUMNS = ["id", "status", "hexes", "invalid", "min_scaled_jacobian", "volume_ratio", "seconds",
           "message"]


def cohort_manifest(dir_, data):
    """6 bones (the 4 lunates of shared/data/cohort, the lunate and phalanx of
    shared/data/surfaces in metres) and one missing file, at small sizes."""
    data = os.path.abspath(data)
    c = os.path.join(data, "cohort")
    s = os.path.join(data, "surfaces")
    rows = [
        ("control1_right", os.path.join(c, "ControlSample1_R_Lunate.vtk"), 1, 1.6),
        ("control2_left", os.path.join(c, "ControlSample2_L_Lunate.vtk"), 1, 1.6),
        ("injury1_right", os.path.join(c, "InjurySample1_R_Lunate.vtk"), 1, 1.6),
        ("injury2_right", os.path.join(c, "InjurySample2_R_Lunate.vtk"), 1, 1.6),
        ("missing", os.path.join(dir_, "no_such_bone.stl"), 1, 1.6),
        ("opensim_lunate", os.path.join(s, "lunate.vtp"), 1000, 1.6),
        ("phalanx", os.path.join(s, "phalanx_index_proximal.vtp"), 1000, 2.5),
    ]
    path = os.path.join(dir_, "cohort.csv")
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["id", "surface", "scale", "element_size"])
        for r in rows:
            w.writerow(r)
    return path, [r[0] for r in rows]


def load_json(path):
    with open(path) as f:
        return json.load(f)


def read_text(path):
    with open(path) as f:
        return f.read()


def read_summary(out):
    with open(os.path.join(out, "summary.csv"), newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], rows[1:]


def done_counts(out):
    counts = {}
    with open(os.path.join(out, "batch.log")) as f:
        for line in f:
            parts = line.split()
            if parts and parts[0] == "done" and parts[2] != "failed":
                counts[parts[1]] = counts.get(parts[1], 0) + 1
    return counts


def inp_counts(path):
    """Number of C3D8 elements and the names of node sets in an .inp."""
    elements, in_elements, nsets = 0, False, []
    with open(path) as f:
        for line in f:
            if line.startswith("*"):
                u = line.upper()
                in_elements = u.startswith("*ELEMENT")
                if u.startswith("*NSET"):
                    nsets.append(line.split("=")[1].split(",")[0].strip())
            elif in_elements and line.strip():
                elements += 1
    return elements, nsets


class BatchCohort(TempDirCase):
    def setUp(self):
        super().setUp()
        if not os.path.isdir(os.path.join(DATA, "cohort")):
            self.skipTest(f"{DATA}/cohort is absent")

    def run_batch(self, manifest, out, *extra, timeout=900):
        return femesh("batch", manifest, "-o", out, "--jobs", 2, *extra, timeout=timeout)

    def test_cohort_rerun_and_outputs(self):
        manifest, ids = cohort_manifest(self.dir, DATA)
        out = self.path("out")
        p = self.run_batch(manifest, out)
        self.assertEqual(p.returncode, 1, p.stdout + p.stderr)  # one failed
        self.assertIn("missing", p.stderr)
        header, rows = read_summary(out)
        self.assertEqual(header, COLUMNS)
        self.assertEqual([r[0] for r in rows], ids)
        by_id = {r[0]: dict(zip(COLUMNS, r)) for r in rows}
        self.assertEqual(by_id["missing"]["status"], "failed")
        self.assertIn("no_such_bone.stl", by_id["missing"]["message"])
        for i in ids:
            if i == "missing":
                continue
            r = by_id[i]
            self.assertEqual(r["status"], "ok", r)
            self.assertEqual(int(r["invalid"]), 0)
            self.assertGreater(float(r["min_scaled_jacobian"]), 0)
            self.assertAlmostEqual(float(r["volume_ratio"]), 1.0, delta=0.1)
            d = os.path.join(out, i)
            for suffix in (".inp", ".vtu", ".femesh.json", ".json", ".svg", ".hash"):
                self.assertTrue(os.path.isfile(os.path.join(d, i + suffix)), i + suffix)
            elements, _ = inp_counts(os.path.join(d, i + ".inp"))
            self.assertEqual(elements, int(r["hexes"]))
            report = load_json(os.path.join(d, i + ".json"))
            self.assertEqual(report["status"], "ok")
            self.assertEqual(report["quality"]["num_invalid"], 0)
            project = load_json(os.path.join(d, i + ".femesh.json"))
            self.assertEqual(project["femesh_project_version"], 2)
        html = read_text(os.path.join(out, "report.html"))
        self.assertEqual(html.count('<svg class="thumbnail"'), 6)
        for i in ids:
            self.assertIn(i, html)
        self.assertNotIn("<script src", html)
        self.assertNotIn("http://", html.replace("http://www.w3.org", ""))
        # No leftover temporary files from atomic writes.
        for root, _, files in os.walk(out):
            for f in files:
                self.assertFalse(".tmp" in f, os.path.join(root, f))

        # A second run skips everything meshed and finishes in under 2 s.
        start = time.monotonic()
        p2 = self.run_batch(manifest, out)
        elapsed = time.monotonic() - start
        self.assertEqual(p2.returncode, 1, p2.stderr)
        self.assertLess(elapsed, 2.0)
        header2, rows2 = read_summary(out)
        # Identical rows; the failed subject was tried again (its seconds differ).
        self.assertEqual([r for r in rows2 if r[0] != "missing"],
                         [r for r in rows if r[0] != "missing"])
        self.assertEqual([r[:6] + r[7:] for r in rows2], [r[:6] + r[7:] for r in rows])
        self.assertEqual(done_counts(out), {i: 1 for i in ids if i != "missing"})

        # An input changed: only that subject is meshed again.
        with open(manifest) as f:
            text = f.read()
        with open(manifest, "w") as f:
            f.write(text.replace("phalanx,", "phalanx,", 1).replace(",1000,2.5", ",1000,3"))
        p3 = self.run_batch(manifest, out)
        self.assertEqual(p3.returncode, 1, p3.stderr)
        counts = done_counts(out)
        self.assertEqual(counts.pop("phalanx"), 2)
        self.assertEqual(counts, {i: 1 for i in ids if i not in ("missing", "phalanx")})

    def test_killed_and_rerun_meshes_nothing_twice(self):
        manifest, ids = cohort_manifest(self.dir, DATA)
        out = self.path("out")
        proc = subprocess.Popen([FEMESH, "batch", manifest, "-o", out, "--jobs", "2"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                start_new_session=True)
        try:
            deadline = time.monotonic() + 600
            while time.monotonic() < deadline and proc.poll() is None:
                done = [i for i in ids if os.path.exists(os.path.join(out, i, i + ".hash"))]
                if done:
                    break
                time.sleep(0.05)
            self.assertIsNone(proc.poll(), "the batch ended before it could be killed")
            os.killpg(proc.pid, signal.SIGKILL)  # the batch and its subject processes
        finally:
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=60)
        finished_first = {i for i in ids if os.path.exists(os.path.join(out, i, i + ".hash"))}
        self.assertLess(len(finished_first), 6)
        p = self.run_batch(manifest, out)
        self.assertEqual(p.returncode, 1, p.stderr)
        _, rows = read_summary(out)
        statuses = {r[0]: r[1] for r in rows}
        self.assertEqual(sum(s == "ok" for s in statuses.values()), 6, statuses)
        # Every subject completed exactly once over both runs.
        self.assertEqual(done_counts(out), {i: 1 for i in ids if i != "missing"})


class BatchTemplate(TempDirCase):
    def test_template_rows_are_refitted(self):
        c = os.path.join(os.path.abspath(DATA), "cohort")
        if not os.path.isdir(c):
            self.skipTest(f"{c} is absent")
        t = self.path("template.femesh.json")
        self.run_ok("project", "new", os.path.join(c, "ControlSample1_R_Lunate.vtk"),
                    "--element-size", "1.8", "-o", t)
        self.run_ok("project", "nset", t, "--name", "fixed", "--block-face", "0:u0")
        manifest = self.path("m.csv")
        with open(manifest, "w") as f:
            f.write("id,surface,template\n")
            f.write(f"injury1,{c}/InjurySample1_R_Lunate.vtk,template.femesh.json\n")
            f.write(f"phalanx,{os.path.abspath(DATA)}/surfaces/phalanx_index_proximal.vtp,"
                    "template.femesh.json\n")
        out = self.path("out")
        p = femesh("batch", manifest, "-o", out, "--quiet")
        self.assertEqual(p.returncode, 1, p.stderr)
        _, rows = read_summary(out)
        by_id = {r[0]: dict(zip(COLUMNS, r)) for r in rows}
        self.assertEqual(by_id["injury1"]["status"], "ok", by_id)
        # A different bone (its size does not matter: the similarity scales): refused.
        self.assertEqual(by_id["phalanx"]["status"], "failed")
        self.assertIn("does not fit the template", by_id["phalanx"]["message"])
        report = load_json(os.path.join(out, "injury1", "injury1.json"))
        self.assertLess(report["refit"]["residual"]["mean"],
                        0.03 * report["refit"]["surface_size"])
        _, nsets = inp_counts(os.path.join(out, "injury1", "injury1.inp"))
        self.assertTrue(any(n.endswith("_fixed") for n in nsets), nsets)
        project = load_json(os.path.join(out, "injury1", "injury1.femesh.json"))
        self.assertTrue(any("re-fitted" in n for n in project["notes"]), project["notes"])


class BatchManifestErrors(TempDirCase):
    def write(self, text):
        path = self.path("m.csv")
        with open(path, "w") as f:
            f.write(text)
        return path

    def expect_error(self, text, *fragments):
        path = self.write(text)
        p = femesh("batch", path, "-o", self.path("out"))
        self.assertEqual(p.returncode, 1)
        self.assertEqual(len(p.stderr.strip().splitlines()), 1, p.stderr)
        for frag in fragments:
            self.assertIn(frag, p.stderr)
        self.assertFalse(os.path.exists(self.path("out/summary.csv")))

    def test_bad_scale_names_line_and_column(self):
        self.expect_error("id,surface,scale\na,a.stl,1\nb,b.stl,abc\n", "m.csv:3:9", "scale")

    def test_missing_column_unknown_column_and_duplicates(self):
        self.expect_error("id,scale\na,1\n", "m.csv:1", "surface")
        self.expect_error("id,surface,colour\na,a.stl,red\n", "m.csv:1:12", "colour")
        self.expect_error("id,surface\na,a.stl\na,b.stl\n", "m.csv:3:1", "repeats line 2")
        self.expect_error("id,surface\n../x,a.stl\n", "m.csv:2:1", "not valid")
        self.expect_error('id,surface\na,"a.stl\n', "m.csv:2:3", "not closed")
        self.expect_error("id,surface\na,a.stl,3\n", "m.csv:2:9", "3 fields")

    def test_quoted_fields(self):
        stl = self.path("a, b.stl")
        with open(stl, "w") as f:
            f.write("solid x\nendsolid x\n")
        path = self.write('id,surface\n"odd",' + '"a, b.stl"\n')
        p = femesh("batch", path, "-o", self.path("out"), "--quiet")
        self.assertEqual(p.returncode, 1)  # an empty surface fails, but the path was parsed
        _, rows = read_summary(self.path("out"))
        self.assertEqual(rows[0][0], "odd")
        self.assertEqual(rows[0][1], "failed")
        self.assertIn("a, b.stl", rows[0][7])


if __name__ == "__main__":
    cli_support.main(globals())
