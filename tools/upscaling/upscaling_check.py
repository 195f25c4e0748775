#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The particle-upscaling check (docs/validation.md, "Particle upscaling"): runs the chute
slice of cases/upscaling-slice/case.yaml (spheres of r = 3 mm × s) or, with --clumps,
cases/upscaling-slice/clumps.yaml (the coal preset's 9-sphere lumps at `scale: s`) at scale
factors s (s³ fewer lumps at the same mass rate) and feed seeds, measures each run over the
steady window and prints the table of deviations from the first s.

    python3 tools/upscaling/upscaling_check.py --bin build/chutewear --out /tmp/upscaling

writes OUT/s<s>_seed<k>/ (case.yaml and its results) and OUT/table.json, prints the Markdown
table. Defaults: s = 1 2 3, seeds 1 2 3, 1.5 s of flow, window 0.6-1.5 s, 1 thread (spheres:
about 4 CPU-minutes; the clumps' s = 1 costs ~30 CPU-minutes per simulated second, see
docs/validation.md for the shortened command).
"""
import argparse
import json
import math
import os
import resource
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from scaled_case import scaled_case_text  # noqa: E402
from slice_metrics import batch_means, measure  # noqa: E402

ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
TEMPLATE = os.path.join(ROOT, "cases", "upscaling-slice", "case.yaml")
CLUMP_TEMPLATE = os.path.join(ROOT, "cases", "upscaling-slice", "clumps.yaml")
DENSITY = 1500.0  # the coal preset's (docs/materials.md)
# ξ down the slope from the plate's top edge [m]. The sphere case's feed box lands its stream on
# ξ ≈ 0.12-0.28 m (free flight from its corners, at (1, 0, -2) m/s): the impact zone is the
# three rows of 6 cm cells over 0.12-0.30 m. The clump case's longer, taller box lands it on
# ξ ≈ 0.05-0.38 m: the five rows over 0.06-0.36 m. The stream section, 0.42-0.54 m, is past both
# landings and one cell short of the lower edge.
IMPACT_ZONE = (0.12, 0.30)
CLUMP_IMPACT_ZONE = (0.06, 0.36)
SECTION = (0.42, 0.54)
M_PER_S_TO_UM_PER_H = 1e6 * 3600.0

# (key, label, unit, factor to the unit, expected scaling exponent: X ∝ s^k; None: not a law)
QUANTITIES = [
    ("removed_mass_rate", "mass flow over the lower edge", "kg/s", 1.0, 0),
    ("section_mass_flow", "mass flow in the section", "kg/s", 1.0, 0),
    ("section_speed", "stream speed (mass mean)", "m/s", 1.0, 0),
    ("section_depth", "stream depth 2⟨ζ⟩", "mm", 1e3, 0),
    ("section_holdup", "mass per plate area", "kg/m²", 1.0, 0),
    ("plate_pressure", "mean pressure, plate", "Pa", 1.0, 0),
    ("zone_pressure", "mean pressure, impact zone", "Pa", 1.0, 0),
    ("plate_wear_rate", "wear depth rate, plate", "µm/h", M_PER_S_TO_UM_PER_H, 0),
    ("zone_wear_rate", "wear depth rate, impact zone", "µm/h", M_PER_S_TO_UM_PER_H, 0),
    ("plate_normal_power", "normal energy / area / s, plate", "W/m²", 1.0, 0),
    ("zone_normal_power", "normal energy / area / s, impact zone", "W/m²", 1.0, 0),
    ("plate_tangential_power", "tangential energy / area / s, plate", "W/m²", 1.0, 0),
    ("zone_tangential_power", "tangential energy / area / s, impact zone", "W/m²", 1.0, 0),
    ("zone_mean_impact_speed", "mean impact speed, impact zone", "m/s", 1.0, None),
    ("plate_impact_rate", "impacts / area / s, plate", "1/(m² s)", 1.0, -3),
    ("mesh_contacts", "sphere–plate contacts (mean)", "—", 1.0, -2),
    ("peak_pressure", "peak one-step pressure (max over triangles)", "Pa", 1.0, 2),
]


def measure_kw(clumps=False):
    """The `measure` arguments of the sphere family, or of the clump family."""
    return {"density": DENSITY, "impact_zone": CLUMP_IMPACT_ZONE if clumps else IMPACT_ZONE,
            "section": SECTION}


def run_case(binary, out, scale, seed, end_time, threads, clumps=False):
    """Writes and runs one member of the family; returns its results folder."""
    os.makedirs(out, exist_ok=True)
    with open(CLUMP_TEMPLATE if clumps else TEMPLATE) as f:
        text = scaled_case_text(f.read(), scale, end_time=end_time, seed=seed,
                                name="upscaling-%s-s%g-seed%d"
                                % ("clumps" if clumps else "spheres", scale, seed))
    case = os.path.join(out, "case.yaml")
    with open(case, "w") as f:
        f.write(text)
    results = os.path.join(out, "results")
    # Passive OpenMP waiting: on a shared machine a spinning thread waiting for a descheduled
    # partner burns CPU (2 active-waiting threads took ~15× the CPU time of 1 thread here).
    env = dict(os.environ, OMP_WAIT_POLICY=os.environ.get("OMP_WAIT_POLICY", "PASSIVE"))
    subprocess.run([binary, "run", case, "--out", results, "--quiet", "--threads",
                    str(threads)], check=True, env=env)
    return results


def run_summary(results):
    with open(os.path.join(results, "summary.json")) as f:
        s = json.load(f)
    (feed,) = s["mass_balance"]["factories"]
    return {"time_step": s["time_step"]["value"], "steps": s["steps"],
            "wall_time": s["wall_time"]["value"], "particles_end": s["particles"],
            "feed_shortfall": feed["shortfall"]}


def mean_sd(values):
    v = np.asarray(values, dtype=float)
    return float(v.mean()), float(v.std(ddof=1)) if len(v) > 1 else 0.0


def markdown_table(table, scales):
    ref = scales[0]
    head = "| quantity | unit | s = %g (± sd over seeds) |" % ref
    rule = "|---|---|---|"
    for s in scales[1:]:
        head += " s = %g | deviation | expected |" % s
        rule += "---|---|---|"
    lines = [head, rule]
    for key, label, unit, factor, k in QUANTITIES:
        m1, sd1 = table[str(ref)][key]
        row = "| %s | %s | %.4g ± %.2g |" % (label, unit, m1 * factor, sd1 * factor)
        for s in scales[1:]:
            ms, sds = table[str(s)][key]
            ratio = ms / m1 if m1 else math.nan
            if k == 0:
                expect = "same"
                dev = "%+.1f %%" % (100.0 * (ratio - 1.0))
            else:
                expect = ("—" if k is None else "× s^%d = %.3g" % (k, s ** k))
                dev = "× %.3g" % ratio
            row += " %.4g ± %.2g | %s | %s |" % (ms * factor, sds * factor, dev, expect)
        lines.append(row)
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bin", required=True, help="the chutewear executable")
    ap.add_argument("--out", required=True, help="work folder")
    ap.add_argument("--scales", type=float, nargs="+", default=[1, 2, 3])
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--reference-seeds", type=int, nargs="+",
                    help="seeds at the first scale, the costliest runs (default: --seeds)")
    ap.add_argument("--clumps", action="store_true",
                    help="the coal-clump family (cases/upscaling-slice/clumps.yaml)")
    ap.add_argument("--end", type=float, default=1.5, help="end time [s]")
    ap.add_argument("--window", type=float, nargs=2, default=[0.6, 1.5])
    ap.add_argument("--batches", type=int, default=3, help="batch means within a run")
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--measure-only", action="store_true", help="reuse existing results")
    a = ap.parse_args()
    kw = measure_kw(a.clumps)
    runs, table = {}, {}
    for s in a.scales:
        per_seed = []
        seeds = a.reference_seeds if s == a.scales[0] and a.reference_seeds else a.seeds
        for seed in seeds:
            out = os.path.join(a.out, "s%g_seed%d" % (s, seed))
            results = os.path.join(out, "results")
            if not a.measure_only:
                results = run_case(a.bin, out, s, seed, a.end, a.threads, a.clumps)
            m = measure(results, tuple(a.window), **kw)
            batches = batch_means(results, tuple(a.window), a.batches, **kw)
            summary = run_summary(results)
            runs["s%g_seed%d" % (s, seed)] = {"summary": summary, "window": m,
                                              "batches": batches}
            per_seed.append(m)
            print("s = %g seed %d: %s" % (s, seed, json.dumps(summary)), flush=True)
            if summary["feed_shortfall"]:
                print("warning: s = %g seed %d: the feed fell short of its mass rate"
                      % (s, seed), flush=True)
        table[str(s)] = {key: mean_sd([m[key] for m in per_seed]) for key, *_ in QUANTITIES}
    cpu = resource.getrusage(resource.RUSAGE_CHILDREN)
    result = {"scales": a.scales, "seeds": a.seeds, "reference_seeds": a.reference_seeds,
              "clumps": a.clumps, "end": a.end, "window": a.window,
              "impact_zone": kw["impact_zone"], "section": SECTION, "runs": runs, "table": table,
              "cpu_seconds": cpu.ru_utime + cpu.ru_stime}
    with open(os.path.join(a.out, "table.json"), "w") as f:
        json.dump(result, f, indent=1)
    print(markdown_table(table, a.scales))
    print("CPU time of the runs: %.0f s" % result["cpu_seconds"])


if __name__ == "__main__":
    main()
