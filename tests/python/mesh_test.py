#!/usr/bin/python3
"""femesh.mesh gives the CLI's mesh, bit for bit; arrays round-trip through meshio.

The same surface file meshed by `femesh mesh` and by femesh.mesh with the same
options must give identical node coordinates (float64 compared exactly, read
from the CLI's binary .vtu by meshio), identical hexes and an identical .inp
text (the heading names the same surface path). Then the arrays go through
meshio and back unchanged, and a HexMesh made from them measures the same
quality.
"""
import os
import unittest

import meshio
import numpy as np

import femesh
import python_support
from python_support import femesh as run_cli


def read_text(path):
    with open(path) as f:
        return f.read()


def sample_stl():
    """The CLI's built-in sample phalanx as an STL (what `femesh demo` writes)."""
    run_cli("demo", "-o", "demo")
    return os.path.join("demo", "sample_phalanx.stl")


class SameAsCli(python_support.TempDirCase):
    def assert_same(self, m, vtu, inp_cli, inp_py):
        cli = meshio.read(vtu)
        self.assertEqual(cli.points.dtype, np.float64)
        self.assertEqual(m.points.dtype, np.float64)
        self.assertEqual(m.points.shape, cli.points.shape)
        self.assertTrue(np.array_equal(m.points, cli.points), "node coordinates differ")
        self.assertTrue(np.array_equal(m.hexes, cli.cells_dict["hexahedron"]), "hexes differ")
        m.write(inp_py)
        self.assertEqual(read_text(inp_py), read_text(inp_cli))

    def test_sample_phalanx_default_options(self):
        stl = sample_stl()
        run_cli("mesh", stl, "--element-size", "2", "-o", "cli.vtu", "-o", "cli.inp",
                "--skin", "cli_skin.stl", "--skin", "cli_skin.inp")
        m = femesh.mesh(stl, element_size=2)
        self.assertGreater(len(m.hexes), 500)
        self.assert_same(m, "cli.vtu", "cli.inp", "py.inp")
        m.write_skin("py_skin.stl")
        m.write_skin("py_skin.inp")
        with open("py_skin.stl", "rb") as a, open("cli_skin.stl", "rb") as b:
            self.assertEqual(a.read(), b.read())
        self.assertEqual(read_text("py_skin.inp"), read_text("cli_skin.inp"))
        self.assertEqual(m.quality()["summary"]["num_invalid"], 0)

    def test_sample_phalanx_options_and_divisions(self):
        stl = sample_stl()
        run_cli("mesh", stl, "--divisions", "12,5,4", "--smooth", "20", "--no-boundary-layer",
                "--interior", "harmonic", "--axis-aligned", "-o", "cli.vtu", "-o", "cli.inp")
        m = femesh.mesh(stl, divisions=(12, 5, 4), smooth=20, boundary_layer=False,
                        interior="harmonic", alignment="axes")
        self.assertEqual(len(m.hexes), 12 * 5 * 4)
        self.assert_same(m, "cli.vtu", "cli.inp", "py.inp")

    def test_shared_phalanx_ogrid_from_a_surface_object(self):
        vtp = python_support.data("surfaces", "phalanx_index_proximal.vtp")
        run_cli("mesh", vtp, "--scale", "1000", "--element-size", "1.5", "--ogrid",
                "-o", "cli.vtu", "-o", "cli.inp")
        bone = femesh.read_surface(vtp, scale=1000)
        m = femesh.mesh(bone, element_size=1.5, method="ogrid", threads=1)
        self.assert_same(m, "cli.vtu", "cli.inp", "py.inp")
        # The O-grid: 7 blocks.
        self.assertEqual(len(set(m.hex_block.tolist())), 7)

    def test_report_is_the_cli_json(self):
        stl = sample_stl()
        cli = __import__("json").loads(
            run_cli("mesh", stl, "--element-size", "3", "-o", "c.vtu", "--json").stdout)
        m = femesh.mesh(stl, element_size=3)
        self.assertEqual(m.report["mesh"], cli["mesh"])
        self.assertEqual(m.report["options"], cli["options"])  # the same table's echo
        self.assertEqual(m.report["quality"], cli["quality"])
        self.assertEqual(m.quality()["summary"], cli["quality"])


