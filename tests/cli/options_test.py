#!/usr/bin/python3
"""The one options table: the flags of `femesh mesh`, the keys of a project's
"meshing", `femesh options`, docs/options.md and the --json echo agree.
"""
import json
import os

import cli_support
from cli_support import femesh

FEMESH = None
DATA = None
DOCS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "docs", "options.md")


class OptionsTable(cli_support.TempDirCase):
    def rows(self):
        return json.loads(self.run_ok("options", "--json").stdout)

    def test_docs_are_the_table(self):
        with open(DOCS) as f:
            docs = f.read()
        self.assertEqual(self.run_ok("options", "--markdown").stdout, docs,
                         "docs/options.md is stale: regenerate it with `femesh options --markdown`")

    def test_every_row_is_a_flag_of_mesh_with_its_default(self):
        help_text = self.run_ok("mesh", "--help").stdout
        for r in self.rows():
            self.assertIn(r["flag"], help_text, r["key"])
        self.assertIn("--no-fallback", help_text)
        self.assertIn("--pillow", help_text)

    def test_json_echo_holds_every_row(self):
        out = self.path("s.vtu")
        p = self.run_ok("demo", "-o", self.dir)  # the sample phalanx surface
        surface = os.path.join(self.dir, "sample_phalanx.stl")
        self.assertTrue(os.path.exists(surface), p.stdout)
        j = json.loads(self.run_ok("mesh", surface, "-o", out, "--divisions", "4", "--no-fallback",
                                   "--smooth", "3", "--json", "-q").stdout)
        keys = {r["key"] for r in self.rows()}
        self.assertEqual(set(j["options"]), keys)
        self.assertEqual(j["options"]["fallback"], False)
        self.assertEqual(j["options"]["smooth"], 3)
        self.assertEqual(j["options"]["divisions"], "4,4,4")

    def test_a_mesh_run_can_be_written_as_a_project(self):
        self.run_ok("demo", "-o", self.dir)
        surface = os.path.join(self.dir, "sample_phalanx.stl")
        project = self.path("p.femesh.json")
        self.run_ok("project", "new", surface, "-o", project, "--divisions", "4", "--no-fallback",
                    "--interior", "harmonic", "--no-pillow")
        with open(project) as f:
            meshing = json.load(f)["parts"][0]["meshing"]
        self.assertEqual(meshing, {"fallback": False, "interior": "harmonic",
                                   "boundary_layer": False})
        # The project builds what `femesh mesh` with the same flags builds.
        a = json.loads(self.run_ok("mesh", surface, "-o", self.path("a.vtu"), "--divisions", "4",
                                   "--no-fallback", "--interior", "harmonic", "--no-pillow",
                                   "--json", "-q").stdout)
        b = json.loads(self.run_ok("project", "build", project, "-o", self.path("b.vtu"), "--json",
                                   "-q").stdout)
        self.assertEqual(a["mesh"]["hexes"], b["mesh"]["hexes"])
        self.assertAlmostEqual(a["quality"]["metrics"]["scaled_jacobian"]["min"],
                               b["quality"]["metrics"]["scaled_jacobian"]["min"], places=12)

    def test_bad_values_name_the_flag(self):
        self.run_ok("demo", "-o", self.dir)
        surface = os.path.join(self.dir, "sample_phalanx.stl")
        for args, flag in ((["--element-size", "0"], "--element-size"),
                           (["--element-size", "nan"], "--element-size"),
                           (["--max-elements", "-1"], "--max-elements"),
                           (["--smooth", "1.5"], "--smooth"),
                           (["--interior", "spline"], "--interior"),
                           (["--ogrid-core", "1.5", "--ogrid"], "--ogrid-core"),
                           (["--divisions", "4", "--element-size", "1"], "--element-size")):
            out = self.path("x.vtu")
            p = femesh("mesh", surface, "-o", out, *args)
            self.assertNotEqual(p.returncode, 0, args)
            lines = p.stderr.strip().splitlines()
            self.assertEqual(len(lines), 1, p.stderr)
            self.assertIn(flag, lines[0])
            self.assertFalse(os.path.exists(out))

    def test_max_elements_as_the_readme_writes_it(self):
        self.run_ok("demo", "-o", self.dir)
        surface = os.path.join(self.dir, "sample_phalanx.stl")
        j = json.loads(self.run_ok("mesh", surface, "-o", self.path("x.vtu"), "--divisions", "3",
                                   "--max-elements", "2e7", "--json", "-q").stdout)
        self.assertEqual(j["options"]["max_elements"], 20000000)

    def test_unknown_project_key_lists_the_valid_ones(self):
        self.run_ok("demo", "-o", self.dir)
        surface = os.path.join(self.dir, "sample_phalanx.stl")
        project = self.path("p.femesh.json")
        self.run_ok("project", "new", surface, "-o", project, "--divisions", "3")
        with open(project) as f:
            j = json.load(f)
        j["parts"][0]["meshing"] = {"fallbak": False}
        with open(project, "w") as f:
            json.dump(j, f)
        before = cli_support.read_bytes(project)
        p = femesh("project", "build", project, "-o", self.path("x.vtu"))
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("meshing/fallbak", p.stderr)
        self.assertIn("fallback", p.stderr)
        self.assertIn("guarded_smooth", p.stderr)
        self.assertEqual(cli_support.read_bytes(project), before)


if __name__ == "__main__":
    cli_support.main(globals())
