#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Interleaved A/B of two chutewear binaries on one case by CPU time (user + sys of the finished
process, from wait4), the measure that survives a shared machine better than wall time, and by
the run's wall time (what a second thread gains, and what waiting at its barriers costs).

Runs A, B, A, B, … (--pairs pairs, one thread, --no-report), checks that both end on the same
timeseries row, and prints per pair the CPU and wall time per particle-step of each, the
ratios B/A and each run's voluntary context switches (a thread that sleeps at a barrier or
between parallel regions: the synchronisations, a count the machine's load barely moves), then
the median ratios and their ranges. Usage:
    ab.py CASE.yaml OLD_BINARY NEW_BINARY [--pairs 5] [--threads 1]
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile


def one_run(binary, case, threads, out):
    proc = subprocess.Popen([binary, "run", case, "--out", out, "--threads", str(threads),
                             "--quiet", "--no-report"], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(proc.pid, 0)
    if status != 0:
        raise SystemExit("%s failed (status %d)" % (binary, status))
    s = json.load(open(os.path.join(out, "summary.json")))
    particle_steps = s["particle_steps_per_second"] * s["wall_time"]["value"]
    last_row = open(os.path.join(out, "timeseries.csv")).read().strip().splitlines()[-1]
    cpu = (usage.ru_utime + usage.ru_stime) / particle_steps
    return cpu, s["wall_time"]["value"] / particle_steps, usage.ru_nvcsw, last_row


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case")
    ap.add_argument("old")
    ap.add_argument("new")
    ap.add_argument("--pairs", type=int, default=5)
    ap.add_argument("--threads", type=int, default=1)
    a = ap.parse_args()
    ratios, wall_ratios = [], []
    with tempfile.TemporaryDirectory(prefix="kernel_ab_") as tmp:
        for k in range(a.pairs):
            t_old, w_old, cs_old, row_old = one_run(a.old, a.case, a.threads,
                                                    os.path.join(tmp, "a%d" % k))
            t_new, w_new, cs_new, row_new = one_run(a.new, a.case, a.threads,
                                                    os.path.join(tmp, "b%d" % k))
            ratios.append(t_new / t_old)
            wall_ratios.append(w_new / w_old)
            same = "same final row" if row_old == row_new else "final rows DIFFER"
            print("pair %d: A %.1f ns, B %.1f ns CPU per particle-step, B/A %.3f; wall A %.1f ns, "
                  "B %.1f ns, B/A %.3f; voluntary switches A %d, B %d (%s)" %
                  (k + 1, 1e9 * t_old, 1e9 * t_new, t_new / t_old, 1e9 * w_old, 1e9 * w_new,
                   w_new / w_old, cs_old, cs_new, same), flush=True)
    for name, r in (("CPU", ratios), ("wall", wall_ratios)):
        print("B/A %s time: median %.3f, range %.3f-%.3f over %d pairs" %
              (name, statistics.median(r), min(r), max(r), len(r)))
    print("load average %s" % " ".join(open("/proc/loadavg").read().split()[:3]))


if __name__ == "__main__":
    main()
