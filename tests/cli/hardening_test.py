"""Issue 20 as a careless user meets it: outputs that are inputs (or each
other) refused before any work, option values that used to be silently
misread, and a flat surface's message. Each case checks the exit status, a
one-line message naming the file or option, and that no input changed."""
import os
import struct

import cli_support
from cli_support import TempDirCase, femesh, read_bytes


def cube_stl(path, size=10.0):
    """A closed cube [0, size]^3 as a binary STL of 12 outward triangles."""
    p = [(x, y, z) for z in (0, size) for y in (0, size) for x in (0, size)]
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    tris = [t for q in quads for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]
    with open(path, "wb") as f:
        f.write(b"\0" * 80 + struct.pack("<I", len(tris)))
        for t in tris:
            f.write(struct.pack("<3f", 0, 0, 0))
            for i in t:
                f.write(struct.pack("<3f", *p[i]))
            f.write(b"\0\0")


class OutputsAreNeverInputs(TempDirCase):
    def setUp(self):
        super().setUp()
        self.stl = self.path("s.stl")
        cube_stl(self.stl)
        self.before = read_bytes(self.stl)

    def refused(self, *args, names):
        p = femesh(*args)
        self.assertNotEqual(p.returncode, 0, f"{args} succeeded")
        lines = p.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, p.stderr)
        self.assertIn(names, lines[0])
        self.assertIn("same file", lines[0])
        return lines[0]

    def test_skin_over_the_surface(self):
        self.refused("mesh", self.stl, "-o", self.path("x.inp"), "--skin", self.stl,
                     "--divisions", "2", names="s.stl")
        self.assertEqual(read_bytes(self.stl), self.before)
        self.assertFalse(os.path.exists(self.path("x.inp")))  # nothing written, no work done

    def test_output_over_the_surface_through_a_link(self):
        os.symlink(self.stl, self.path("alias.inp"))
        self.refused("mesh", self.stl, "-o", self.path("alias.inp"), "--divisions", "2",
                     names="alias.inp")
        os.link(self.stl, self.path("hard.vtu"))
        self.refused("mesh", self.stl, "-o", self.path("hard.vtu"), "--divisions", "2",
                     names="hard.vtu")
        self.assertEqual(read_bytes(self.stl), self.before)

    def test_skin_over_the_mesh_output(self):
        msg = self.refused("mesh", self.stl, "-o", self.path("sk.inp"), "--skin",
                           os.path.join(self.dir, ".", "sk.inp"), "--divisions", "2",
                           names="sk.inp")
        self.assertIn("-o", msg)
        self.assertFalse(os.path.exists(self.path("sk.inp")))

    def test_quality_report_over_the_mesh(self):
        vtu = self.path("q.vtu")
        self.run_ok("mesh", self.stl, "-o", vtu, "--divisions", "2")
        mesh = read_bytes(vtu)
        self.refused("quality", vtu, "--report", vtu, names="q.vtu")
        self.assertEqual(read_bytes(vtu), mesh)

    def test_project_new_over_its_surface_even_with_force(self):
        self.refused("project", "new", self.stl, "-o", self.stl, "--force", names="s.stl")
        self.assertEqual(read_bytes(self.stl), self.before)

    def test_project_build_over_its_surface_or_itself(self):
        project = self.path("p.femesh.json")
        self.run_ok("project", "new", self.stl, "--divisions", "2", "-o", project)
        saved = read_bytes(project)
        self.refused("project", "build", project, "-o", project + ".inp", "-o",
                     project + ".inp", names="p.femesh.json.inp")
        os.symlink(self.stl, self.path("bone.inp"))
        self.refused("project", "build", project, "-o", self.path("bone.inp"), names="bone.inp")
        self.assertEqual(read_bytes(self.stl), self.before)
        self.assertEqual(read_bytes(project), saved)

    def test_distinct_outputs_still_work(self):
        self.run_ok("mesh", self.stl, "-o", self.path("a.inp"), "-o", self.path("a.vtu"),
                    "--skin", self.path("a.stl"), "--divisions", "2")
        for name in ("a.inp", "a.vtu", "a.stl"):
            self.assertTrue(os.path.getsize(self.path(name)) > 0)


