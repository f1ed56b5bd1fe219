#!/usr/bin/python3
"""The femesh command line, run as a user runs it.

Bad input: each case must exit non-zero with exactly one line on stderr that
names the file or option, and leave no output (nor temporary) file behind.
Good input: --help of every command, info/mesh/quality/demo with --json.
"""
import json
import os
import struct
import tempfile
import unittest

import cli_support
from cli_support import SANITIZED, femesh

FEMESH = None
DATA = None



def write_ascii_stl(path, triangles):
    with open(path, "w") as f:
        f.write("solid t\n")
        for tri in triangles:
            f.write(" facet normal 0 0 1\n  outer loop\n")
            for v in tri:
                f.write("   vertex %s %s %s\n" % v)
            f.write("  endloop\n endfacet\n")
        f.write("endsolid t\n")


TETRA = [((0, 0, 0), (0, 1, 0), (1, 0, 0)), ((0, 0, 0), (1, 0, 0), (0, 0, 1)),
         ((0, 0, 0), (0, 0, 1), (0, 1, 0)), ((1, 0, 0), (0, 1, 0), (0, 0, 1))]


class BadInput(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name
        self.good = os.path.join(self.dir, "tetra.stl")
        write_ascii_stl(self.good, TETRA)

    def tearDown(self):
        self.tmp.cleanup()

    def assert_fails(self, args, names, out=None):
        before = set(os.listdir(self.dir))
        p = femesh(*args)
        self.assertNotEqual(p.returncode, 0, f"{args} should fail: {p.stdout}")
        lines = [l for l in p.stderr.splitlines() if l.strip()]
        self.assertEqual(len(lines), 1, f"{args}: expected one line on stderr, got {p.stderr!r}")
        self.assertIn(names, lines[0], f"{args}: the error should name {names}")
        self.assertTrue(lines[0].startswith("femesh: error: "), lines[0])
        if out is not None:
            self.assertFalse(os.path.exists(out), f"{args}: {out} must not be written")
        after = set(os.listdir(self.dir))
        self.assertEqual(after - before, set(), f"{args}: left files behind: {after - before}")

    def out(self, name="out.inp"):
        return os.path.join(self.dir, name)

    def test_missing_file(self):
        missing = os.path.join(self.dir, "missing.stl")
        self.assert_fails(["mesh", missing, "-o", self.out()], missing, self.out())
        self.assert_fails(["info", missing], missing)
        self.assert_fails(["quality", os.path.join(self.dir, "missing.vtu")], "missing.vtu")

    def test_unknown_extension(self):
        bad = os.path.join(self.dir, "bone.xyz")
        open(bad, "w").write("1 2 3\n")
        self.assert_fails(["mesh", bad, "-o", self.out()], bad, self.out())
        self.assert_fails(["mesh", self.good, "-o", self.out("out.doc")], "out.doc", self.out("out.doc"))

    def test_truncated_binary_stl(self):
        bad = os.path.join(self.dir, "truncated.stl")
        with open(bad, "wb") as f:
            f.write(b"binary".ljust(80, b" ") + struct.pack("<I", 100) + b"\0" * 120)
        self.assert_fails(["mesh", bad, "-o", self.out()], bad, self.out())

    def test_corrupt_binary_stl_count(self):
        bad = os.path.join(self.dir, "corrupt.stl")
        with open(bad, "wb") as f:
            f.write(b"binary".ljust(80, b" ") + struct.pack("<I", 4000000000))
            f.write(struct.pack("<12fH", *([0.0] * 12), 0) * 4)
        self.assert_fails(["mesh", bad, "-o", self.out()], bad, self.out())

    def test_nan_and_infinite_coordinates(self):
        for word in ("nan", "inf"):
            bad = os.path.join(self.dir, f"{word}.stl")
            tris = [list(t) for t in TETRA]
            tris[1][1] = (word, 0, 0)
            write_ascii_stl(bad, tris)
            self.assert_fails(["mesh", bad, "-o", self.out()], bad, self.out())
            os.remove(bad)

    def test_no_triangles(self):
        bad = os.path.join(self.dir, "empty.stl")
        open(bad, "w").write("solid empty\nendsolid empty\n")
        self.assert_fails(["mesh", bad, "-o", self.out()], bad, self.out())
        self.assert_fails(["info", bad], bad)

    def test_bad_divisions(self):
        for d in ("0", "-1", "2,3", "abc", "100000,100000,100000"):
            self.assert_fails(["mesh", self.good, "--divisions", d, "-o", self.out()], "--divisions"
                              if d != "100000,100000,100000" else "limit", self.out())
        self.assert_fails(["mesh", self.good, "--element-size", "-1", "-o", self.out()], "--element-size",
                          self.out())
        self.assert_fails(["mesh", self.good, "--element-size", "1e-7", "-o", self.out()], "--element-size",
                          self.out())

    def test_unwritable_output(self):
        out = "/nonexistent-dir/out.inp"
        self.assert_fails(["mesh", self.good, "-o", out], out)
        locked = os.path.join(self.dir, "locked")
        os.mkdir(locked, 0o500)
        if os.geteuid() != 0:  # root can write anywhere
            self.assert_fails(["mesh", self.good, "-o", os.path.join(locked, "o.inp")], "o.inp")

    def test_bad_scale(self):
        self.assert_fails(["mesh", self.good, "--scale", "0", "-o", self.out()], "--scale", self.out())


class GoodInput(unittest.TestCase):
    def test_help_of_every_command(self):
        for cmd in ([], ["mesh"], ["info"], ["quality"], ["demo"]):
            p = femesh(*cmd, "--help")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("--json" if cmd else "mesh", p.stdout)

    def test_demo_info_mesh_quality_json(self):
        with tempfile.TemporaryDirectory() as d:
            p = femesh("demo", "-o", d, "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            demo = json.loads(p.stdout)
            self.assertEqual(demo["quality"]["num_nonpositive_jacobian"], 0)
            for f in demo["outputs"]:
                self.assertTrue(os.path.getsize(f) > 0, f)
            stl = os.path.join(d, "sample_phalanx.stl")
            info = json.loads(femesh("info", stl, "--json").stdout)
            self.assertTrue(info["closed"])
            self.assertEqual(info["num_components"], 1)
            vtu = os.path.join(d, "m.vtu")
            inp = os.path.join(d, "m.inp")
            p = femesh("mesh", stl, "--divisions", "6,6,20", "-o", vtu, "-o", inp, "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            m = json.loads(p.stdout)
            # 6 x 6 x 20 hexes of the block, and the boundary layer: one per boundary quad.
            layer = 2 * (6 * 6 + 6 * 20 + 6 * 20)
            self.assertEqual(m["boundary_layer"]["hexes"], layer)
            self.assertEqual(m["mesh"]["hexes"], 720 + layer)
            self.assertEqual(m["block"]["divisions"], [6, 6, 20])
            self.assertIn(m["block"]["alignment"], ("axes", "principal"))
            # The default interior is elliptic; the other one is kept only when the
            # acceptance rule finds it better (here it can: the first try's worst
            # hex is near the 0.1 that starts the interior fallback).
            fb = m["interior_fallback"]
            if fb["kept"]:
                self.assertEqual(m["smoothing"]["elliptic_iterations"], 0)
                self.assertTrue(fb["invalid_after"] < fb["invalid_first"] or
                                fb["min_scaled_jacobian_after"] > fb["min_scaled_jacobian_first"])
            else:
                self.assertGreater(m["smoothing"]["elliptic_iterations"], 0)
            # The limit counts the boundary layer: one hex under the total is refused.
            over = femesh("mesh", stl, "--divisions", "6,6,20", "--max-elements",
                          str(720 + layer - 1), "-o", os.path.join(d, "x.vtu"))
            self.assertNotEqual(over.returncode, 0)
            self.assertIn("boundary layer", over.stderr)
            self.assertFalse(os.path.exists(os.path.join(d, "x.vtu")))
            self.assertIn("project", m["phases"])
            self.assertIn("boundary layer", m["phases"])
            self.assertLessEqual(m["fit"]["relative_surface_distance"], 1e-6)
            for f in (vtu, inp):
                q = json.loads(femesh("quality", f, "--json").stdout)
                self.assertEqual(q["mesh"]["hexes"], 720 + layer)
                self.assertAlmostEqual(q["quality"]["metrics"]["scaled_jacobian"]["min"],
                                       m["quality"]["metrics"]["scaled_jacobian"]["min"], places=6)
            p = femesh("mesh", stl, "--divisions", "6,6,20", "-o", vtu, "--no-boundary-layer",
                       "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertEqual(json.loads(p.stdout)["mesh"]["hexes"], 720)
            self.assertFalse(json.loads(p.stdout)["boundary_layer"]["inserted"])

    def test_ogrid_and_elliptic_interior(self):
        with tempfile.TemporaryDirectory() as d:
            femesh("demo", "-o", d, "--quiet")
            stl = os.path.join(d, "sample_phalanx.stl")
            out = os.path.join(d, "o.vtu")
            # Under the sanitizers a smaller box (the same stages, a third of the hexes).
            i, j, k = (4, 4, 14) if SANITIZED else (6, 6, 20)
            p = femesh("mesh", stl, "--divisions", f"{i},{j},{k}", "--ogrid", "--interior",
                       "elliptic", "--guarded-smooth", "2", "-o", out, "--json")
            m = json.loads(p.stdout)
            # Never silently invalid: invalid elements exit 4 (the mesh written).
            self.assertEqual(p.returncode, 4 if m["quality"]["num_invalid"] else 0, p.stderr)
            self.assertTrue(os.path.exists(out))
            self.assertEqual(m["method"]["name"], "ogrid")
            # The i x j x k core plus a layer of 6 blocks: more than the box alone.
            self.assertGreater(m["mesh"]["hexes"], i * j * k)
            self.assertGreater(m["smoothing"]["elliptic_iterations"], 0)
            self.assertEqual(m["guarded_smoothing"]["sweeps"], 2)
            self.assertGreaterEqual(m["guarded_smoothing"]["min_scaled_jacobian_after"],
                                    m["guarded_smoothing"]["min_scaled_jacobian_before"])
            for bad, where in ((["--ogrid-core", "1.5"], "--ogrid-core"), (["--ogrid-axis", "q"], "--ogrid-axis")):
                p = femesh("mesh", stl, "--ogrid", *bad, "-o", out)
                self.assertNotEqual(p.returncode, 0)
                self.assertIn(where, p.stderr)
            p = femesh("mesh", stl, "--interior", "magic", "-o", out)
            self.assertNotEqual(p.returncode, 0)
            self.assertIn("--interior", p.stderr)

    def test_optimize_quadratic_elements_and_skin(self):
        import meshio
        import numpy as np
        with tempfile.TemporaryDirectory() as d:
            femesh("demo", "-o", d, "--quiet")
            stl = os.path.join(d, "sample_phalanx.stl")
            inp, msh = os.path.join(d, "q.inp"), os.path.join(d, "q.msh")
            skin, shell = os.path.join(d, "skin.stl"), os.path.join(d, "skin.inp")
            p = femesh("mesh", stl, "--divisions", "5,5,12", "--element-type", "C3D20",
                       "-o", inp, "-o", msh, "--skin", skin, "--skin", shell, "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            m = json.loads(p.stdout)
            # The optimizer ran, reported, and left no invalid hex.
            self.assertTrue(m["optimize"]["ran"])
            self.assertEqual(m["optimize"]["invalid_after"], 0)
            self.assertEqual(m["quality"]["num_invalid"], 0)
            hexes = m["mesh"]["hexes"]
            q = meshio.read(inp)
            self.assertEqual(sum(len(c.data) for c in q.cells if c.type == "hexahedron20"), hexes)
            self.assertEqual(q.cells[0].data.shape[1], 20)
            g = meshio.read(msh)
            self.assertEqual(sum(len(c.data) for c in g.cells if c.type == "hexahedron20"), hexes)
            # The skin: a closed triangle surface, two triangles per boundary quad.
            s = meshio.read(skin)
            tris = np.concatenate([c.data for c in s.cells if c.type == "triangle"])
            # STL repeats points per triangle: weld them by position first.
            pts = {tuple(np.round(x, 6)) for x in s.points}
            self.assertEqual(len(tris) % 2, 0)
            self.assertEqual(len(pts) - len(tris) * 3 // 2 + len(tris), 2)  # Euler: genus 0
            with open(shell) as f:
                text = f.read()
            self.assertIn("TYPE=S4", text)
            block = text.split("TYPE=S4")[1].split("\n*")[0].strip().splitlines()[1:]
            self.assertEqual(len(block), len(tris) // 2)  # one S4 per boundary quad
            p = femesh("mesh", stl, "--element-type", "C3D27", "-o", inp)
            self.assertNotEqual(p.returncode, 0)
            self.assertIn("--element-type", p.stderr)
            p = femesh("mesh", stl, "--skin", os.path.join(d, "skin.obj"), "-o", inp)
            self.assertNotEqual(p.returncode, 0)
            self.assertIn("skin.obj", p.stderr)
            p = femesh("mesh", stl, "--divisions", "5,5,12", "--no-optimize", "-o", inp, "--json")
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertFalse(json.loads(p.stdout)["optimize"]["ran"])

    def test_open_surface_warns_naming_the_defect(self):
        surface = os.path.join(DATA, "surfaces", "phalanx_index_proximal_lowres_open.vtp")
        if not os.path.exists(surface):
            self.skipTest(f"shared data absent: {surface}")
        with tempfile.TemporaryDirectory() as d:
            p = femesh("mesh", surface, "--scale", "1000", "--method", "block", "-o",
                       os.path.join(d, "o.vtu"))
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("warning", p.stderr)
            self.assertIn("boundary edge", p.stderr)
            self.assertIn("block along the principal axes", p.stdout)
            self.assertNotIn("elements are invalid", p.stderr)
            self.assertNotIn("meshed again", p.stdout)
            if SANITIZED:
                # The fallback's second build of this surface took too long
                # under the sanitizers (the fallbacks run there in
                # test_ogrid_and_elliptic_interior, whose first build is
                # invalid); here only that --no-fallback leaves the first
                # build's invalid hexes and exits 4.
                self.assert_first_build_left_invalid_exits_4(surface, d)
                return
            # With the axis-aligned box and the harmonic interior (the
            # defaults until 2026-12-15) its first build leaves hexes invalid
            # at the hole's rim; the fallback's second build leaves none, and
            # the summary says so.
            old = ("--method", "block", "--axis-aligned", "--interior", "harmonic")
            p = femesh("mesh", surface, "--scale", "1000", *old, "-o", os.path.join(d, "o.vtu"))
            self.assertEqual(p.returncode, 0, p.stderr)
            self.assertIn("block along x, y, z", p.stdout)
            self.assertRegex(p.stdout, r"\d+ invalid, worst scaled Jacobian -?[\d.]+: meshed again "
                             r".*: 0 invalid, worst [\d.]+ \(kept\)")
            self.assertNotIn("elements are invalid", p.stderr)
            self.assert_first_build_left_invalid_exits_4(surface, d)

    def assert_first_build_left_invalid_exits_4(self, surface, d):
        old = ("--method", "block", "--axis-aligned", "--interior", "harmonic")
        p = femesh("mesh", surface, "--scale", "1000", *old, "--no-fallback", "--json", "-q",
                   "-o", os.path.join(d, "o.vtu"))
        # Left invalid: written for inspection, but never a success (exit status 4).
        self.assertEqual(p.returncode, 4, p.stderr)
        self.assertTrue(os.path.exists(os.path.join(d, "o.vtu")))
        j = json.loads(p.stdout)
        self.assertFalse(j["fallback"]["ran"])
        self.assertGreater(j["quality"]["num_invalid"], 0)
        self.assertIn("elements are invalid", p.stderr)

    def test_iafemesh_meshes_quality(self):
        mesh = os.path.join(DATA, "meshes", "iafemesh_finger_hex.vtk")
        if not os.path.exists(mesh):
            self.skipTest(f"shared data absent: {mesh}")
        q = json.loads(femesh("quality", mesh, "--json").stdout)
        self.assertEqual(q["mesh"]["hexes"], 980)
        self.assertEqual(q["quality"]["num_nonpositive_jacobian"], 4)
        self.assertFalse(q["valid"])


if __name__ == "__main__":
    cli_support.main(globals())
