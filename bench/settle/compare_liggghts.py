#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Settle benchmark: chutewear against LIGGGHTS 3.8 on the same generated positions.

For each size, runs both codes on 1 and 2 cores (chutewear: OpenMP threads; LIGGGHTS: MPI
ranks), REPEAT times each, interleaved, and prints a Markdown table of the median
particle-steps per second of the time loop, the ratio, and the peak memory per particle.
    compare_liggghts.py [--sizes 10k 50k] [--steps 20000] [--repeat 2] [--chutewear BIN]
Needs: liggghts, mpirun (Debian liggghts, openmpi-bin), /usr/bin/time (Debian time).
"""
import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
SHARED = os.path.normpath(os.path.join(ROOT, "..", "shared", "bench", "settle"))
SIZES = {"10k": 10000, "50k": 50000, "200k": 200000}


# Each process writes its own peak resident set (/usr/bin/time's %M, KiB) to its own file:
# under mpirun the ranks share one stderr, where their lines can interleave.
PEAK_FILE = "peak_rss_kib"
TIME = ["sh", "-c", 'exec /usr/bin/time -f %M -o "$0.${OMPI_COMM_WORLD_RANK:-0}" "$@"', PEAK_FILE]


def timed(cmd, cwd, mpi=None):
    """Runs cmd (under `mpi`, an mpirun command line, when given) with the sum of its processes'
    peak memory: /usr/bin/time around the program, inside mpirun, so that each rank's own peak
    is counted (mpirun's is not: one rank runs without it). Returns (process, KiB, processes)."""
    for f in os.listdir(cwd):
        if f.startswith(PEAK_FILE + "."):
            os.remove(os.path.join(cwd, f))
    p = subprocess.run((mpi or []) + TIME + cmd, cwd=cwd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("failed: %s\n%s" % (" ".join(cmd), p.stderr[-2000:]))
    peaks = []
    for f in sorted(os.listdir(cwd)):
        if f.startswith(PEAK_FILE + "."):
            # The last line: /usr/bin/time writes a "Command exited…" line first on failure.
            peaks.append(int(open(os.path.join(cwd, f)).read().split()[-1]))
            os.remove(os.path.join(cwd, f))
    return p, sum(peaks), len(peaks)


def run_chutewear(binary, workdir, n, threads, steps):
    out = os.path.join(workdir, "out_%d" % threads)
    p, rss, _ = timed([binary, "run", "settle_%d.yaml" % n, "--out", out, "--threads",
                       str(threads), "--quiet"], workdir)
    s = json.load(open(os.path.join(out, "summary.json")))
    return s["particle_steps_per_second"], rss


def run_liggghts(workdir, n, ranks, steps):
    cmd = ["liggghts", "-in", "in.settle", "-var", "N", str(n), "-var", "STEPS", str(steps),
           "-log", "log.%d" % ranks, "-screen", "none"]
    mpi = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)]
    p, rss, _ = timed(cmd, workdir, mpi if ranks > 1 else None)
    log = open(os.path.join(workdir, "log.%d" % ranks)).read()
    loop = float(re.search(r"Loop time of (\S+)", log).group(1))
    return n * steps / loop, rss  # for MPI the sum of the ranks' peaks


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", nargs="+", default=["10k", "50k"], choices=sorted(SIZES))
    ap.add_argument("--steps", type=int, default=20000)
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--chutewear", default=os.path.join(ROOT, "build", "chutewear"))
    a = ap.parse_args()
    rows = []
    for size in a.sizes:
        n = SIZES[size]
        work = tempfile.mkdtemp(prefix="settle_%s_" % size)
        subprocess.run([sys.executable, os.path.join(HERE, "make_case.py"), size, work,
                        "--steps", str(a.steps)], check=True, stdout=subprocess.DEVNULL)
        shutil.copy(os.path.join(SHARED, "in.settle"), work)
        for cores in (1, 2):
            cw, lg, cw_mem, lg_mem = [], [], [], []
            for _ in range(a.repeat):
                r, m = run_chutewear(a.chutewear, work, n, cores, a.steps)
                cw.append(r)
                cw_mem.append(m)
                r, m = run_liggghts(work, n, cores, a.steps)
                lg.append(r)
                lg_mem.append(m)
                print("  %s cores=%d chutewear %.3g  liggghts %.3g" % (size, cores, cw[-1],
                                                                      lg[-1]), file=sys.stderr)
            rows.append((n, cores, statistics.median(cw), statistics.median(lg),
                         max(cw_mem) * 1024 / n, max(lg_mem) * 1024 / n))
        shutil.rmtree(work)
    print("| N | cores | chutewear [Mp-steps/s] | LIGGGHTS [Mp-steps/s] | ratio | "
          "chutewear peak RSS [B/particle] | LIGGGHTS peak RSS [B/particle] |")
    print("|---|---|---|---|---|---|---|")
    for n, cores, cw, lg, cm, lm in rows:
        print("| %d | %d | %.2f | %.2f | %.2f | %.0f | %.0f |" % (n, cores, cw / 1e6, lg / 1e6,
                                                              cw / lg, cm, lm))
    for n in sorted({r[0] for r in rows}):
        one = [r for r in rows if r[0] == n and r[1] == 1][0]
        two = [r for r in rows if r[0] == n and r[1] == 2][0]
        print("\nN = %d: speed-up 1 → 2 cores: chutewear %.2f×, LIGGGHTS %.2f×" %
              (n, two[2] / one[2], two[3] / one[3]))


if __name__ == "__main__":
    main()
