#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""One case over MPI ranks against threads and against LIGGGHTS 3.8 (issue 18).

Runs the shared settle benchmark (../shared/bench/settle) of SIZE spheres in five layouts,
REPEAT times each, interleaved: chutewear on 1 rank × 1 thread, 1 rank × 2 threads and
2 ranks × 1 thread (`mpirun -np 2`), LIGGGHTS on 1 rank and on 2 ranks (`mpirun -np 2`).
Prints a Markdown table of each layout's median throughput of the time loop (particle-steps
per second), its spread, the speed-up over its own one-core run and the ratio to LIGGGHTS on
the same core count, and the peak memory per particle (per rank × ranks for MPI).
    compare_ranks.py [--size 200k] [--steps 1000] [--repeat 2] [--chutewear BIN]
Needs: liggghts, mpirun (Debian liggghts, openmpi-bin), /usr/bin/time (Debian time).
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "bench", "settle"))
from compare_liggghts import SHARED, SIZES, run_liggghts, timed  # noqa: E402

MPIRUN = ["mpirun", "--allow-run-as-root", "-np", "2"]


def run_chutewear(binary, workdir, n, ranks, threads):
    out = os.path.join(workdir, "out_%dx%d" % (ranks, threads))
    cmd = [binary, "run", "settle_%d.yaml" % n, "--out", out, "--threads", str(threads),
           "--quiet"]
    p, rss = timed((MPIRUN if ranks > 1 else []) + cmd, workdir)
    s = json.load(open(os.path.join(out, "summary.json")))
    if s.get("mpi_ranks", 1) != ranks:
        sys.exit("chutewear ran on %s ranks, not %d" % (s.get("mpi_ranks"), ranks))
    shutil.rmtree(out)
    return s["particle_steps_per_second"], rss * ranks


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--size", default="200k", choices=sorted(SIZES))
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--chutewear", default=os.path.join(ROOT, "build", "chutewear"))
    a = ap.parse_args()
    n = SIZES[a.size]
    work = tempfile.mkdtemp(prefix="ranks_%s_" % a.size)
    subprocess.run([sys.executable, os.path.join(ROOT, "bench", "settle", "make_case.py"),
                    a.size, work, "--steps", str(a.steps)], check=True,
                   stdout=subprocess.DEVNULL)
    shutil.copy(os.path.join(SHARED, "in.settle"), work)
    layouts = [("chutewear", 1, 1), ("chutewear", 1, 2), ("chutewear", 2, 1),
               ("LIGGGHTS", 1, 1), ("LIGGGHTS", 2, 1)]
    rates = {l: [] for l in layouts}
    mems = {l: [] for l in layouts}
    for _ in range(a.repeat):
        for layout in layouts:
            code, ranks, threads = layout
            if code == "chutewear":
                r, m = run_chutewear(a.chutewear, work, n, ranks, threads)
            else:
                r, m = run_liggghts(work, n, ranks, a.steps)
            rates[layout].append(r)
            mems[layout].append(m)
            print("  %s %d rank(s) x %d thread(s): %.3g particle-steps/s" %
                  (code, ranks, threads, r), file=sys.stderr)
    shutil.rmtree(work)
    med = {l: statistics.median(v) for l, v in rates.items()}
    print("settle %s, %d steps, %d runs per layout, interleaved\n" % (a.size, a.steps, a.repeat))
    print("| code | ranks × threads | M particle-steps/s (min–max) | speed-up over 1 core | "
          "ratio to LIGGGHTS, same cores | peak RSS [B/particle] |")
    print("|---|---|---|---|---|---|")
    for layout in layouts:
        code, ranks, threads = layout
        one = med[(code, 1, 1)]
        peer = med[("LIGGGHTS", ranks * threads, 1)]
        print("| %s | %d × %d | %.2f (%.2f–%.2f) | %.2f | %.2f | %.0f |" %
              (code, ranks, threads, med[layout] / 1e6, min(rates[layout]) / 1e6,
               max(rates[layout]) / 1e6, med[layout] / one, med[layout] / peer,
               max(mems[layout]) * 1024 / n))


if __name__ == "__main__":
    main()
