#!/usr/bin/python3
"""femesh's model writers against meshio on the same 10^6-element model, in one run.

Runs write_model_bench (median of its repeats, files kept), then times meshio
reading that .inp and writing the mesh it read back to .inp (median of
--repeat runs). Prints MB/s of each and the ratio femesh / meshio.

  /usr/bin/python3 bench/meshio_inp_compare.py --bench build/bench/write_model_bench
"""
import argparse
import os
import re
import statistics
import subprocess
import tempfile
import time

import meshio


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--bench", required=True, help="path of the write_model_bench executable")
    ap.add_argument("--cells", type=int, default=100)
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        out = subprocess.run([args.bench, "--cells", str(args.cells), "--repeat", "5", "--keep", tmp],
                             check=True, capture_output=True, text=True).stdout
        print(out, end="")
        femesh_inp = float(re.search(r"model\.inp .* (\d+) MB/s", out).group(1))
        inp = os.path.join(tmp, "model.inp")
        mb = os.path.getsize(inp) / 1e6
        reads, writes = [], []
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            mesh = meshio.read(inp)
            reads.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            meshio.write(os.path.join(tmp, "meshio.inp"), mesh)
            writes.append(time.perf_counter() - t0)
        wmb = os.path.getsize(os.path.join(tmp, "meshio.inp")) / 1e6
        r, w = statistics.median(reads), statistics.median(writes)
        print(f"meshio read  model.inp {mb:8.1f} MB  median {r:.3f} s of {args.repeat}  {mb / r:7.1f} MB/s")
        print(f"meshio write .inp      {wmb:8.1f} MB  median {w:.3f} s of {args.repeat}  {wmb / w:7.1f} MB/s")
        print(f"femesh write .inp / meshio write .inp: {femesh_inp / (wmb / w):.1f}x")


if __name__ == "__main__":
    main()
