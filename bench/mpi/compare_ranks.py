#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""One case over MPI ranks against threads and against LIGGGHTS 3.8 (issue 18).

Runs a benchmark shared with LIGGGHTS in five layouts, REPEAT times each, interleaved:
chutewear on 1 rank × 1 thread, 1 rank × 2 threads and 2 ranks × 1 thread (`mpirun -np 2`),
LIGGGHTS on 1 rank and on 2 ranks (`mpirun -np 2`). The cases: `settle` (../shared/bench/settle,
SIZE spheres) and `chute` (../shared/bench/chute: a fed stream on a wearing plate, with an
outflow). Prints a Markdown table of each layout's median throughput of the time loop
(particle-steps per second), its spread, the speed-up over its own one-core run, the ratio to
LIGGGHTS on the same core count and, for settle, the peak memory per particle: the sum of the
processes' peak resident sets (VmHWM, by /usr/bin/time), for MPI each rank's own, measured by
running /usr/bin/time inside mpirun (mpirun's own memory not counted, as a one-rank run has
none), over the particle count.
    compare_ranks.py [--case settle] [--size 200k] [--steps 1000] [--repeat 2] [--chutewear BIN]
Needs: liggghts, mpirun (Debian liggghts, openmpi-bin), /usr/bin/time (Debian time).
"""
import argparse
import importlib.util
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
MPIRUN = ["mpirun", "--allow-run-as-root", "-np", "2"]


def bench_module(case):
    """bench/CASE/compare_liggghts.py, for its LIGGGHTS runner and shared-case paths."""
    path = os.path.join(ROOT, "bench", case, "compare_liggghts.py")
    spec = importlib.util.spec_from_file_location("compare_" + case, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def run_chutewear(binary, workdir, case_file, ranks, threads):
    out = os.path.join(workdir, "out_%dx%d" % (ranks, threads))
    cmd = [binary, "run", case_file, "--out", out, "--threads", str(threads), "--quiet"]
    # Inside mpirun: each rank's own peak (summed), not the largest one's.
    p, rss, processes = bench_module("settle").timed(cmd, workdir, MPIRUN if ranks > 1 else None)
    s = json.load(open(os.path.join(out, "summary.json")))
    if s.get("mpi_ranks", 1) != ranks:
        sys.exit("chutewear ran on %s ranks, not %d" % (s.get("mpi_ranks"), ranks))
    shutil.rmtree(out)
    if processes != ranks:
        sys.exit("expected %d peak memory figures, got %d" % (ranks, processes))
    return s["particle_steps_per_second"], rss


def prepare(case, size, steps, work):
    """Writes the case into `work`; returns (chutewear case file, LIGGGHTS runner(ranks) ->
    (rate, peak RSS KiB or None), particle count for memory or None)."""
    m = bench_module(case)
    if case == "settle":
        n = m.SIZES[size]
        subprocess.run([sys.executable, os.path.join(ROOT, "bench", "settle", "make_case.py"),
                        size, work, "--steps", str(steps)], check=True,
                       stdout=subprocess.DEVNULL)
        shutil.copy(os.path.join(m.SHARED, "in.settle"), work)
        return "settle_%d.yaml" % n, lambda ranks: m.run_liggghts(work, n, ranks, steps), n
    subprocess.run([sys.executable, os.path.join(ROOT, "bench", "chute", "make_case.py"), work,
                    "--steps", str(steps)], check=True, stdout=subprocess.DEVNULL)
    shutil.copy(os.path.join(m.SHARED, "in.chute"), work)
    return "chute.yaml", lambda ranks: (m.run_liggghts(work, ranks, steps)[1], None), None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--case", default="settle", choices=["settle", "chute"])
    ap.add_argument("--size", default="200k", choices=["10k", "50k", "200k"])
    ap.add_argument("--steps", type=int, default=1000)
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--chutewear", default=os.path.join(ROOT, "build", "chutewear"))
    a = ap.parse_args()
    work = tempfile.mkdtemp(prefix="ranks_%s_" % a.case)
    case_file, liggghts, n = prepare(a.case, a.size, a.steps, work)
    binary = os.path.abspath(a.chutewear)
    layouts = [("chutewear", 1, 1), ("chutewear", 1, 2), ("chutewear", 2, 1),
               ("LIGGGHTS", 1, 1), ("LIGGGHTS", 2, 1)]
    rates = {l: [] for l in layouts}
    mems = {l: [] for l in layouts}
    for _ in range(a.repeat):
        for layout in layouts:
            code, ranks, threads = layout
            if code == "chutewear":
                r, m = run_chutewear(binary, work, case_file, ranks, threads)
            else:
                r, m = liggghts(ranks)
            rates[layout].append(r)
            mems[layout].append(m)
            print("  %s %d rank(s) x %d thread(s): %.3g particle-steps/s" %
                  (code, ranks, threads, r), file=sys.stderr)
    shutil.rmtree(work)
    med = {l: statistics.median(v) for l, v in rates.items()}
    what = "settle %s" % a.size if a.case == "settle" else "chute"
    print("%s, %d steps, %d runs per layout, interleaved\n" % (what, a.steps, a.repeat))
    print("| code | ranks × threads | M particle-steps/s (min–max) | speed-up over 1 core | "
          "ratio to LIGGGHTS, same cores | peak RSS [B/particle] |")
    print("|---|---|---|---|---|---|")
    for layout in layouts:
        code, ranks, threads = layout
        one = med[(code, 1, 1)]
        peer = med[("LIGGGHTS", ranks * threads, 1)]
        memory = "%.0f" % (max(mems[layout]) * 1024 / n) if n else "—"
        print("| %s | %d × %d | %.2f (%.2f–%.2f) | %.2f | %.2f | %s |" %
              (code, ranks, threads, med[layout] / 1e6, min(rates[layout]) / 1e6,
               max(rates[layout]) / 1e6, med[layout] / one, med[layout] / peer, memory))


if __name__ == "__main__":
    main()
