#!/usr/bin/python3
"""CalculiX's iterative solver balances the default phalanx (and femur) deck.

The real phalanx (../shared/data, --scale 1000; or another shared surface,
--surface, e.g. femur_r.vtp) meshed at default options by
`femesh mesh` (boundary layer included), its proximal 5 % of nodes fixed and
a 100 N load (axial, with a 30 N sideways part) spread over its distal 5 %:
solved with `*STATIC, SOLVER=ITERATIVE CHOLESKY`, the reaction at the fixed
nodes must balance the applied load to 1e-3 of its magnitude, in every
component. A sliver boundary layer makes the stiffness matrix so badly
conditioned that the iterative solver stops short of equilibrium (issue 18:
0.33 % sideways on the femur). SPOOLES (direct) solves the same deck: its
reaction balances too, and its displacements agree with the iterative ones
(to 1e-3 of the largest).
Exit 77 (skipped) when ccx or the shared data is absent.
"""
import argparse
import math
import os
import re
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "support"))
from fe_testing import nset, read_inp, run  # noqa: E402

SKIP = 77
LOAD = 100.0  # N, total
SIDEWAYS = 0.3  # of it, perpendicular to the long axis


def parse_dat(dat):
    """The RF totals (last 3-number line) and the U rows (id, ux, uy, uz)."""
    totals, displacements, block = None, {}, None
    for line in dat.splitlines():
        low = line.strip().lower()
        if low.startswith("displacements"):
            block = "u"
            continue
        if low.startswith("total force") or low.startswith("forces"):
            block = "rf"
            continue
        v = line.split()
        if block == "u" and len(v) == 4 and re.fullmatch(r"\d+", v[0]):
            displacements[int(v[0])] = tuple(float(x) for x in v[1:])
        elif block == "rf" and len(v) == 3:
            try:
                totals = [float(x) for x in v]
            except ValueError:
                pass
    return totals, displacements


def solve(workdir, mesh_inp, sets, bcs, loads, solver):
    job = "job_" + solver.split()[0].lower()
    with open(os.path.join(workdir, job + ".inp"), "w") as f:
        f.write(f"*INCLUDE, INPUT={os.path.basename(mesh_inp)}\n")
        f.write(sets)
        f.write("*MATERIAL, NAME=BONE\n*ELASTIC\n17000.0, 0.3\n")  # cortical bone, MPa
        f.write("*SOLID SECTION, ELSET=EALL, MATERIAL=BONE\n")
        f.write(f"*STEP\n*STATIC, SOLVER={solver}\n*BOUNDARY\n{bcs}*CLOAD\n{loads}")
        f.write("*NODE PRINT, NSET=FIXED, TOTALS=ONLY\nRF\n")
        f.write("*NODE PRINT, NSET=LOADED\nU\n*END STEP\n")
    p = run(["ccx", "-i", job], cwd=workdir)
    out = p.stdout + p.stderr
    if "*ERROR" in out or "Job finished" not in out:
        sys.exit(f"FAIL: CalculiX ({solver}) did not finish cleanly\n{out[-3000:]}")
    with open(os.path.join(workdir, job + ".dat")) as f:
        totals, u = parse_dat(f.read())
    if totals is None or not u:
        sys.exit(f"FAIL: CalculiX ({solver}) printed no reaction totals or displacements")
    return totals, u


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--femesh", required=True)
    ap.add_argument("--data", required=True)
    ap.add_argument("--surface", default="phalanx_index_proximal.vtp",
                    help="a file of the shared data's surfaces/, in metres")
    args = ap.parse_args()
    if shutil.which("ccx") is None:
        print("SKIP: CalculiX (ccx) is not installed; run scripts/install-deps.sh")
        sys.exit(SKIP)
    surface = os.path.join(args.data, "surfaces", args.surface)
    if not os.path.exists(surface):
        print(f"SKIP: shared data absent ({surface})")
        sys.exit(SKIP)
    with tempfile.TemporaryDirectory() as work:
        mesh = os.path.join(work, "bone.inp")
        run([args.femesh, "mesh", surface, "--scale", "1000", "-o", mesh, "--quiet"])
        nodes, _ = read_inp(mesh)
        extents = [max(p[a] for p in nodes.values()) - min(p[a] for p in nodes.values())
                   for a in range(3)]
        axis = extents.index(max(extents))
        side = (axis + 1) % 3
        lo = min(p[axis] for p in nodes.values())
        hi = max(p[axis] for p in nodes.values())
        band = 0.05 * (hi - lo)
        fixed = [n for n, p in nodes.items() if p[axis] < lo + band]
        loaded = [n for n, p in nodes.items() if p[axis] > hi - band]
        force = [0.0, 0.0, 0.0]
        force[axis] = -LOAD * math.sqrt(1 - SIDEWAYS ** 2)
        force[side] = LOAD * SIDEWAYS
        sets = nset("FIXED", fixed) + nset("LOADED", loaded)
        bcs = "FIXED, 1, 3, 0.0\n"
        loads = "".join(f"LOADED, {d + 1}, {force[d] / len(loaded):.12e}\n"
                        for d in range(3) if force[d] != 0.0)
        # The per-node share is applied to every node of the set.
        results = {}
        for solver in ("ITERATIVE CHOLESKY", "SPOOLES"):
            rf, u = solve(work, mesh, sets, bcs, loads, solver)
            imbalance = max(abs(rf[d] + force[d]) for d in range(3)) / LOAD
            print(f"{solver}: reaction ({rf[0]:.4f}, {rf[1]:.4f}, {rf[2]:.4f}) N against "
                  f"load ({force[0]:.4f}, {force[1]:.4f}, {force[2]:.4f}) N: imbalance "
                  f"{imbalance:.2e} of the load")
            if not imbalance <= 1e-3:
                sys.exit(f"FAIL: {solver}: the reaction misses equilibrium by {imbalance:.2e} "
                         f"of the load (> 1e-3)")
            results[solver] = u
        it, direct = results["ITERATIVE CHOLESKY"], results["SPOOLES"]
        if set(it) != set(direct) or len(it) != len(loaded):
            sys.exit("FAIL: the two solvers printed displacements of different nodes")
        largest = max(math.sqrt(sum(c * c for c in v)) for v in direct.values())
        worst = max(max(abs(a - b) for a, b in zip(it[n], direct[n])) for n in direct)
        print(f"{len(nodes)} nodes; loaded nodes' displacement: largest {largest:.4e} mm, "
              f"iterative - SPOOLES at most {worst:.2e} mm ({worst / largest:.2e} of it)")
        if not largest > 0 or not worst <= 1e-3 * largest:
            sys.exit(f"FAIL: ITERATIVE CHOLESKY and SPOOLES disagree by {worst:.3e} mm "
                     f"(largest displacement {largest:.3e} mm)")


if __name__ == "__main__":
    main()
