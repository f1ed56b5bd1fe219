#!/usr/bin/python3
"""femesh project nset --frustum (the editor's rubber band as a rule): the
deck's node set is exactly the mesh nodes on the inner side of every plane
(checked against the deck's own node coordinates), with --surface-only the
boundary ones among them; a malformed --frustum exits non-zero, its first line
naming it and leaves the project file byte-identical. Runs on the built-in
sample (femesh demo), no shared data needed.
"""
import os
import re

import cli_support
from cli_support import femesh, read_bytes

FEMESH = None
DATA = None


def deck_nodes_and_nsets(path):
    nodes, nsets, section, name = {}, {}, None, None
    with open(path) as f:
        for raw in f:
            line = raw.strip()
            if not line or line.startswith("**"):
                continue
            if line.startswith("*"):
                key = line.upper()
                section = None
                if key.startswith("*NODE") and not key.startswith("*NODE "):
                    section = "node" if not key.startswith("*NODE OUTPUT") else None
                elif key.startswith("*NSET"):
                    section, name = "nset", re.search(r"NSET=([^,\s]+)", line, re.I).group(1).upper()
                    nsets.setdefault(name, [])
                continue
            parts = [p for p in line.split(",") if p.strip()]
            if section == "node":
                nodes[int(parts[0])] = tuple(float(x) for x in parts[1:4])
            elif section == "nset":
                nsets[name] += [int(x) for x in parts]
    return nodes, nsets


class FrustumNodeSet(cli_support.TempDirCase):
    def setUp(self):
        super().setUp()
        self.run_ok("demo", "-o", self.dir, "-q")
        self.project = self.path("p.femesh.json")
        self.run_ok("project", "new", self.path("sample_phalanx.stl"), "--element-size", "3",
                    "-o", self.project, "-q")

    def test_deck_set_is_the_nodes_inside_the_planes(self):
        # A wedge: x <= 10 and x + y <= 15 (two planes; the sample spans x -1..31 or so).
        planes = [1, 0, 0, 10, 1, 1, 0, 15]
        self.run_ok("project", "nset", self.project, "--name", "band", "--frustum", *planes)
        self.run_ok("project", "nset", self.project, "--name", "skin", "--frustum", *planes,
                    "--surface-only")
        self.run_ok("project", "material", self.project, "--name", "bone", "--E", "17000",
                    "--nu", "0.3")
        deck = self.path("p.inp")
        self.run_ok("project", "build", self.project, "-o", deck, "-q")
        nodes, nsets = deck_nodes_and_nsets(deck)
        band = next(v for k, v in nsets.items() if k.endswith("_BAND"))
        skin = next(v for k, v in nsets.items() if k.endswith("_SKIN"))
        inside = {n for n, (x, y, _) in nodes.items() if x <= 10 + 1e-9 and x + y <= 15 + 1e-9}
        self.assertGreater(len(inside), 10)
        self.assertLess(len(inside), len(nodes))
        # The deck prints coordinates rounded; allow nodes within 1e-6 of a plane either way.
        border = {n for n, (x, y, _) in nodes.items() if abs(x - 10) < 1e-6 or abs(x + y - 15) < 1e-6}
        self.assertEqual(set(band) - border, inside - border)
        self.assertTrue(set(skin) <= set(band))
        self.assertGreater(len(skin), 0)
        self.assertLess(len(skin), len(band))  # interior nodes left out

    def test_bad_frustum_refused_file_unchanged(self):
        before = read_bytes(self.project)
        for bad in (["1", "0", "0"], ["1", "0", "0", "1", "2"], ["0", "0", "0", "1"]):
            p = femesh("project", "nset", self.project, "--name", "band", "--frustum", *bad)
            self.assertNotEqual(p.returncode, 0, bad)
            # The first line names the option or the set (CLI11 adds "Run with --help").
            first = p.stderr.strip().splitlines()[0]
            self.assertTrue("frustum" in first or "band" in first, p.stderr)
            self.assertEqual(read_bytes(self.project), before)


if __name__ == "__main__":
    cli_support.main(globals())
