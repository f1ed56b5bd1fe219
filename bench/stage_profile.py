#!/usr/bin/python3
"""The per-stage profile of docs/benchmarks.md: where `femesh mesh` spends its time.

  /usr/bin/python3 bench/stage_profile.py [--femesh build/femesh]
      [--surface SPHERE.stl] [--scale 1] [--divisions 21,46,100] [--runs 3,3,1]
      [-- EXTRA femesh mesh args]

Runs `femesh mesh SURFACE --scale S --divisions N -o OUT.inp -o OUT.vtu --json`
under `/usr/bin/time -v` RUNS times per N (one count per N, or one for all)
and prints a Markdown table: one column per N (one block of N^3 hexes plus
the boundary layer's 6 N^2: about 10^4, 10^5 and 10^6 hexes), one row per
phase of the JSON's `phases` (seconds, the median over the runs), then the
sum of the phases, the wall time and the peak resident memory (medians), the
hexes, the final invalid count and minimum scaled Jacobian. Without
--surface, the unit icosphere of ../shared/peers (stl/icosphere.py 5: 20 480
triangles), the surface of blockMesh's sphere case, written to a temporary
folder.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile

# The pipeline's phases in the order they run (others follow, by name).
ORDER = [
    "read surface", "diagnose surface", "build closest-point index", "trilinear nodes",
    "project", "smooth", "surface quads", "interpolate interior", "smooth interior",
    "elliptic interior", "untangle", "guarded smoothing", "optimize",
    "optimize, feature edges sliding", "optimize, vertices sliding", "boundary layer",
    "untangle, boundary layer", "guarded smoothing, boundary layer", "optimize, surface fixed",
    "search, surface nodes", "search, surface fixed", "restore validity", "quality", "write",
]


def run_once(femesh, surface, scale, n, extra, tmp):
    inp, vtu = os.path.join(tmp, "out.inp"), os.path.join(tmp, "out.vtu")
    cmd = ["/usr/bin/time", "-v", femesh, "mesh", surface, "--scale", str(scale),
           "--divisions", str(n), "-o", inp, "-o", vtu, "--json"] + extra
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode not in (0, 2):
        sys.exit(f"stage_profile: {' '.join(cmd)} failed ({p.returncode}): {p.stderr[-400:]}")
    j = json.loads(p.stdout)
    wall = rss = None
    for line in p.stderr.splitlines():
        line = line.strip()
        if line.startswith("Elapsed (wall clock) time"):
            parts = [float(x) for x in line.split(": ", 1)[1].split(":")]
            wall = sum(x * 60 ** i for i, x in enumerate(reversed(parts)))
        elif line.startswith("Maximum resident set size"):
            rss = int(line.split(":")[1]) / 1024.0
    q = j["quality"]
    return {"phases": j["phases"], "hexes": q["num_hexes"], "invalid": q["num_invalid"],
            "min_sj": q["metrics"]["scaled_jacobian"]["min"], "wall": wall, "rss": rss}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--femesh", default="build/femesh")
    ap.add_argument("--surface", default="")
    ap.add_argument("--scale", type=float, default=1)
    ap.add_argument("--divisions", default="21,46,100")
    ap.add_argument("--runs", default="3,3,1")
    ap.add_argument("extra", nargs="*")
    a = ap.parse_args()
    sizes = [int(x) for x in a.divisions.split(",")]
    runs = [int(x) for x in a.runs.split(",")]
    runs = runs * len(sizes) if len(runs) == 1 else runs
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        surface = a.surface
        if not surface:
            surface = os.path.join(tmp, "sphere.stl")
            subprocess.run(["/usr/bin/python3", "../shared/peers/stl/icosphere.py", "5", surface],
                           check=True, stdout=subprocess.DEVNULL)
        for n, count in zip(sizes, runs):
            results[n] = [run_once(a.femesh, surface, a.scale, n, a.extra, tmp)
                          for _ in range(count)]
    names = [p for p in ORDER if any(p in r["phases"] for rs in results.values() for r in rs)]
    names += sorted({p for rs in results.values() for r in rs for p in r["phases"]}
                    - set(ORDER) - {"total"})
    med = lambda xs: statistics.median(xs)
    print("| stage (s) | " + " | ".join(f"--divisions {n} ({len(results[n])} runs)"
                                        for n in sizes) + " |")
    print("|---|" + "---|" * len(sizes))
    print("| hexes | " + " | ".join(f"{results[n][0]['hexes']:,}".replace(",", " ")
                                    for n in sizes) + " |")
    for p in names:
        cells = []
        for n in sizes:
            xs = [r["phases"][p] for r in results[n] if p in r["phases"]]
            cells.append(f"{med(xs):.3f}" if xs else "—")
        print(f"| {p} | " + " | ".join(cells) + " |")
    print("| sum of the phases | " + " | ".join(
        f"{med([r['phases']['total'] for r in results[n]]):.2f}" for n in sizes) + " |")
    print("| wall (process) | " + " | ".join(
        f"{med([r['wall'] for r in results[n]]):.2f}" for n in sizes) + " |")
    print("| peak RSS (MB) | " + " | ".join(
        f"{med([r['rss'] for r in results[n]]):.0f}" for n in sizes) + " |")
    print("| invalid | " + " | ".join(str(results[n][0]["invalid"]) for n in sizes) + " |")
    print("| min scaled Jacobian | " + " | ".join(
        f"{results[n][0]['min_sj']:.3f}" for n in sizes) + " |")


if __name__ == "__main__":
    main()
