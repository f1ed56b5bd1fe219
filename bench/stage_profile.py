#!/usr/bin/python3
"""The per-stage profile of docs/benchmarks.md: where `femesh mesh` spends its time.

  /usr/bin/python3 bench/stage_profile.py [--femesh build/femesh]
      [--surface ../shared/data/surfaces/femur_r.vtp] [--scale 1000]
      [--divisions 22,46,100] [--runs 3] [-- EXTRA femesh mesh args]

Runs `femesh mesh SURFACE --scale S --divisions N -o OUT.inp -o OUT.vtu --json`
under `/usr/bin/time -v` RUNS times per N and prints a Markdown table: one
column per N (about 10^4, 10^5 and 10^6 hexes with the boundary layer for the
femur), one row per phase of the JSON's `phases` (seconds, the median over the
runs), then the hexes, the final invalid count and minimum scaled Jacobian,
the wall time and the peak resident memory (medians).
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
    ap.add_argument("--surface", default="../shared/data/surfaces/femur_r.vtp")
    ap.add_argument("--scale", type=float, default=1000)
    ap.add_argument("--divisions", default="22,46,100")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("extra", nargs="*")
    a = ap.parse_args()
    sizes = [int(x) for x in a.divisions.split(",")]
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        for n in sizes:
            results[n] = [run_once(a.femesh, a.surface, a.scale, n, a.extra, tmp)
                          for _ in range(a.runs)]
    names = [p for p in ORDER if any(p in r["phases"] for rs in results.values() for r in rs)]
    names += sorted({p for rs in results.values() for r in rs for p in r["phases"]}
                    - set(ORDER) - {"total"})
    med = lambda xs: statistics.median(xs)
    print("| stage | " + " | ".join(f"--divisions {n}" for n in sizes) + " |")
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
