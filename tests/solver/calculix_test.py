#!/usr/bin/python3
"""CalculiX solves what femesh writes.

1. A box surface meshed by femesh, compressed uniaxially with roller supports:
   the reaction must equal E * A * strain (linear hexes are exact for a
   uniform stress state), which checks element order and orientation.
2. The real phalanx (../shared/data, --scale 1000), compressed along its long
   axis: CalculiX must finish without errors and give a compressive reaction.
Exit 77 (skipped) when ccx or the shared data is absent.
"""
import argparse
import os
import re
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from fe_testing import read_inp, run  # noqa: E402

SKIP = 77


def nset(name, ids):
    lines = [f"*NSET, NSET={name}"]
    ids = sorted(ids)
    for i in range(0, len(ids), 16):
        lines.append(", ".join(str(n) for n in ids[i:i + 16]))
    return "\n".join(lines) + "\n"


def solve(workdir, mesh_inp, extra_sets, bcs, e_modulus, nu):
    deck = os.path.join(workdir, "job.inp")
    with open(deck, "w") as f:
        f.write(f"*INCLUDE, INPUT={os.path.basename(mesh_inp)}\n")
        f.write(extra_sets)
        f.write(f"*MATERIAL, NAME=BONE\n*ELASTIC\n{e_modulus}, {nu}\n")
        f.write("*SOLID SECTION, ELSET=EALL, MATERIAL=BONE\n")
        f.write("*STEP\n*STATIC\n*BOUNDARY\n" + bcs)
        f.write("*NODE PRINT, NSET=TOP, TOTALS=ONLY\nRF\n*END STEP\n")
    p = run(["ccx", "-i", "job"], cwd=workdir)
    out = p.stdout + p.stderr
    if "*ERROR" in out or "Job finished" not in out:
        sys.exit(f"FAIL: CalculiX did not finish cleanly\n{out[-3000:]}")
    with open(os.path.join(workdir, "job.dat")) as f:
        dat = f.read()
    totals = re.findall(r"^\s*([-+0-9.Ee]+)\s+([-+0-9.Ee]+)\s+([-+0-9.Ee]+)\s*$", dat, re.M)
    if not totals:
        sys.exit(f"FAIL: no reaction force totals in job.dat\n{dat[-2000:]}")
    return [float(x) for x in totals[-1]]


def box_case(femesh, tmp):
    """10 x 10 x 20 box, E = 1000, top moved -0.2 in z: F = E A eps = 1000."""
    work = os.path.join(tmp, "box")
    os.makedirs(work)
    lx, ly, lz = 10.0, 10.0, 20.0
    corners = [(x, y, z) for z in (0, lz) for y in (0, ly) for x in (0, lx)]
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    with open(os.path.join(work, "box.stl"), "w") as f:
        f.write("solid box\n")
        for a, b, c, d in quads:
            for tri in ((a, b, c), (a, c, d)):
                f.write(" facet normal 0 0 0\n  outer loop\n")
                for v in tri:
                    f.write("   vertex %g %g %g\n" % corners[v])
                f.write("  endloop\n endfacet\n")
        f.write("endsolid box\n")
    mesh = os.path.join(work, "box_mesh.inp")
    run([femesh, "mesh", os.path.join(work, "box.stl"), "--divisions", "3,3,6", "-o", mesh, "--quiet"])
    nodes, _ = read_inp(mesh)
    tol = 1e-9
    sets = (nset("BOTTOM", [n for n, p in nodes.items() if abs(p[2]) < tol]) +
            nset("TOP", [n for n, p in nodes.items() if abs(p[2] - lz) < tol]) +
            nset("XSYM", [n for n, p in nodes.items() if abs(p[0]) < tol]) +
            nset("YSYM", [n for n, p in nodes.items() if abs(p[1]) < tol]))
    strain = 0.01
    bcs = f"BOTTOM, 3, 3, 0.0\nXSYM, 1, 1, 0.0\nYSYM, 2, 2, 0.0\nTOP, 3, 3, {-strain * lz}\n"
    e_modulus = 1000.0
    rf = solve(work, mesh, sets, bcs, e_modulus, 0.3)
    expected = -e_modulus * lx * ly * strain
    if abs(rf[2] - expected) > 1e-6 * abs(expected):
        sys.exit(f"FAIL: box reaction {rf[2]} != E A eps = {expected}")
    print(f"box: reaction {rf[2]:.6f}, theory {expected:.6f}")


def phalanx_case(femesh, data, tmp):
    surface = os.path.join(data, "surfaces", "phalanx_index_proximal.vtp")
    if not os.path.exists(surface):
        print(f"phalanx skipped: shared data absent ({surface})")
        return False
    work = os.path.join(tmp, "phalanx")
    os.makedirs(work)
    mesh = os.path.join(work, "phalanx.inp")
    run([femesh, "mesh", surface, "--scale", "1000", "--oriented", "--element-size", "1", "-o", mesh, "--quiet"])
    nodes, _ = read_inp(mesh)
    # The long axis and the 5 % of nodes at each end along it.
    extents = [max(p[a] for p in nodes.values()) - min(p[a] for p in nodes.values()) for a in range(3)]
    axis = extents.index(max(extents))
    lo = min(p[axis] for p in nodes.values())
    hi = max(p[axis] for p in nodes.values())
    band = 0.05 * (hi - lo)
    bottom = [n for n, p in nodes.items() if p[axis] < lo + band]
    top = [n for n, p in nodes.items() if p[axis] > hi - band]
    sets = nset("BOTTOM", bottom) + nset("TOP", top)
    d = -0.01 * (hi - lo)  # 1 % shortening
    a = axis + 1
    bcs = f"BOTTOM, 1, 3, 0.0\nTOP, {a}, {a}, {d}\n"
    rf = solve(work, mesh, sets, bcs, 17000.0, 0.3)  # cortical bone, MPa
    if not rf[axis] < 0:
        sys.exit(f"FAIL: phalanx reaction along the axis is {rf[axis]}, expected compressive (< 0)")
    print(f"phalanx: {len(nodes)} nodes, reaction {rf[axis]:.1f} N along axis {axis}")
    return True


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--femesh", required=True)
    ap.add_argument("--data", required=True)
    args = ap.parse_args()
    if shutil.which("ccx") is None:
        print("SKIP: CalculiX (ccx) is not installed; run scripts/install-deps.sh")
        sys.exit(SKIP)
    with tempfile.TemporaryDirectory() as tmp:
        box_case(args.femesh, tmp)
        phalanx_case(args.femesh, args.data, tmp)


if __name__ == "__main__":
    main()
