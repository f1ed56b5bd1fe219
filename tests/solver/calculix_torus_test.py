#!/usr/bin/python3
"""CalculiX solves a deck of a torus meshed by the grid method (genus 1).

A torus (R = 20, r = 7 mm), written here as an STL, is meshed by
`femesh mesh --method grid`. Patch test: every boundary node (the .inp's NSURF)
is given the displacement of a uniaxial stress state, u = eps (-nu x, -nu y, z);
the interior nodes are free. Isoparametric hexes reproduce a linear field
exactly, so every integration point must carry sigma_zz = E eps and no other
stress (to 1e-6 relative). CalculiX also refuses elements whose Jacobian is not
positive: a deck it solves has none. Exit 77 (skipped) when ccx is absent.
"""
import argparse
import os
import re
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from fe_testing import read_inp, run, write_torus_stl  # noqa: E402

SKIP = 77


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--femesh", required=True)
    args = ap.parse_args()
    if shutil.which("ccx") is None:
        print("SKIP: CalculiX (ccx) is not installed; run scripts/install-deps.sh")
        sys.exit(SKIP)
    with tempfile.TemporaryDirectory() as work:
        stl = os.path.join(work, "torus.stl")
        write_torus_stl(stl)
        mesh = os.path.join(work, "torus_mesh.inp")
        run([args.femesh, "mesh", stl, "--method", "grid", "-o", mesh, "--quiet"])
        nodes, nsurf = read_inp(mesh, nset="NSURF")
        if not nsurf:
            sys.exit("FAIL: no NSURF node set in the mesh")
        e_modulus, nu, eps = 1000.0, 0.3, 1e-3
        deck = os.path.join(work, "job.inp")
        with open(deck, "w") as f:
            f.write("*INCLUDE, INPUT=torus_mesh.inp\n")
            f.write(f"*MATERIAL, NAME=BONE\n*ELASTIC\n{e_modulus}, {nu}\n")
            f.write("*SOLID SECTION, ELSET=EALL, MATERIAL=BONE\n")
            f.write("*STEP\n*STATIC\n*BOUNDARY\n")
            for n in nsurf:
                x, y, z = nodes[n]
                for dof, u in ((1, -nu * eps * x), (2, -nu * eps * y), (3, eps * z)):
                    f.write(f"{n}, {dof}, {dof}, {u:.12g}\n")
            f.write("*EL PRINT, ELSET=EALL\nS\n*END STEP\n")
        p = run(["ccx", "-i", "job"], cwd=work)
        out = p.stdout + p.stderr
        if "*ERROR" in out or "Job finished" not in out:
            sys.exit(f"FAIL: CalculiX did not finish cleanly\n{out[-3000:]}")
        with open(os.path.join(work, "job.dat")) as f:
            dat = f.read()
        rows = re.findall(r"^\s*(\d+)\s+(\d+)" + r"\s+([-+0-9.Ee]+)" * 6 + r"\s*$", dat, re.M)
        if not rows:
            sys.exit(f"FAIL: no stresses in job.dat\n{dat[-2000:]}")
        expected = e_modulus * eps
        worst = 0.0
        for row in rows:
            s = [float(v) for v in row[2:]]  # sxx syy szz sxy sxz syz
            worst = max(worst, abs(s[2] - expected), *(abs(s[i]) for i in (0, 1, 3, 4, 5)))
        if worst > 1e-6 * expected:
            sys.exit(f"FAIL: stresses off the uniaxial state by {worst:.3g} (sigma_zz {expected})")
        elements = len({row[0] for row in rows})
        print(f"torus: {len(nodes)} nodes, {elements} elements, {len(rows)} integration points, "
              f"sigma_zz = {expected} to {worst:.2g}")


if __name__ == "__main__":
    main()