class Arrays(python_support.TempDirCase):
    def test_surface_arrays_are_zero_copy_and_read_only(self):
        s = femesh.sample_phalanx(resolution=16)
        r = 16
        self.assertEqual(s.points.shape, (r * (r - 1) + 2, 3))
        self.assertEqual(s.triangles.shape, (2 * r * (r - 1), 3))
        # Views of the same memory, owned by the surface.
        self.assertFalse(s.points.flags.owndata)
        self.assertTrue(np.shares_memory(s.points, s.points))
        with self.assertRaises(ValueError):
            s.points[0, 0] = 1.0
        d = s.diagnose()
        self.assertTrue(d["closed"])
        self.assertAlmostEqual(d["signed_volume"], s.volume, places=9)
        self.assertGreater(s.volume, 0)
        # A view outlives the Python name of its owner.
        p = femesh.sample_phalanx(resolution=16).points
        self.assertTrue(np.isfinite(p).all())

    def test_surface_from_arrays_meshes_like_the_original(self):
        s = femesh.sample_phalanx()
        copy = femesh.Surface(np.array(s.points), np.array(s.triangles))
        a = femesh.mesh(s, element_size=3)
        b = femesh.mesh(copy, element_size=3)
        self.assertTrue(np.array_equal(a.points, b.points))
        self.assertTrue(np.array_equal(a.hexes, b.hexes))

    def test_meshio_round_trip(self):
        m = femesh.mesh(femesh.sample_phalanx(), element_size=3)
        mio = m.to_meshio()
        for ext in ("vtu", "msh", "xdmf"):
            path = "roundtrip." + ext
            try:
                mio.write(path)
            except Exception as e:  # a format this meshio cannot write (e.g. no h5py)
                if ext == "xdmf":
                    continue
                raise
            back = meshio.read(path)
            self.assertTrue(np.array_equal(back.points, m.points), ext)
            self.assertTrue(np.array_equal(back.cells_dict["hexahedron"], m.hexes), ext)
        back = meshio.read("roundtrip.vtu")
        self.assertTrue(np.array_equal(back.cell_data["scaled_jacobian"][0],
                                       m.quality()["scaled_jacobian"]))
        # Back into femesh: the same quality, element by element.
        again = femesh.HexMesh(back.points, back.cells_dict["hexahedron"])
        for k, v in m.quality().items():
            if k != "summary":
                self.assertTrue(np.array_equal(again.quality()[k], v), k)
        # femesh's own .vtu, read by meshio, and read back by femesh.
        m.write("own.vtu")
        own = meshio.read("own.vtu")
        self.assertTrue(np.array_equal(own.points, m.points))
        r = femesh.read_mesh("own.vtu")
        self.assertTrue(np.array_equal(r.points, m.points))
        self.assertTrue(np.array_equal(r.hexes, m.hexes))

    def test_quality_arrays(self):
        m = femesh.mesh(femesh.sample_phalanx(), element_size=3)
        q = m.quality()
        n = len(m.hexes)
        for name in ("scaled_jacobian", "volume", "jacobian", "min_corner_det",
                     "min_jacobian_bound", "valid"):
            self.assertEqual(q[name].shape, (n,), name)
        self.assertTrue(q["valid"].all())
        self.assertAlmostEqual(float(q["scaled_jacobian"].min()),
                               q["summary"]["metrics"]["scaled_jacobian"]["min"])
        self.assertEqual(m.node_on_surface.shape, (len(m.points),))
        self.assertGreater(int(m.node_on_surface.sum()), 0)
        # The hexes' volumes add up to the mesh's volume that the fit reports
        # (computed apart from the quality), and a coarse mesh of a convex-ish
        # bone holds less than the surface.
        fit = m.report["fit"]
        self.assertLess(abs(q["volume"].sum() / fit["volume"] - 1), 0.01)
        self.assertLess(fit["volume"], femesh.sample_phalanx().volume)

    def test_pyvista_where_importable(self):
        try:
            import pyvista  # noqa: F401
        except ImportError:
            m = femesh.mesh(femesh.sample_phalanx(), element_size=4)
            with self.assertRaises(ImportError):
                m.to_pyvista()
            self.skipTest("pyvista is not installed: to_pyvista raises ImportError")
        m = femesh.mesh(femesh.sample_phalanx(), element_size=4)
        g = m.to_pyvista()
        self.assertEqual(g.n_cells, len(m.hexes))

    def test_progress_callback(self):
        messages = []
        femesh.mesh(femesh.sample_phalanx(), element_size=4, progress=messages.append)
        self.assertTrue(any(s.endswith(" ...") for s in messages), messages)
        self.assertTrue(any(" done (" in s for s in messages), messages)

    def test_progress_callback_that_raises(self):
        def stop(message):
            raise KeyError("stop here")
        with self.assertRaises(KeyError):
            femesh.mesh(femesh.sample_phalanx(), element_size=4, progress=stop)


if __name__ == "__main__":
    python_support.main()
