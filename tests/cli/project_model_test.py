#!/usr/bin/python3
"""femesh project part|nset|elset|surface|material|section|bc|load|pressure|step
and project build of a complete model, run as a user runs them.

The phalanx (scale 1000) with its proximal end fixed and a pressure and a
force on its distal end is built to a CalculiX deck and solved by ccx: the
total reaction force on the fixed set balances the applied load (the
pressure's resultant computed here from the deck's nodes and faces, plus the
force) within 1e-6 relative. A two-part project (phalanx + lunate) solves with
each part's sets intact. Every bad input exits non-zero with one line on
stderr naming the item, and leaves the project file byte-identical.
Cases needing ../shared/data or ccx are skipped with a message.
"""
import json
import os
import re
import shutil
import subprocess

import cli_support
from cli_support import femesh, read_bytes

FEMESH = None
DATA = None

# Abaqus faces S1..S6 of a C3D8, corners 0-based, outward (model/element_faces.hpp).
FACE_CORNERS = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]




def parse_deck(path):
    """Nodes, elements, element sets and surfaces of a flat .inp deck."""
    nodes, elements, elsets, surfaces = {}, {}, {}, {}
    section, name = None, None
    with open(path) as f:
        lines = f.read().splitlines()
    i = 0
    while i < len(lines):
        line = lines[i].strip()
        i += 1
        if not line or line.startswith("**"):
            continue
        if line.startswith("*"):
            keyword = line.upper()
            section, name = None, None
            if keyword.startswith("*NODE") and not keyword.startswith("*NODE "):
                section = "node"
            elif keyword.startswith("*ELEMENT"):
                section = "element"
            elif keyword.startswith("*ELSET"):
                section = "elset"
                name = re.search(r"ELSET=([^,\s]+)", line, re.I).group(1).upper()
                generate = "GENERATE" in keyword
                elsets[name] = []
            elif keyword.startswith("*SURFACE"):
                section = "surface"
                name = re.search(r"NAME=([^,\s]+)", line, re.I).group(1).upper()
                surfaces[name] = []
            continue
        values = [v.strip() for v in line.split(",") if v.strip()]
        if section == "node":
            nodes[int(values[0])] = tuple(float(v) for v in values[1:4])
        elif section == "element":
            ids = [int(v) for v in values]
            elements[ids[0]] = ids[1:9]
        elif section == "elset":
            ids = [int(v) for v in values]
            if generate:
                elsets[name].extend(range(ids[0], ids[1] + 1, ids[2] if len(ids) > 2 else 1))
            else:
                elsets[name].extend(ids)
        elif section == "surface":
            surfaces[name].append((values[0].upper(), int(values[1].upper().lstrip("S"))))
    return nodes, elements, elsets, surfaces


def vector_area(nodes, element, face):
    """The outward vector area of a bilinear face: half the diagonals' cross product."""
    c = [nodes[element[k]] for k in FACE_CORNERS[face - 1]]
    d1 = [c[2][a] - c[0][a] for a in range(3)]
    d2 = [c[3][a] - c[1][a] for a in range(3)]
    return [0.5 * (d1[1] * d2[2] - d1[2] * d2[1]),
            0.5 * (d1[2] * d2[0] - d1[0] * d2[2]),
            0.5 * (d1[0] * d2[1] - d1[1] * d2[0])]


def pressure_resultant(deck, surface, pressure):
    """The force of a pressure on a surface (into the elements: -p * outward area)."""
    nodes, elements, elsets, surfaces = deck
    total = [0.0, 0.0, 0.0]
    for elset, face in surfaces[surface.upper()]:
        for e in elsets[elset]:
            a = vector_area(nodes, elements[e], face)
            for k in range(3):
                total[k] -= pressure * a[k]
    return total


def total_reactions(dat_path):
    """Every 'total force' block of a CalculiX .dat: set name -> (fx, fy, fz), last time."""
    totals = {}
    with open(dat_path) as f:
        lines = f.read().splitlines()
    for i, line in enumerate(lines):
        m = re.match(r"\s*total force \(fx,fy,fz\) for set (\S+)", line)
        if m:
            j = i + 1
            while not lines[j].strip():
                j += 1
            totals[m.group(1)] = [float(v) for v in lines[j].split()]
    return totals


