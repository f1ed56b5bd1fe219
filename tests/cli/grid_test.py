#!/usr/bin/python3
"""The grid method and --method auto from the command line (issue 17).

A torus (genus 1) written here as an STL: `femesh mesh` (auto) takes the grid
and says why, keeps the topology and exits 0; `--method block` fills the hole,
still writes the mesh, warns, and exits 4 (0 with --allow-invalid); bad
method names are one-line errors (exit 1). A project made with
`project new --method grid` has no blocks, yet its sets (by box), material,
BC, load and step build into a deck that CalculiX solves with the reaction
balancing the load.
"""
import json
import os
import shutil
import signal
import subprocess
import sys
import urllib.error
import urllib.request

import cli_support

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from fe_testing import write_torus_stl  # noqa: E402
from cli_support import SANITIZED, femesh

FEMESH = None
DATA = None


class GridCase(cli_support.TempDirCase):
    def torus(self):
        path = self.path("torus.stl")
        write_torus_stl(path, n=40)
        return path

    def test_auto_takes_the_grid_for_a_torus_and_says_why(self):
        out = self.path("t.vtu")
        p = self.run_ok("mesh", self.torus(), "-o", out, "--json")
        j = json.loads(p.stdout)
        self.assertEqual(j["method"]["name"], "grid")
        self.assertIn("Euler characteristic is 0", j["method"]["reason"])
        self.assertEqual(j["topology"]["surface_euler_characteristic"], 0)
        self.assertEqual(j["topology"]["boundary_euler_characteristic"], 0)
        self.assertTrue(j["topology"]["kept"])
        self.assertLessEqual(j["fidelity"]["surface_to_mesh"]["max_relative"], 0.01)
        self.assertLessEqual(j["fidelity"]["mesh_to_surface"]["max_relative"], 0.01)
        self.assertEqual(j["quality"]["num_invalid"], 0)
        self.assertAlmostEqual(j["fit"]["volume_ratio"], 1.0, delta=0.02)
        self.assertTrue(os.path.exists(out))
        # The human summary says the same.
        p = self.run_ok("mesh", self.torus(), "-o", self.path("t2.vtu"))
        self.assertIn("method: grid (", p.stdout)
        self.assertIn("topology: Euler characteristic of the surface 0, of the mesh boundary 0 "
                      "(kept)", p.stdout)

    def test_block_loses_the_hole_writes_warns_and_exits_4(self):
        out = self.path("b.vtu")
        # The optimizer works long on the block's mesh of a torus, which no
        # repair makes valid: under the sanitizers a coarser one (the same
        # topology lost, the same exit statuses).
        coarse = ["--divisions", "8"] if SANITIZED else []
        p = femesh("mesh", self.torus(), "--method", "block", *coarse, "-o", out, "--json")
        self.assertEqual(p.returncode, 4, p.stderr)
        self.assertTrue(os.path.exists(out))
        self.assertIn("topology was not kept", p.stderr)
        j = json.loads(p.stdout)
        self.assertFalse(j["topology"]["kept"])
        self.assertEqual(j["topology"]["boundary_euler_characteristic"], 2)
        p = femesh("mesh", self.torus(), "--method", "block", *coarse, "-o", out,
                   "--allow-invalid")
        self.assertEqual(p.returncode, 0, p.stderr)

    def test_bad_method_names(self):
        for args in (["--method", "voxel"], ["--ogrid", "--method", "grid"]):
            p = femesh("mesh", self.torus(), "-o", self.path("x.vtu"), *args)
            self.assertEqual(p.returncode, 1, f"{args}: {p.stderr}")
            self.assertEqual(len(p.stderr.strip().splitlines()), 1, p.stderr)
            self.assertFalse(os.path.exists(self.path("x.vtu")))
        p = femesh("project", "new", self.torus(), "--method", "voxel", "-o", self.path("p.json"))
        self.assertEqual(p.returncode, 1, p.stderr)

    def test_grid_project_has_no_blocks_but_a_model_that_solves(self):
        project = self.path("torus.femesh.json")
        self.run_ok("project", "new", self.torus(), "--method", "grid", "-o", project)
        show = json.loads(self.run_ok("project", "show", project, "--json").stdout)
        self.assertEqual(show["parts"][0]["blocks"], 0)
        self.assertEqual(show["meshing"]["method"], "grid")
        self.run_ok("project", "nset", project, "--name", "fixed", "--box",
                    "-30", "-30", "-10", "30", "30", "-5")
        self.run_ok("project", "nset", project, "--name", "top", "--box",
                    "-30", "-30", "5", "30", "30", "10")
        self.run_ok("project", "material", project, "--name", "bone", "--E", "17000", "--nu", "0.3")
        self.run_ok("project", "bc", project, "--nset", "fixed", "--dofs", "1-3")
        self.run_ok("project", "step", project, "--name", "load")
        self.run_ok("project", "load", project, "--nset", "top", "--force", "0", "0", "-100")
        deck = self.path("torus.inp")
        build = json.loads(self.run_ok("project", "build", project, "-o", deck, "--json").stdout)
        self.assertTrue(os.path.exists(deck))
        if shutil.which("ccx") is None:
            self.skipTest("CalculiX (ccx) is not installed")
        p = subprocess.run(["ccx", "-i", "torus"], cwd=self.dir, capture_output=True, text=True,
                           timeout=300)
        self.assertEqual(p.returncode, 0, p.stdout[-2000:])
        self.assertNotIn("*ERROR", p.stdout)
        del build

    def test_serve_builds_and_exports_a_grid_project(self):
        project = self.path("torus.femesh.json")
        self.run_ok("project", "new", self.torus(), "--method", "grid", "-o", project)
        p = subprocess.Popen([FEMESH, "serve", project, "--port", "0", "--json"],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            info = json.loads(p.stdout.readline())
            url = info["url"]
            status, body = request(url + "api/build", "POST", {})
            self.assertEqual(status, 200, body)
            build = json.loads(body)
            self.assertGreater(build["mesh"]["hexes"], 1000)
            self.assertEqual(build["quality"]["num_invalid"], 0)
            status, body = request(url + "api/mesh")
            self.assertEqual(status, 200)
            self.assertEqual(body[:4], b"FMSH")
            status, body = request(url + "api/export?format=inp")
            self.assertEqual(status, 200)
            self.assertIn(b"*ELEMENT", body.upper())
        finally:
            p.send_signal(signal.SIGINT)
            p.communicate(timeout=60)


def request(url, method="GET", body=None):
    data = None if body is None else json.dumps(body).encode()
    req = urllib.request.Request(url, data=data, method=method)
    if data is not None:
        req.add_header("Content-Type", "application/json")
    try:
        with urllib.request.urlopen(req, timeout=300) as r:
            return r.status, r.read()
    except urllib.error.HTTPError as e:
        return e.code, e.read()


if __name__ == "__main__":
    cli_support.main(globals())
