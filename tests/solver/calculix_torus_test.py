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
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

SKIP = 77


def run(cmd, cwd=None):
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"FAIL: {' '.join(cmd)} exited {p.returncode}\n{p.stdout}\n{p.stderr}")
    return p


def write_torus_stl(path, R=20.0, r=7.0, n=48):
    """A ring torus about z, triangles counter-clockwise seen from outside."""
    def point(a, t):
        phi, theta = 2 * math.pi * a / (2 * n), 2 * math.pi * t / n
        rho = R + r * math.cos(theta)
        return (rho * math.cos(phi), rho * math.sin(phi), r * math.sin(theta))
    with open(path, "w") as f:
        f.write("solid torus\n")
        for a in range(2 * n):
            for t in range(n):
                p00, p10 = point(a, t), point(a + 1, t)
                p01, p11 = point(a, t + 1), point(a + 1, t + 1)
                for tri in ((p00, p11, p01), (p00, p10, p11)):
                    f.write(" facet normal 0 0 0\n  outer loop\n")
                    for v in tri:
                        f.write("   vertex %.9g %.9g %.9g\n" % v)
                    f.write("  endloop\n endfacet\n")
        f.write("endsolid torus\n")


def read_inp(inp):
    """Nodes (id -> xyz) and the NSURF node ids of a femesh .inp."""
    nodes, nsurf, block = {}, [], None
    with open(inp) as f:
        for line in f:
            if line.startswith("*"):
                u = line.upper().replace(" ", "")
                block = ("node" if u.startswith("*NODE") and "PRINT" not in u else
                         "nsurf" if u.startswith("*NSET,NSET=NSURF") else None)
                continue
            if not line.strip():
                continue
            if block == "node":
                v = line.split(",")
                nodes[int(v[0])] = tuple(float(x) for x in v[1:4])
            elif block == "nsurf":
                nsurf += [int(x) for x in line.split(",") if x.strip()]
    return nodes, nsurf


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
        nodes, nsurf = read_inp(mesh)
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
