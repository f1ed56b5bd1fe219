#!/usr/bin/python3
"""Every documented error of the module raises femesh.Error with the library's message.

femesh.Error is a ValueError; its str() is the one line the CLI prints after
"femesh: error: " for the same mistake (compared with the CLI where the CLI
has the same mistake), and .where / .reason are its two halves.
"""
import json
import os

import numpy as np

import femesh
import python_support
from python_support import cli_error, femesh as run_cli


def cli_reason(*args):
    """The reason of a CLI error, without its place: the CLI names a flag
    ("--divisions") where Python names the keyword ("divisions")."""
    return cli_error(*args).split(": ", 1)[1]


def read_text(path):
    with open(path) as f:
        return f.read()


class Errors(python_support.TempDirCase):
    def raises(self, fn, *args, where=None, contains=(), **kwargs):
        with self.assertRaises(femesh.Error) as c:
            fn(*args, **kwargs)
        e = c.exception
        self.assertIsInstance(e, ValueError)
        msg = str(e)
        self.assertNotIn("\n", msg)
        if where is not None:
            self.assertEqual(e.where, where, msg)
            self.assertEqual(msg, f"{e.where}: {e.reason}")
        for part in contains:
            self.assertIn(part, msg)
        return msg

    def sample(self):
        run_cli("demo", "-o", "demo")
        return os.path.join("demo", "sample_phalanx.stl")

    # ---- surfaces ---------------------------------------------------------
    def test_missing_surface_file(self):
        msg = self.raises(femesh.read_surface, "missing.stl", where="missing.stl")
        self.assertEqual(msg, cli_error("info", "missing.stl"))
        self.raises(femesh.mesh, "missing.stl", where="missing.stl")

    def test_unknown_surface_extension(self):
        with open("bone.xyz", "w") as f:
            f.write("1 2 3\n")
        msg = self.raises(femesh.read_surface, "bone.xyz", where="bone.xyz", contains=(".stl", ".vtp"))
        self.assertEqual(msg, cli_error("info", "bone.xyz"))

    def test_truncated_binary_stl(self):
        stl = self.sample()
        with open(stl, "rb") as f:
            data = f.read()
        with open("cut.stl", "wb") as f:
            f.write(data[: len(data) - 7])
        msg = self.raises(femesh.read_surface, "cut.stl", where="cut.stl")
        self.assertEqual(msg, cli_error("info", "cut.stl"))

    def test_bad_scale(self):
        stl = self.sample()
        msg = self.raises(femesh.read_surface, stl, scale=-1, where="--scale")
        self.assertEqual(msg, cli_error("mesh", stl, "--scale", "-1", "-o", "x.vtu"))

    def test_bad_surface_arrays(self):
        self.raises(femesh.Surface, np.zeros((3, 2)), np.zeros((1, 3)), where="points")
        self.raises(femesh.Surface, np.zeros((3, 3)), [[0, 1, 3]], where="triangles",
                    contains=("point 3",))
        self.raises(femesh.Surface, [[0, 0, float("nan")]] * 3, [[0, 1, 2]], where="points")

    # ---- meshing ----------------------------------------------------------
    def test_unknown_option_lists_the_valid_names(self):
        s = femesh.sample_phalanx()
        msg = self.raises(femesh.mesh, s, smoth=3, where="smoth",
                          contains=("unknown meshing option",))
        for name in ("smooth", "interior", "interior_smooth", "untangle", "guarded_smooth",
                     "optimize", "boundary_layer"):
            self.assertIn(name, msg)

    def test_bad_option_values(self):
        s = femesh.sample_phalanx()
        self.raises(femesh.mesh, s, smooth=-1, where="smooth", contains=("integer",))
        self.raises(femesh.mesh, s, optimize="yes", where="optimize")
        self.raises(femesh.mesh, s, interior="magic", where="interior", contains=("elliptic",))

    def test_sizes(self):
        stl = self.sample()
        self.raises(femesh.mesh, stl, element_size=1, divisions=4, where="element_size")
        e = self.raises(femesh.mesh, stl, divisions=0, where="divisions")
        self.assertEqual(e.split(": ", 1)[1],
                         cli_reason("mesh", stl, "--divisions", "0", "-o", "x.vtu"))
        e = self.raises(femesh.mesh, stl, divisions=(4, 4), where="divisions")
        self.assertEqual(e.split(": ", 1)[1],
                         cli_reason("mesh", stl, "--divisions", "4,4", "-o", "x.vtu"))
        e = self.raises(femesh.mesh, stl, element_size=-2, where="element_size")
        self.assertEqual(e.split(": ", 1)[1],
                         cli_reason("mesh", stl, "--element-size", "-2", "-o", "x.vtu"))
        e = self.raises(femesh.mesh, stl, element_size=0.01, max_elements=1000)
        self.assertEqual(e.split(": ", 1)[1],
                         cli_reason("mesh", stl, "--element-size", "0.01", "--max-elements",
                                    "1000", "-o", "x.vtu"))

    def test_method_alignment_ogrid(self):
        s = femesh.sample_phalanx()
        self.raises(femesh.mesh, s, method="tet", where="method", contains=("auto", "ogrid"))
        self.raises(femesh.mesh, s, alignment="diagonal", where="alignment",
                    contains=("tighter", "principal"))
        self.raises(femesh.mesh, s, ogrid_core=0.4, where="ogrid_core")
        self.raises(femesh.mesh, s, method="ogrid", ogrid_axis="q", where="ogrid_axis")

    def test_call_options(self):
        s = femesh.sample_phalanx()
        self.raises(femesh.mesh, s, progress=3, where="progress")
        self.raises(femesh.mesh, s, threads=0, where="threads")

    def test_write(self):
        m = femesh.mesh(femesh.sample_phalanx(), element_size=4)
        msg = self.raises(m.write, "mesh.obj", where="mesh.obj", contains=(".inp", ".vtu"))
        self.raises(m.write, "mesh.inp", element_type="C3D4", where="element_type")
        self.raises(m.write_skin, "skin.obj", where="skin.obj")
        self.raises(m.write, os.path.join("no", "such", "dir", "m.inp"))
        self.assertFalse(os.path.exists("mesh.obj"))
        # A mesh from arrays has no surface for mid-edge nodes.
        bare = femesh.HexMesh(m.points, m.hexes)
        self.raises(bare.write, "q.inp", element_type="C3D20", where="C3D20")

    def test_bad_mesh_arrays(self):
        self.raises(femesh.HexMesh, np.zeros((8, 3)), np.zeros((1, 6)), where="hexes")
        self.raises(femesh.HexMesh, np.zeros((8, 3)), [[0, 1, 2, 3, 4, 5, 6, 8]], where="hexes")

    def test_read_mesh(self):
        self.raises(femesh.read_mesh, "none.vtu", where="none.vtu")

    # ---- projects ---------------------------------------------------------
    def test_project_errors(self):
        stl = self.sample()
        msg = self.raises(femesh.Project.load, "none.femesh.json", where="none.femesh.json")
        self.assertEqual(msg, cli_error("project", "show", "none.femesh.json"))
        p = femesh.Project.new(stl, "p.femesh.json", element_size=4)
        p.save()
        before = read_text("p.femesh.json")
        msg = self.raises(p.edit, "split", block=7, axis="u")
        self.assertEqual(msg, cli_error("project", "edit", "p.femesh.json", "split", "7",
                                        "--axis", "u"))
        self.raises(p.edit, "split_block", block=0, axis=0, tt=1, contains=("tt", "valid"))
        self.raises(p.edit, "fold", block=0, contains=("move_vertex", "split_block"))
        msg = self.raises(p.undo, where="undo")
        self.assertEqual(msg, cli_error("project", "edit", "p.femesh.json", "undo"))
        self.raises(p.redo, where="redo")
        self.raises(p.undo, part="other", where="part", contains=("sample_phalanx",))
        with self.assertRaises(femesh.Error):
            p.meshing = {"smoth": 2}
        with self.assertRaises(femesh.Error):
            p.model = {"node_sets": [{"name": "a"}]}
        self.raises(p.write, "p.obj")
        p.save()
        self.assertEqual(read_text("p.femesh.json"), before, "failed edits changed the file")
        self.raises(femesh.Project.new, stl, "q.femesh.json", smoth=1, where="smoth",
                    contains=("valid",))
        self.raises(femesh.Project.new, stl, "q.femesh.json", ogrid_core=0.3, where="ogrid_core")
        fresh = femesh.Project.new(stl, element_size=4)
        self.raises(fresh.save, where="save")
        self.raises(fresh.build, where="build")
        self.raises(femesh.Project.new, femesh.sample_phalanx(), where="surface")

    # ---- materials --------------------------------------------------------
    def test_materials_errors(self):
        ct = python_support.data("ct", "example_ct.nii.gz")
        m = femesh.mesh(femesh.sample_phalanx(), element_size=4)
        self.raises(femesh.materials, m, "none.nii.gz", 0, 0.0008, where="none.nii.gz")
        self.raises(femesh.materials, m, ct, 0, 0.0008, colour="red", contains=("colour", "valid"))
        self.raises(femesh.materials, m, ct, 0, 0.0008, binning={"num_bins": 0},
                    contains=("num_bins",))
        # The sample lies at the origin, outside the CT's box: refused, naming both boxes.
        self.raises(femesh.materials, m, ct, 0, 0.0008, contains=("image",))


if __name__ == "__main__":
    python_support.main()