class ModelCase(cli_support.TempDirCase):
    def surface(self, name):
        path = os.path.join(DATA, "surfaces", name)
        if not os.path.exists(path):
            self.skipTest(f"shared data {path} is absent")
        return path

    def require_ccx(self):
        if shutil.which("ccx") is None:
            self.skipTest("CalculiX (ccx) is not installed")

    def new_phalanx(self, name="p.femesh.json"):
        project = self.path(name)
        self.run_ok("project", "new", self.surface("phalanx_index_proximal.vtp"), "--scale",
                    "1000", "--oriented", "--element-size", "2", "-o", project)
        return project

    def end_faces(self, project, part_index=0):
        """The exterior faces at the two ends of the part's block's longest axis."""
        show = json.loads(self.run_ok("project", "show", project, "--json").stdout)
        if part_index > 0:
            return None
        pos = {v["id"]: v["position"] for v in show["vertices"]}
        corners = show["blocks"][0]["vertices"]
        # Axis u: corners 0->1, v: 0->3, w: 0->4 (blocks/hex_convention.hpp).
        lengths = [sum((pos[corners[k]][a] - pos[corners[0]][a]) ** 2 for a in range(3))
                   for k in (1, 3, 4)]
        axis = lengths.index(max(lengths))
        return f"0:{'uvw'[axis]}0", f"0:{'uvw'[axis]}1"

    def assert_fails(self, args, *expected, project=None):
        before = read_bytes(project) if project else None
        p = femesh(*args)
        self.assertNotEqual(p.returncode, 0, f"{args} succeeded")
        lines = p.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, f"{args}: {p.stderr}")
        for e in expected:
            self.assertIn(e, lines[0], f"{args}")
        if project:
            self.assertEqual(read_bytes(project), before, f"{args} changed the project")

    def solve(self, project, name):
        deck = self.path(name + ".inp")
        build = json.loads(self.run_ok("project", "build", project, "-o", deck, "--json").stdout)
        p = subprocess.run(["ccx", "-i", name], cwd=self.dir, capture_output=True, text=True,
                           timeout=300)
        self.assertEqual(p.returncode, 0, p.stdout[-2000:])
        self.assertNotIn("*ERROR", p.stdout)
        return build, parse_deck(deck), total_reactions(self.path(name + ".dat"))

    def test_phalanx_reactions_balance_the_load(self):
        self.require_ccx()
        project = self.new_phalanx()
        proximal, distal = self.end_faces(project)
        self.run_ok("project", "nset", project, "--name", "fixed", "--block-face", proximal)
        self.run_ok("project", "surface", project, "--name", "distal", "--block-face", distal)
        self.run_ok("project", "nset", project, "--name", "distal_nodes", "--block-face", distal)
        self.run_ok("project", "material", project, "--name", "bone", "--E", "17000", "--nu", "0.3")
        self.run_ok("project", "section", project, "--elset", "elements", "--material", "bone")
        self.run_ok("project", "bc", project, "--nset", "fixed", "--dofs", "1-3")
        self.run_ok("project", "step", project, "--name", "load")
        self.run_ok("project", "pressure", project, "--surface", "distal", "--value", "1.5")
        self.run_ok("project", "load", project, "--nset", "distal_nodes", "--force", "0", "0",
                    "-100", "--by-area")
        build, deck, totals = self.solve(project, "phalanx")
        part = build["parts"][0]["name"]
        for k, value in enumerate([0.0, 0.0, -100.0]):
            self.assertAlmostEqual(build["steps"][0]["total_nodal_force"][k], value, delta=1e-9)
        applied = pressure_resultant(deck, f"{part}_distal", 1.5)
        applied[2] -= 100.0
        reaction = totals[f"{part}_fixed".upper()]
        magnitude = sum(a * a for a in applied) ** 0.5
        self.assertGreater(magnitude, 50)
        for k in range(3):
            self.assertAlmostEqual(reaction[k] + applied[k], 0.0, delta=1e-6 * magnitude,
                                   msg=f"reaction {reaction} against load {applied}")

    def test_two_parts_solve_with_their_own_sets(self):
        self.require_ccx()
        project = self.new_phalanx("two.femesh.json")
        proximal, distal = self.end_faces(project)
        self.run_ok("project", "part", "add", project, "--name", "lunate", "--surface",
                    self.surface("lunate.vtp"), "--scale", "1000", "--element-size", "2")
        show = json.loads(self.run_ok("project", "show", project, "--json").stdout)
        first = show["parts"][0]["name"]
        self.assertEqual([p["name"] for p in show["parts"]], [first, "lunate"])
        # The same set names in both parts; the lunate's by box: its lowest slab.
        self.run_ok("project", "nset", project, "--name", "fixed", "--block-face", proximal)
        self.run_ok("project", "nset", project, "--name", "loaded", "--block-face", distal)
        self.run_ok("project", "nset", project, "--part", "lunate", "--name", "fixed",
                    "--block-face", "0:w0")
        self.run_ok("project", "nset", project, "--part", "lunate", "--name", "loaded",
                    "--block-face", "0:w1")
        self.run_ok("project", "material", project, "--name", "bone", "--E", "17000", "--nu", "0.3")
        self.run_ok("project", "bc", project, "--nset", "fixed")
        self.run_ok("project", "bc", project, "--part", "lunate", "--nset", "fixed")
        self.run_ok("project", "load", project, "--nset", "loaded", "--force", "10", "0", "0")
        self.run_ok("project", "load", project, "--part", "lunate", "--nset", "loaded",
                    "--force", "0", "-20", "0")
        build, deck, totals = self.solve(project, "two")
        parts = build["parts"]
        self.assertEqual(len(parts), 2)
        self.assertEqual(parts[1]["first_node"], parts[0]["nodes"] + 1)
        sets = {s["name"]: s["nodes"] for s in build["node_sets"]}
        for part in (first, "lunate"):
            for name in ("fixed", "loaded"):
                self.assertGreater(sets[f"{part}_{name}"], 0)
        # Each part's reaction balances its own load: the sets stayed in their parts.
        for part, load in ((first, [10, 0, 0]), ("lunate", [0, -20, 0])):
            reaction = totals[f"{part}_fixed".upper()]
            for k in range(3):
                self.assertAlmostEqual(reaction[k] + load[k], 0.0, delta=1e-6 * 20, msg=part)
        nodes = deck[0]
        self.assertEqual(len(nodes), parts[0]["nodes"] + parts[1]["nodes"])

    def test_bad_inputs_are_named_and_change_nothing(self):
        project = self.new_phalanx("bad.femesh.json")
        proximal, distal = self.end_faces(project)
        self.run_ok("project", "nset", project, "--name", "fixed", "--block-face", proximal)
        self.run_ok("project", "surface", project, "--name", "distal", "--block-face", distal)
        self.run_ok("project", "material", project, "--name", "bone", "--E", "17000", "--nu", "0.3")
        self.run_ok("project", "part", "add", project, "--name", "lunate", "--surface",
                    self.surface("lunate.vtp"), "--scale", "1000", "--element-size", "3")
        self.run_ok("project", "nset", project, "--part", "lunate", "--name", "top",
                    "--block-face", "0:w1")
        fails = [
            (["bc", "--nset", "fixd"], "unknown node set 'fixd'"),
            (["pressure", "--surface", "distl", "--value", "1"], "unknown surface 'distl'"),
            (["section", "--elset", "elements", "--material", "steel"], "unknown material 'steel'"),
            (["nset", "--name", "fixed", "--block-face", distal], "duplicate name"),
            (["material", "--name", "bone", "--E", "1", "--nu", "0.2"], "duplicate name"),
            (["nset", "--name", "far", "--box", "1e6", "1e6", "1e6", "2e6", "2e6", "2e6"],
             "node set 'far'", "empty selection"),
            (["nset", "--name", "far", "--sphere", "1e6", "0", "0", "1", "--surface-only"],
             "empty selection"),
            (["surface", "--name", "far", "--box", "1e6", "1e6", "1e6", "2e6", "2e6", "2e6"],
             "surface 'far'", "no boundary face"),
            (["elset", "--name", "far", "--box", "1e6", "1e6", "1e6", "2e6", "2e6", "2e6"],
             "element set 'far'", "empty selection"),
            (["elset", "--name", "b9", "--blocks", "9"], "has no block 9"),
            (["nset", "--name", "shared", "--block-face", "0:u7"], "--block-face"),
            (["bc", "--nset", "fixed", "--dofs", "0-3"], "outside 1..3"),
            (["bc", "--nset", "fixed", "--dofs", "1-4"], "outside 1..3"),
            (["bc", "--nset", "fixed", "--dofs", "3-1"], "after the last"),
            (["load", "--part", "lunate", "--nset", "fixed", "--force", "1", "0", "0"],
             "'fixed' is in part", "not in part 'lunate'"),
            (["load", "--nset", "top", "--force", "1", "0", "0"], "'top' is in part 'lunate'"),
            (["load", "--nset", "fixed", "--force", "1", "0", "0", "--step", "nope"],
             "unknown step 'nope'"),
            (["material", "--name", "rubber", "--E", "10", "--nu", "0.5"], "nu = 0.5"),
            (["material", "--name", "rubber", "--E", "0", "--nu", "0.3"], "E = 0"),
            (["material", "--name", "9x", "--E", "10", "--nu", "0.3"], "not a valid name"),
            (["nset", "--name", "both", "--union", "fixed,missing"], "unknown node set 'missing'"),
            (["nset", "--name", "x", "--box", "0", "0", "0", "1", "1", "1", "--ids", "1"],
             "exactly one rule"),
            (["nset", "--name", "x", "--part", "carpus", "--ids", "1"], "unknown part 'carpus'"),
            (["nset", "--name", "x", "--ids", "999999"], "outside part"),
        ]
        for args, *expected in fails:
            self.assert_fails(["project", args[0], project, *args[1:]], *expected, project=project)
        # A step with nothing is refused when a deck is written; the project stays.
        self.run_ok("project", "step", project, "--name", "idle")
        self.assert_fails(["project", "build", project, "-o", self.path("bad.inp")],
                          "step 'idle'", "nothing", project=project)
        self.assertFalse(os.path.exists(self.path("bad.inp")))
        self.assert_fails(["project", "step", project, "--name", "idle"], "duplicate name",
                          project=project)
        self.assert_fails(["project", "part", "add", project, "--name", "lunate", "--surface",
                           self.surface("lunate.vtp")], "part 'lunate'", "duplicate name",
                          project=project)
        # Block edits reach any part with --part; an unknown part changes nothing.
        self.assert_fails(["project", "edit", project, "--part", "nope", "split", "0", "--axis",
                           "w"], "--part", "nope", project=project)
        edit = json.loads(self.run_ok("project", "edit", project, "--part", "lunate", "split", "0",
                                      "--axis", "w", "--json").stdout)
        self.assertEqual(edit["part"], "lunate")
        self.assertEqual(edit["blocks"], 2)
        show = json.loads(self.run_ok("project", "show", project, "--json").stdout)
        self.assertEqual([p["blocks"] for p in show["parts"]], [1, 2])
        # --help of every verb works.
        for verb in ("nset", "elset", "surface", "material", "section", "bc", "load", "pressure",
                     "step"):
            self.run_ok("project", verb, "--help")
        self.run_ok("project", "part", "add", "--help")

    def test_show_lists_parts_and_the_model(self):
        project = self.new_phalanx("show.femesh.json")
        proximal, _ = self.end_faces(project)
        p = self.run_ok("project", "nset", project, "--name", "fixed", "--block-face", proximal,
                        "--json")
        summary = json.loads(p.stdout)
        self.assertGreater(summary["evaluated"]["nodes"], 0)
        show = json.loads(self.run_ok("project", "show", project, "--json").stdout)
        self.assertEqual(show["model"]["node_sets"][0]["name"], "fixed")
        self.assertEqual(show["model"]["node_sets"][0]["block_face"]["block"], 0)
        with open(project) as f:
            self.assertEqual(json.load(f)["femesh_project_version"], 2)




if __name__ == "__main__":
    cli_support.main(globals())
