#!/usr/bin/python3
"""docs/python.md's example runs as written, and CalculiX solves its deck.

Its ```python blocks (the notebook's cells) are run in order in a temporary
folder, with ../shared/data pointing at the shared data. Then: the deck has
the node sets and the step; CalculiX (ccx, a real solver run) finished and
wrote its results; the fixed nodes did not move and
the loaded tip moved along the load.
"""
import os
import re
import shutil

import numpy as np

import python_support

DOC = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "docs", "python.md")


def cells():
    with open(DOC) as f:
        text = f.read()
    return re.findall(r"```python\n(.*?)```", text, flags=re.S)


def frd_displacements(path):
    """Node id -> (ux, uy, uz) of the last DISP block of a CalculiX .frd."""
    disp, block = {}, None
    with open(path) as f:
        for line in f:
            if line.startswith(" -4  DISP"):
                block = {}
            elif block is not None and line.startswith(" -1"):
                nid = int(line[3:13])
                block[nid] = tuple(float(line[13 + 12 * k: 25 + 12 * k]) for k in range(3))
            elif block is not None and line.startswith(" -3"):
                disp, block = block, None
    return disp


class DocsExample(python_support.TempDirCase):
    def test_example_runs_and_ccx_solves_the_deck(self):
        python_support.data("surfaces", "phalanx_index_proximal.vtp")
        if shutil.which("ccx") is None:
            self.fail("ccx (calculix-ccx, scripts/install-deps.sh) is not installed")
        code = cells()
        self.assertGreaterEqual(len(code), 5)
        scope = {}
        for cell in code:
            exec(compile(cell.replace("../shared/data", python_support.DATA), DOC, "exec"), scope)
        deck = open("phalanx.inp").read().upper()
        for word in ("*NODE", "*ELEMENT", "*NSET", "*MATERIAL", "*STEP", "*CLOAD", "*BOUNDARY"):
            self.assertIn(word, deck)
        self.assertTrue(os.path.exists("phalanx.frd"), "ccx wrote no results")
        disp = frd_displacements("phalanx.frd")
        m, axis, fixed = scope["m"], scope["axis"], scope["fixed"]
        self.assertEqual(len(disp), len(m.points))
        u = np.array([disp[i + 1] for i in range(len(m.points))])
        # Fixed in x, y and z (dofs 1 to 3).
        fixed_u = u[fixed]
        self.assertLess(np.abs(fixed_u).max(), 1e-12)
        # The tip moves along the load (-z) and more than anything fixed.
        tip = np.flatnonzero(m.points[:, axis] > scope["hi"] - 3.0)
        self.assertLess(u[tip, 2].mean(), 0)
        self.assertGreater(np.abs(u[tip, 2]).mean(), 10 * np.abs(fixed_u[:, 2]).max() + 1e-9)


if __name__ == "__main__":
    python_support.main()
