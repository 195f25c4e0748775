#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""How many cores' worth of CPU time this machine gives N busy processes at once: the ceiling of
any N-thread speed-up measured on it. A virtual machine whose host is shared can deliver less
than its vCPU count (its steal time is not always reported) — read a scaling figure against
this. Each process spins for SECONDS and reports the CPU time it got; their sum over the wall
time is the capacity.
    core_capacity.py [--processes N (default: the CPUs of the affinity mask)] [--seconds 1]
                     [--repeat 3]
"""
import argparse
import multiprocessing
import os
import time


def spin(seconds, out):
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        pass
    out.put(time.process_time())


def capacity(processes, seconds):
    out = multiprocessing.Queue()
    start = time.monotonic()
    workers = [multiprocessing.Process(target=spin, args=(seconds, out)) for _ in range(processes)]
    for w in workers:
        w.start()
    cpu = [out.get() for _ in workers]
    for w in workers:
        w.join()
    return sum(cpu) / (time.monotonic() - start), cpu


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--processes", type=int, default=len(os.sched_getaffinity(0)))
    ap.add_argument("--seconds", type=float, default=1.0)
    ap.add_argument("--repeat", type=int, default=3)
    a = ap.parse_args()
    for r in range(a.repeat):
        cores, cpu = capacity(a.processes, a.seconds)
        print("round %d: %d busy processes got %.2f cores' worth (CPU s each: %s)"
              % (r + 1, a.processes, cores, ", ".join("%.2f" % c for c in cpu)))


if __name__ == "__main__":
    main()
