#!/usr/bin/python3
"""femesh serve, run as a user runs it: it prints the URL, answers the API over
HTTP, saves every edit at once, and stops cleanly on SIGINT and SIGTERM.

With a surface it creates SURFACE_STEM.femesh.json next to it first and refuses
to overwrite an existing one. Needs no shared data: the surface is a box
written here as an ASCII STL.
"""
import json
import os
import signal
import subprocess
import tempfile
import unittest

import cli_support
import urllib.error
import urllib.request

FEMESH = None


def box_stl(path, size=(10.0, 6.0, 4.0)):
    x, y, z = size
    p = [(0, 0, 0), (x, 0, 0), (x, y, 0), (0, y, 0), (0, 0, z), (x, 0, z), (x, y, z), (0, y, z)]
    quads = [(0, 3, 2, 1), (4, 5, 6, 7), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7)]
    with open(path, "w") as f:
        f.write("solid box\n")
        for a, b, c, d in quads:
            for t in ((a, b, c), (a, c, d)):
                f.write(" facet normal 0 0 0\n  outer loop\n")
                for i in t:
                    f.write("   vertex {} {} {}\n".format(*p[i]))
                f.write("  endloop\n endfacet\n")
        f.write("endsolid box\n")


def request(url, method="GET", body=None, content_type="application/json"):
    data = None if body is None else json.dumps(body).encode()
    req = urllib.request.Request(url, data=data, method=method)
    if data is not None:
        req.add_header("Content-Type", content_type)
    try:
        with urllib.request.urlopen(req, timeout=60) as r:
            return r.status, r.read()
    except urllib.error.HTTPError as e:
        return e.code, e.read()


class ServeCase(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name
        self.stl = os.path.join(self.dir, "box.stl")
        box_stl(self.stl)

    def tearDown(self):
        self.tmp.cleanup()

    def start(self, *args):
        p = subprocess.Popen([FEMESH, "serve", *args, "--port", "0", "--json"],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = p.stdout.readline()
        self.assertTrue(line, f"no output; stderr: {p.stderr.read() if p.poll() is not None else ''}")
        return p, json.loads(line)

    def stop(self, p, sig=signal.SIGINT):
        p.send_signal(sig)
        _, err = p.communicate(timeout=30)
        self.assertEqual(p.returncode, 0, err)
        self.assertIn("stopped", err)

    def test_surface_edit_mesh_and_stop(self):
        p, info = self.start(self.stl, "--element-size", "2")
        try:
            project = os.path.join(self.dir, "box.femesh.json")
            self.assertTrue(info["created"])
            self.assertEqual(os.path.realpath(info["project"]), os.path.realpath(project))
            self.assertEqual(os.path.realpath(info["root"]), os.path.realpath(self.dir))
            self.assertTrue(info["url"].startswith("http://127.0.0.1:"))
            url = info["url"]
            status, body = request(url + "api/project")
            self.assertEqual(status, 200)
            self.assertEqual(json.loads(body)["file"], "box.femesh.json")
            edit = {"type": "move_vertex", "vertex": 0, "by": [-0.5, 0, 0]}
            status, body = request(url + "api/edit", "POST", edit)
            self.assertEqual(status, 200, body)
            with open(project) as f:  # saved at once
                saved = json.load(f)
            self.assertEqual(saved["parts"][0]["history"]["cursor"], 1)
            status, body = request(url + "api/mesh?draft=1")
            self.assertEqual(status, 200)
            self.assertEqual(body[:4], b"FMSH")
            status, body = request(url + "api/edit", "POST", {"type": "nope"})
            self.assertEqual(status, 400)
            self.assertIn("nope", json.loads(body)["error"])
            status, _ = request(url + "api/save", "POST", {"path": "../x.femesh.json"})
            self.assertEqual(status, 400)
            self.assertFalse(os.path.exists(os.path.join(os.path.dirname(self.dir), "x.femesh.json")))
            # The built page when the build made one (web/ beside femesh), else the built-in one.
            status, body = request(url)
            self.assertEqual(status, 200)
            built = os.path.exists(os.path.join(os.path.dirname(FEMESH), "web", "index.html"))
            self.assertIn(b"<title>femesh editor</title>" if built else b"<title>femesh serve</title>",
                          body)
        finally:
            self.stop(p)
        # The project exists now: serving the surface again is refused.
        r = subprocess.run([FEMESH, "serve", self.stl, "--port", "0"], capture_output=True,
                           text=True, timeout=60)
        self.assertEqual(r.returncode, 1)
        self.assertIn("box.femesh.json", r.stderr)
        self.assertIn("exists", r.stderr)
        # Serving the project file works, and SIGTERM stops it too.
        p, info = self.start(os.path.join(self.dir, "box.femesh.json"))
        self.assertFalse(info["created"])
        status, body = request(info["url"] + "api/history")
        self.assertEqual(json.loads(body)["cursor"], 1)
        self.stop(p, signal.SIGTERM)

    def test_bad_arguments(self):
        r = subprocess.run([FEMESH, "serve", os.path.join(self.dir, "none.femesh.json")],
                           capture_output=True, text=True, timeout=60)
        self.assertEqual(r.returncode, 1)
        self.assertIn("none.femesh.json", r.stderr)
        r = subprocess.run([FEMESH, "serve", "--help"], capture_output=True, text=True, timeout=60)
        self.assertEqual(r.returncode, 0)
        self.assertIn("--root", r.stdout)
        self.assertIn("ssh", r.stdout)


if __name__ == "__main__":
    cli_support.main(globals())