class OptionValues(TempDirCase):
    def setUp(self):
        super().setUp()
        self.stl = self.path("s.stl")
        cube_stl(self.stl)

    def test_element_size_zero_is_refused_not_the_default(self):
        p = femesh("mesh", self.stl, "-o", self.path("x.inp"), "--element-size", "0")
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("--element-size", p.stderr)
        self.assertFalse(os.path.exists(self.path("x.inp")))

    def test_max_elements_negative_refused_and_exponent_accepted(self):
        for bad in ("-1", "0", "1.5", "lots"):
            p = femesh("mesh", self.stl, "-o", self.path("x.inp"), "--max-elements", bad)
            self.assertNotEqual(p.returncode, 0, bad)
            self.assertIn("--max-elements", p.stderr, bad)
        self.run_ok("mesh", self.stl, "-o", self.path("x.inp"), "--divisions", "2",
                    "--max-elements", "2e7")
        # The limit is the number given: 2e1 hexes is too few for 3x3x3 (plus the layer).
        p = femesh("mesh", self.stl, "-o", self.path("y.inp"), "--divisions", "3",
                   "--max-elements", "2e1")
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("over the limit of 20", p.stderr)

    def test_project_build_names_no_flag_it_lacks(self):
        project = self.path("p.femesh.json")
        self.run_ok("project", "new", self.stl, "--divisions", "2", "-o", project)
        self.run_ok("project", "edit", project, "divisions", "--all", "--count", "300")
        p = femesh("project", "build", project, "-o", self.path("p.inp"))
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("over the limit", p.stderr)
        self.assertIn("coarsen the seeds", p.stderr)
        self.assertNotIn("use --max-elements to raise it", p.stderr)

    def test_a_single_triangle_is_refused_as_flat(self):
        tri = self.path("tri.stl")
        with open(tri, "wb") as f:
            f.write(b"\0" * 80 + struct.pack("<I", 1) + struct.pack("<12f", 0, 0, 1, 0, 0, 0,
                                                                    1, 0, 0, 0, 1, 0) + b"\0\0")
        p = femesh("mesh", tri, "-o", self.path("x.inp"))
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("flat", p.stderr)
        self.assertNotIn("--element-size", p.stderr)

    def test_a_fifo_input_is_refused_at_once(self):
        fifo = self.path("pipe.stl")
        os.mkfifo(fifo)
        p = femesh("info", fifo, timeout=20)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("not a regular file", p.stderr)

    def test_a_tiny_surface_is_refused_with_scale_advice(self):
        p = femesh("mesh", self.stl, "--scale", "1e-30", "-o", self.path("x.inp"))
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("--scale", p.stderr)
        self.assertFalse(os.path.exists(self.path("x.inp")))

    def test_a_tiny_mesh_is_refused_not_reported_valid(self):
        corners = [(x, y, z) for z in (0, 1) for y in (0, 1) for x in (0, 1)]

        def unit_hex_vtu(path, scale):
            points = " ".join("%g" % (c * scale) for p in corners for c in p)
            with open(path, "w") as f:
                f.write('<?xml version="1.0"?>\n<VTKFile type="UnstructuredGrid" version="0.1">\n'
                        '<UnstructuredGrid><Piece NumberOfPoints="8" NumberOfCells="1">\n'
                        '<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">'
                        + points + '</DataArray></Points>\n<Cells>\n'
                        '<DataArray type="Int64" Name="connectivity" format="ascii">'
                        '0 1 3 2 4 5 7 6</DataArray>\n'
                        '<DataArray type="Int64" Name="offsets" format="ascii">8</DataArray>\n'
                        '<DataArray type="UInt8" Name="types" format="ascii">12</DataArray>\n'
                        '</Cells></Piece></UnstructuredGrid></VTKFile>\n')

        tiny = self.path("tiny.vtu")
        unit_hex_vtu(tiny, 1e-30)
        p = femesh("quality", tiny)
        self.assertNotEqual(p.returncode, 0, p.stdout)
        self.assertIn("span", p.stderr)
        unit = self.path("unit.vtu")
        unit_hex_vtu(unit, 1.0)
        self.run_ok("quality", unit)

if __name__ == "__main__":
    cli_support.main(globals())
