#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Thread scaling of the DEM solver on this machine: the settle benchmark (bench/settle) run on
1, 2, 4, … threads up to the core count (and the core count itself), REPEAT times each,
interleaved, with the median throughput, the speed-up over one thread and the parallel
efficiency (speed-up / threads). Results are bitwise the same for every thread count; the run
checks that the final timeseries rows agree.
    scaling.py [--size 50k] [--steps 5000] [--repeat 2] [--max-threads N] [--chutewear BIN]
             [--case CASE.yaml]     (another case instead of the settle one)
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


def thread_counts(max_threads):
    counts, t = [], 1
    while t < max_threads:
        counts.append(t)
        t *= 2
    return counts + [max_threads]


def run(binary, case, out, threads):
    subprocess.run([binary, "run", case, "--out", out, "--threads", str(threads), "--quiet",
                    "--no-report"], check=True, stdout=subprocess.DEVNULL)
    s = json.load(open(os.path.join(out, "summary.json")))
    last = open(os.path.join(out, "timeseries.csv")).read().strip().splitlines()[-1]
    return s["particle_steps_per_second"], last


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--size", default="50k", choices=["10k", "50k", "200k"])
    ap.add_argument("--steps", type=int, default=5000)
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--max-threads", type=int, default=os.cpu_count())
    ap.add_argument("--chutewear", default=os.path.join(ROOT, "build", "chutewear"))
    ap.add_argument("--case", help="a case file to run instead of the settle benchmark")
    a = ap.parse_args()
    work = tempfile.mkdtemp(prefix="scaling_")
    case = a.case
    if case is None:
        case = subprocess.run([sys.executable, os.path.join(ROOT, "bench", "settle", "make_case.py"),
                               a.size, work, "--steps", str(a.steps)], check=True,
                              capture_output=True, text=True).stdout.strip()
    counts = thread_counts(a.max_threads)
    rates = {t: [] for t in counts}
    finals = {}
    for k in range(a.repeat):
        for t in counts:
            r, last = run(a.chutewear, case, os.path.join(work, "t%d_%d" % (t, k)), t)
            rates[t].append(r)
            finals[t] = last
            print("  threads %d: %.3g particle-steps/s" % (t, r), file=sys.stderr)
    shutil.rmtree(work)
    one = statistics.median(rates[1])
    print("| threads | M particle-steps/s (runs) | speed-up | efficiency |")
    print("|---|---|---|---|")
    for t in counts:
        m = statistics.median(rates[t])
        runs = ", ".join("%.2f" % (r / 1e6) for r in rates[t])
        print("| %d | %.2f (%s) | %.2f | %.0f %% |" % (t, m / 1e6, runs, m / one, 100 * m / one / t))
    if len(set(finals.values())) != 1:
        sys.exit("the final timeseries rows differ between thread counts")


if __name__ == "__main__":
    main()
