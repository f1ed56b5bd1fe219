#!/usr/bin/python3
"""femesh.Project: new, edit, undo, redo, save and build match `femesh project`.

The same steps through the CLI and through Project must leave the same
project file (parsed JSON compared whole: structures, seeds, history), the
same `project show --json` description, and the same mesh, bit for bit
(points and hexes from the CLI's .vtu by meshio; the .inp text up to the
heading, which names the project file).
"""
import json
import os

import meshio
import numpy as np

import femesh
import python_support
from python_support import femesh as run_cli


def read_json(path):
    with open(path) as f:
        return json.load(f)


def read_text(path):
    with open(path) as f:
        return f.read()


class ProjectLikeCli(python_support.TempDirCase):
    def setUp(self):
        super().setUp()
        run_cli("demo", "-o", "demo")
        self.stl = os.path.join("demo", "sample_phalanx.stl")

    def show(self, path):
        j = json.loads(run_cli("project", "show", path, "--json").stdout)
        del j["command"], j["project"]
        return j

    def test_edit_undo_redo_build(self):
        cli = "cli.femesh.json"
        run_cli("project", "new", self.stl, "-o", cli, "--element-size", "3")
        run_cli("project", "edit", cli, "split", "0", "--axis", "v", "--t", "0.33")
        run_cli("project", "edit", cli, "move-vertex", "0", "--by", "0.5,0,0")
        run_cli("project", "edit", cli, "undo")
        run_cli("project", "edit", cli, "divisions", "--block", "0", "--axis", "u", "--count", "9")
        run_cli("project", "edit", cli, "undo")
        run_cli("project", "edit", cli, "redo")

        p = femesh.Project.new(self.stl, "py.femesh.json", element_size=3)
        p.edit("split", block=0, axis="v", t=0.33)
        p.edit("move-vertex", vertex=0, by=(0.5, 0, 0))
        p.undo()
        p.edit("set_divisions", block=0, axis="u", count=9)
        p.undo()
        p.redo()
        p.save()
        self.assertEqual(read_json("py.femesh.json"), read_json(cli))
        self.assertEqual(p.describe(), self.show(cli))
        self.assertEqual(p.parts, ["sample_phalanx"])
        h = p.history()
        self.assertEqual(h["cursor"], 2)
        self.assertEqual(len(h["states"]), 3)

        run_cli("project", "build", cli, "-o", "cli.vtu", "-o", "cli.inp")
        m = p.build(threads=1)
        got = meshio.read("cli.vtu")
        self.assertTrue(np.array_equal(m.points, got.points), "node coordinates differ")
        self.assertTrue(np.array_equal(m.hexes, got.cells_dict["hexahedron"]), "hexes differ")
        self.assertEqual(len(set(m.hex_block.tolist())), 2)  # the split: two blocks
        self.assertEqual(m.quality()["summary"]["num_invalid"], 0)
        m.write("py.inp")
        self.assertEqual(read_text("py.inp").replace("py.femesh.json", "cli.femesh.json"),
                         read_text("cli.inp"))
        p.write("py_export.inp")
        self.assertEqual(read_text("py_export.inp").replace("py.femesh.json", "cli.femesh.json"),
                         read_text("cli.inp"))

    def test_load_edit_like_cli_then_save_elsewhere(self):
        cli = "cli.femesh.json"
        run_cli("project", "new", self.stl, "-o", cli, "--divisions", "6,3,3")
        p = femesh.Project.load(cli)
        p.edit("extrude", block=0, side=1, distance=4.0)
        p.edit("ogrid", blocks=[0], core=0.4)
        os.makedirs("sub")
        p.save(os.path.join("sub", "moved.femesh.json"))
        run_cli("project", "edit", cli, "extrude", "0", "1", "4.0")
        run_cli("project", "edit", cli, "ogrid", "--blocks", "0", "--core", "0.4")
        moved = read_json(os.path.join("sub", "moved.femesh.json"))
        # The surface path follows the file: relative to sub/.
        self.assertEqual(moved["parts"][0]["surface"], os.path.join("..", "demo", "sample_phalanx.stl"))
        moved["parts"][0]["surface"] = read_json(cli)["parts"][0]["surface"]
        self.assertEqual(moved, read_json(cli))
        again = femesh.Project.load(os.path.join("sub", "moved.femesh.json"))
        self.assertEqual(again.describe()["blocks"], self.show(cli)["blocks"])

    def test_meshing_options_and_gestures(self):
        p = femesh.Project.new(femesh.read_surface(self.stl), "g.femesh.json", divisions=4)
        p.meshing = {"smooth": 10, "boundary_layer": False}
        self.assertEqual(p.meshing, {"smooth": 10, "boundary_layer": False})
        for k in range(3):
            p.edit("move-vertex", vertex=0, by=(0.1, 0, 0), gesture="drag")
        self.assertEqual(p.history()["cursor"], 1)  # one gesture: one step
        p.undo()
        self.assertEqual(p.history()["cursor"], 0)
        m = p.build()
        self.assertEqual(len(m.hexes), 4 * 4 * 4)  # no boundary layer


if __name__ == "__main__":
    python_support.main()
