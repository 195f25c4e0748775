#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Peak resident memory per particle: chutewear against LIGGGHTS 3.8, one thread / one rank.

Runs the shared settle benchmark (../shared/bench/settle) at each size and the shared chute
benchmark (../shared/bench/chute), both codes on the same generated input and the same step
count, one after the other, and prints a Markdown table of the peak RSS of the whole process
(the kernel's high-water mark, /usr/bin/time's %M: it includes every transient, such as the
neighbour-list rebuild and the spatial sort) in MiB and in bytes per particle. Per particle:
settle's N; the chute's particles present at the end (LIGGGHTS: its last thermo atom count).
Memory does not depend on the machine's load, so this needs no quiet machine.
    run_memory.py [--sizes 10k 50k 200k] [--steps 2000] [--chute-steps 4000] [--no-chute]
                  [--chutewear BIN] [--no-liggghts]
Needs: liggghts (Debian liggghts), /usr/bin/time (Debian time).
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
SHARED = os.path.normpath(os.path.join(ROOT, "..", "shared", "bench"))
SIZES = {"10k": 10000, "50k": 50000, "200k": 200000}


def peak_rss_kib(cmd, cwd):
    """Runs cmd in cwd under /usr/bin/time; returns its peak resident set in KiB."""
    full = ["/usr/bin/time", "-f", "PEAK_RSS_KIB=%M"] + cmd
    p = subprocess.run(full, cwd=cwd, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit("failed: %s\n%s" % (" ".join(cmd), p.stderr[-2000:]))
    return int(re.search(r"PEAK_RSS_KIB=(\d+)", p.stderr).group(1))


def chutewear(binary, work, case):
    """Peak RSS in KiB and the particles at the end of one chutewear run on 1 thread."""
    out = os.path.join(work, "out_chutewear")
    kib = peak_rss_kib([binary, "run", case, "--out", out, "--threads", "1", "--quiet",
                        "--no-report"], work)
    return kib, json.load(open(os.path.join(out, "summary.json")))["particles"]


def liggghts(work, script, variables):
    """Peak RSS in KiB and the atoms of the last thermo line of one LIGGGHTS run, 1 rank."""
    # a screen file, not "none": 3.8 crashes reading an STL with no screen (null FILE*)
    cmd = ["liggghts", "-in", script, "-log", "log.memory", "-screen", "screen.memory"]
    for k, v in variables.items():
        cmd += ["-var", k, str(v)]
    kib = peak_rss_kib(cmd, work)
    log = open(os.path.join(work, "log.memory")).read()
    atoms = [int(m.group(1)) for m in re.finditer(r"^\s*\d+\s+(\d+)\s", log, re.M)]
    return kib, atoms[-1]


def row(name, steps, cw, lg):
    (cw_kib, cw_n), lg_res = cw, lg
    cells = ["%s" % name, "%d" % steps, "%d" % cw_n, "%.1f" % (cw_kib / 1024.0),
             "%.0f" % (cw_kib * 1024.0 / cw_n)]
    if lg_res:
        lg_kib, lg_n = lg_res
        b_cw, b_lg = cw_kib * 1024.0 / cw_n, lg_kib * 1024.0 / lg_n
        cells += ["%d" % lg_n, "%.1f" % (lg_kib / 1024.0), "%.0f" % b_lg,
                  "**%.2f**" % (b_cw / b_lg)]
    print("| " + " | ".join(cells) + " |", flush=True)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", nargs="*", default=["10k", "50k", "200k"], choices=sorted(SIZES))
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--chute-steps", type=int, default=4000)
    ap.add_argument("--no-chute", action="store_true")
    ap.add_argument("--no-liggghts", action="store_true")
    ap.add_argument("--chutewear", default=os.path.join(ROOT, "build", "chutewear"))
    a = ap.parse_args()
    binary = os.path.abspath(a.chutewear)
    print("| case | steps | chutewear particles | chutewear peak RSS [MiB] | chutewear [B/particle] |"
          + ("" if a.no_liggghts else " LIGGGHTS particles | LIGGGHTS peak RSS [MiB] |"
             " LIGGGHTS [B/particle] | ratio |"))
    print("|---" * (5 if a.no_liggghts else 9) + "|", flush=True)
    for size in a.sizes:
        n = SIZES[size]
        work = tempfile.mkdtemp(prefix="memory_settle_%s_" % size)
        subprocess.run([sys.executable, os.path.join(ROOT, "bench", "settle", "make_case.py"),
                        size, work, "--steps", str(a.steps)], check=True,
                       stdout=subprocess.DEVNULL)
        shutil.copy(os.path.join(SHARED, "settle", "in.settle"), work)
        cw = chutewear(binary, work, "settle_%d.yaml" % n)
        lg = None if a.no_liggghts else liggghts(work, "in.settle", {"N": n, "STEPS": a.steps})
        row("settle %s" % size, a.steps, cw, lg)
        shutil.rmtree(work)
    if not a.no_chute:
        work = tempfile.mkdtemp(prefix="memory_chute_")
        subprocess.run([sys.executable, os.path.join(ROOT, "bench", "chute", "make_case.py"),
                        work, "--steps", str(a.chute_steps)], check=True,
                       stdout=subprocess.DEVNULL)
        shutil.copy(os.path.join(SHARED, "chute", "in.chute"), work)
        cw = chutewear(binary, work, "chute.yaml")
        lg = None if a.no_liggghts else liggghts(work, "in.chute", {"STEPS": a.chute_steps})
        row("chute", a.chute_steps, cw, lg)
        shutil.rmtree(work)


if __name__ == "__main__":
    main()
