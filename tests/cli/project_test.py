#!/usr/bin/python3
"""femesh project new|edit|show|build, run as a user runs them.

A failed edit must exit non-zero with one line on stderr naming the item and
leave the project file byte-identical; undo must restore what show printed
before the edit; the shared phalanx in three blocks along its long axis must
mesh without invalid elements; IA-FEMesh's 28 blocks give 13 024 hexes.
Cases needing ../shared/data are skipped with a message when it is absent.
"""
import json
import math
import os

import cli_support
from cli_support import femesh, read_bytes

FEMESH = None
DATA = None




# A unit cube project written by hand (the schema of docs/project_file.md).
def cube_project(surface=None):
    corners = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0),
               (0, 0, 1), (1, 0, 1), (1, 1, 1), (0, 1, 1)]
    edges = [(0, 1), (3, 2), (4, 5), (7, 6), (0, 3), (1, 2), (4, 7), (5, 6),
             (0, 4), (1, 5), (3, 7), (2, 6)]
    seeds = [{"edge": sorted(e), "divisions": 2} for e in edges]
    seeds.sort(key=lambda s: s["edge"])
    return {"femesh_project_version": 1, "surface": surface, "scale": 1.0,
            "blocks": {"vertices": [{"id": i, "position": list(c)} for i, c in enumerate(corners)],
                       "blocks": [{"id": 0, "vertices": list(range(8))}],
                       "seeds": seeds}}


class ProjectCase(cli_support.TempDirCase):
    def show(self, project):
        return json.loads(self.run_ok("project", "show", project, "--json").stdout)

    def assert_fails(self, args, names, unchanged=None):
        before = read_bytes(unchanged) if unchanged else None
        p = femesh(*args)
        self.assertNotEqual(p.returncode, 0, f"{args} should fail: {p.stdout}")
        lines = [l for l in p.stderr.splitlines() if l.strip()]
        self.assertEqual(len(lines), 1, f"{args}: expected one line on stderr, got {p.stderr!r}")
        self.assertTrue(lines[0].startswith("femesh: error: "), lines[0])
        self.assertIn(names, lines[0], f"{args}: the error should name {names}")
        if unchanged:
            self.assertEqual(read_bytes(unchanged), before, f"{args}: {unchanged} changed")

    def write_cube(self, name="cube.femesh.json", surface=None):
        path = self.path(name)
        with open(path, "w") as f:
            json.dump(cube_project(surface), f)
        return path


class Help(ProjectCase):
    def test_every_subcommand_has_help(self):
        for sub in [["new"], ["show"], ["build"], ["edit"]] + [
                ["edit", "x.femesh.json", v] for v in
                ["move-vertex", "move-edge", "move-face", "lock", "unlock", "split", "extrude",
                 "delete", "mirror", "divisions", "grading", "json", "undo", "redo"]]:
            p = femesh("project", *sub, "--help")
            self.assertEqual(p.returncode, 0, f"{sub}: {p.stderr}")
            self.assertIn("--json", p.stdout, sub)


