#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Hardware counters of one chutewear run per particle-step: `perf stat` (instructions,
cycles, task clock) of `chutewear run CASE`, divided by Σ particles over the steps (the
summary's particle_steps_per_second × wall_time). Counts are of the whole process (set-up
included); instructions, unlike wall time, barely move when other work shares the machine:
the A/B figure to quote on a busy machine next to the CPU time. Where the machine hides the
counters (many virtual machines), only the CPU time is printed.
    perf_counts.py CASE.yaml [--threads 1] [--chutewear BIN] [--repeat 1]
Needs: perf (Debian linux-perf) with perf_event_paranoid ≤ 2.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, ".."))


def one_run(binary, case, threads):
    with tempfile.TemporaryDirectory(prefix="perf_counts_") as out:
        stat = os.path.join(out, "stat.csv")
        subprocess.run(["perf", "stat", "-x", ",", "-o", stat, "-e",
                        "instructions,cycles,task-clock", binary, "run", case, "--out",
                        os.path.join(out, "run"), "--threads", str(threads), "--quiet",
                        "--no-report"], check=True, stdout=subprocess.DEVNULL)
        counts = {}
        for line in open(stat):
            f = line.strip().split(",")
            if len(f) > 2 and f[0] and f[0][0].isdigit():
                counts[f[2].split(":")[0]] = float(f[0])
        s = json.load(open(os.path.join(out, "run", "summary.json")))
        wall = s["wall_time"]["value"]
        steps = s["particle_steps_per_second"] * wall
        return counts, steps, wall


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--chutewear", default=os.path.join(ROOT, "build", "chutewear"))
    a = ap.parse_args()
    for _ in range(a.repeat):
        c, steps, wall = one_run(a.chutewear, a.case, a.threads)
        line = "%.4g particle-steps, loop %.2f s wall, %.3f µs CPU per particle-step" % (
            steps, wall, 1e3 * c["task-clock"] / steps)
        if "instructions" in c and "cycles" in c:  # virtual machines often hide the counters
            line += ", %.0f instructions, %.0f cycles (IPC %.2f)" % (
                c["instructions"] / steps, c["cycles"] / steps, c["instructions"] / c["cycles"])
        else:
            line += " (no hardware counters on this machine)"
        print(line)
        sys.stdout.flush()


if __name__ == "__main__":
    main()