class Edits(ProjectCase):
    """On a hand-written cube: needs no shared data."""

    def test_every_verb_applies_and_undoes(self):
        project = self.write_cube()
        verbs = [["move-vertex", "6", "--by", "0.1,0,0"], ["move-vertex", "6", "--to", "1,1,1"],
                 ["move-edge", "4", "5", "--by", "0,0,0.1"], ["move-face", "0", "5", "--by", "0,0,0.1"],
                 ["lock", "0"], ["unlock", "0"], ["split", "0", "--axis", "u"],
                 ["split", "0", "--edge", "0,4", "--t", "0.25"], ["extrude", "0", "0", "0.5"],
                 ["divisions", "--all", "--count", "3"], ["divisions", "--edge", "0,3", "--size", "0.2"],
                 ["grading", "--block", "0", "--axis", "w", "--ratio", "2"],
                 ["json", '{"type": "set_divisions", "all": true, "count": 2}']]
        for verb in verbs:
            before = self.show(project)
            self.run_ok("project", "edit", project, *verb, "--json")
            after = self.show(project)
            self.run_ok("project", "edit", project, "undo")
            self.assertEqual(self.show(project)["blocks"], before["blocks"], verb)
            self.assertEqual(self.show(project)["vertices"], before["vertices"], verb)
            self.run_ok("project", "edit", project, "redo")
            redone = self.show(project)
            self.assertEqual(redone["blocks"], after["blocks"], verb)
            self.assertEqual(redone["chains"], after["chains"], verb)
        self.assertEqual(self.show(project)["history"]["cursor"], len(verbs))

    def test_mirror_and_delete(self):
        project = self.write_cube()
        self.run_ok("project", "edit", project, "mirror", "--plane", "x", "--offset", "0")
        s = self.show(project)
        self.assertEqual(len(s["blocks"]), 2)
        self.assertEqual(len(s["vertices"]), 12)  # 4 shared on the plane
        self.assertTrue(s["valid"])
        self.run_ok("project", "edit", project, "delete", "1")
        self.assertEqual(len(self.show(project)["blocks"]), 1)
        self.run_ok("project", "edit", project, "mirror", "--blocks", "0", "--point", "0,0,1",
                    "--normal", "0,0,1")
        self.assertEqual(len(self.show(project)["blocks"]), 2)

    def test_failed_edits_leave_the_file_byte_identical(self):
        project = self.write_cube()
        self.run_ok("project", "edit", project, "lock", "3")
        self.assert_fails(["project", "edit", project, "move-vertex", "3", "--by", "1,0,0"],
                          "vertex 3", project)
        self.assert_fails(["project", "edit", project, "split", "42", "--axis", "u"], "block 42",
                          project)
        self.assert_fails(["project", "edit", project, "frobnicate", "1"], "frobnicate", project)
        self.assert_fails(["project", "edit", project, "json", '{"type": "nope"}'], "nope", project)
        self.assert_fails(["project", "edit", project, "divisions", "--all", "--count", "0"],
                          "divisions", project)
        self.assert_fails(["project", "edit", project, "move-vertex", "1", "--by", "1,x,0"],
                          "--by", project)
        self.run_ok("project", "edit", project, "undo")
        self.assert_fails(["project", "edit", project, "undo"], "undo", project)
        self.run_ok("project", "edit", project, "redo")
        self.assert_fails(["project", "edit", project, "redo"], "redo", project)

    def test_build_without_surface(self):
        project = self.write_cube()
        out = self.path("cube.inp")
        j = json.loads(self.run_ok("project", "build", project, "-o", out, "--json").stdout)
        self.assertEqual(j["mesh"]["hexes"], 8)
        self.assertEqual(j["quality"]["num_nonpositive_jacobian"], 0)
        self.assertTrue(os.path.exists(out))

    def test_malformed_project_files(self):
        bad = self.path("bad.femesh.json")
        with open(bad, "w") as f:
            f.write("{not json")
        self.assert_fails(["project", "show", bad], "bad.femesh.json")
        self.assert_fails(["project", "edit", bad, "lock", "0"], "bad.femesh.json", bad)
        version = self.path("v.femesh.json")
        j = cube_project()
        j["femesh_project_version"] = 99
        with open(version, "w") as f:
            json.dump(j, f)
        self.assert_fails(["project", "show", version], "femesh_project_version")
        field = self.path("f.femesh.json")
        j = cube_project()
        j["blocks"]["vertices"][2]["position"] = [1, 2]
        with open(field, "w") as f:
            json.dump(j, f)
        self.assert_fails(["project", "show", field], "/blocks/vertices/2/position")
        missing = self.write_cube("m.femesh.json", surface="no_such_bone.vtp")
        self.assert_fails(["project", "build", missing, "-o", self.path("m.vtu")], "no_such_bone.vtp")
        self.assertFalse(os.path.exists(self.path("m.vtu")))
        options = self.path("o.femesh.json")
        j = cube_project()
        j["meshing"] = {"smoth": 3}
        with open(options, "w") as f:
            json.dump(j, f)
        self.assert_fails(["project", "build", options, "-o", self.path("o.vtu")], "meshing/smoth")


class SharedData(ProjectCase):
    def require(self, *parts):
        path = os.path.join(DATA, *parts)
        if not os.path.exists(path):
            self.skipTest(f"shared data absent: {path}")
        return path

    def test_phalanx_in_three_blocks(self):
        surface = self.require("surfaces", "phalanx_index_proximal.vtp")
        project = self.path("phalanx.femesh.json")
        self.run_ok("project", "new", surface, "-o", project, "--scale", "1000", "--oriented",
                    "--element-size", "1.5")
        s = self.show(project)
        self.assertEqual(len(s["blocks"]), 1)
        pos = {v["id"]: v["position"] for v in s["vertices"]}
        corners = s["blocks"][0]["vertices"]
        # Block axes u, v, w run from corner 0 to corners 1, 3, 4.
        lengths = [math.dist(pos[corners[0]], pos[corners[c]]) for c in (1, 3, 4)]
        axis = "uvw"[lengths.index(max(lengths))]
        self.run_ok("project", "edit", project, "split", "0", "--axis", axis, "--t", str(1 / 3))
        # Split the longer of the two halves in the middle.
        s = self.show(project)
        local = {"u": 1, "v": 3, "w": 4}[axis]
        longest = max(s["blocks"], key=lambda b: math.dist(pos_of(s, b, 0), pos_of(s, b, local)))
        before = read_bytes(project)
        shown = self.show(project)
        self.run_ok("project", "edit", project, "split", str(longest["id"]), "--axis", axis)
        s = self.show(project)
        self.assertEqual(len(s["blocks"]), 3)
        self.assertTrue(s["valid"], s["diagnostics"])
        # Undo / redo round trip.
        self.run_ok("project", "edit", project, "undo")
        undone = self.show(project)
        self.assertEqual({k: undone[k] for k in ("vertices", "blocks", "chains", "hexes")},
                         {k: shown[k] for k in ("vertices", "blocks", "chains", "hexes")})
        self.run_ok("project", "edit", project, "redo")
        self.assertEqual(self.show(project), s)
        self.assertNotEqual(read_bytes(project), before)
        out = self.path("x.vtu")
        j = json.loads(self.run_ok("project", "build", project, "-o", out, "--json").stdout)
        self.assertEqual(j["blocks"], 3)
        self.assertEqual(j["quality"]["num_nonpositive_jacobian"], 0, j["warnings"])
        self.assertGreater(j["mesh"]["surface_nodes"], 0)
        self.assertTrue(os.path.exists(out))

    def test_iafemesh_blocks_without_surface(self):
        blocks = self.require("blocks", "iafemesh_1P_4Box.vtk")
        project = self.path("ia.femesh.json")
        self.run_ok("project", "new", "--blocks", blocks, "-o", project)
        s = self.show(project)
        self.assertEqual(s["hexes"], 13024)
        self.assertIsNone(s["surface"])
        out = self.path("ia.inp")
        j = json.loads(self.run_ok("project", "build", project, "-o", out, "--json").stdout)
        self.assertEqual(j["mesh"]["hexes"], 13024)
        self.assertTrue(os.path.exists(out))

    def test_new_refuses_to_overwrite(self):
        blocks = self.require("blocks", "iafemesh_1P_4Box.vtk")
        project = self.path("ia.femesh.json")
        self.run_ok("project", "new", "--blocks", blocks, "-o", project)
        self.assert_fails(["project", "new", "--blocks", blocks, "-o", project], project, project)
        self.run_ok("project", "new", "--blocks", blocks, "-o", project, "--force")


def pos_of(show, block, corner):
    pos = {v["id"]: v["position"] for v in show["vertices"]}
    return pos[block["vertices"][corner]]


if __name__ == "__main__":
    cli_support.main(globals())
