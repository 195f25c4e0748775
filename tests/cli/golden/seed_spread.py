#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The golden transfer chute's key numbers over feed seeds 1..N: runs the golden test's
shortened case (test_cli_transfer_chute.py, SHORT_HOPPER) with each seed, two at a time, and
prints per key the mean, the sample standard deviation sigma of one run, the band
(--sigmas x sigma) relative to the mean, seed 1's distance from the mean in sigmas and the
Shapiro-Wilk p-value of the seeds' values (the shape check: a small p says the spread is not
near-normal and the band's probability below does not hold). With --write it (re)writes
transfer_chute_short.json from these runs: the reference of each key is the mean, its relative
tolerance the band (docs/validation.md, "The golden numbers: a mean over feed seeds"). The
golden test runs seed 1 alone, one run of the distribution.
Usage, from the repository root (Debian's python3, which has VTK and SciPy):
    /usr/bin/python3 tests/cli/golden/seed_spread.py build/chutewear [--seeds 16] [--write]
About 70 s of one core per seed.
"""
import argparse
import concurrent.futures
import json
import math
import os
import subprocess
import sys
import tempfile

from scipy import stats

HERE = os.path.dirname(os.path.abspath(__file__))
CLI = os.path.dirname(HERE)
ROOT = os.path.dirname(os.path.dirname(CLI))
GOLDEN = os.path.join(HERE, "transfer_chute_short.json")

# The keys of summary.json the golden test compares (section.name). The wear depth's 95th
# percentile over the area rather than its maximum: in the 0.25 s window the deepest point is
# one or two impacts, spread 24 % and skewed; the percentile's is 7 % and near-normal.
KEYS = [
    "chute.wear_volume",
    "chute.p95_wear_depth",
    "chute.normal_energy",
    "chute.tangential_energy",
    "chute.whole_run_mean_pressure",
    "chute.peak_pressure",
    "chute.max_displacement",
    "chute.max_von_mises",
    "chute.impacts",
    "mass_balance.fed_mass",
    "mass_balance.removed_mass",
]
# A band wider than this (relative) lets a key catch gross changes only; the file says which.
WIDE = 0.5
# A key whose seeds agree to this relative spread is deterministic (the fed mass: the feed
# draws lumps until the mass is reached); it keeps this tolerance.
EXACT = 1e-6


def flat(summary, prefix=""):
    """summary.json's numbers as {"section.name": value} (a {"value": ...} entry by its value)."""
    out = {}
    for k, v in summary.items():
        if isinstance(v, dict) and "value" in v:
            v = v["value"]
        if isinstance(v, dict):
            out.update(flat(v, prefix + k + "."))
        elif isinstance(v, (int, float)) and not isinstance(v, bool):
            out[prefix + k] = v
    return out


def numbers(binary, seed, cache):
    """summary.json's numbers of one run of the shortened case with feed seed `seed`; kept in
    (and taken again from) cache/seed_N.json when a cache folder is given."""
    kept = os.path.join(cache, "seed_%d.json" % seed) if cache else None
    if kept and os.path.exists(kept):
        with open(kept) as f:
            return json.load(f)
    os.environ.setdefault("CHUTEWEAR_ROOT", ROOT)
    os.environ["CHUTEWEAR_BIN"] = os.path.abspath(binary)
    sys.path.insert(0, CLI)
    import test_cli_transfer_chute as t
    text = t.SHORT_HOPPER.replace("seed: 1}", "seed: %d}" % seed)
    with tempfile.TemporaryDirectory() as d:
        case = t.write_case(d, text)
        out = os.path.join(d, "out")
        r = subprocess.run([binary, "run", case, "--out", out, "--quiet", "--threads", "1"],
                           capture_output=True, text=True)
        if r.returncode != 0:
            raise SystemExit("seed %d: exit %d\n%s" % (seed, r.returncode, r.stderr))
        with open(os.path.join(out, "summary.json")) as f:
            values = flat(json.load(f))
    if kept:
        with open(kept, "w") as f:
            json.dump(values, f)
    return values


def spread(samples, sigmas):
    """Mean, sample standard deviation, relative tolerance and the probability that one more
    run of a normal spread falls outside the band: (x - mean) / (s sqrt(1 + 1/N)) follows
    Student's t with N - 1 degrees of freedom (the prediction interval of a new observation,
    e.g. Hahn & Meeker, Statistical Intervals, 1991, sec. 4.5)."""
    n = len(samples)
    mean = sum(samples) / n
    s = math.sqrt(sum((x - mean) ** 2 for x in samples) / (n - 1))
    if s <= EXACT * abs(mean):
        return mean, s, EXACT, 0.0
    p_out = 2 * stats.t.sf(sigmas / math.sqrt(1 + 1 / n), n - 1)
    return mean, s, sigmas * s / abs(mean), p_out


def commit(binary):
    """The git commit of the checkout the binary was built in (its build folder's parent)."""
    tree = os.path.dirname(os.path.dirname(os.path.abspath(binary)))
    r = subprocess.run(["git", "-C", tree, "rev-parse", "HEAD"], capture_output=True, text=True)
    dirty = subprocess.run(["git", "-C", tree, "status", "--porcelain", "--untracked-files=no",
                            "--", "src"], capture_output=True, text=True).stdout.strip()
    return r.stdout.strip() + ("-dirty" if dirty else "")


def write(binary, runs, sigmas, table):
    seeds = sorted(runs)
    wide = [k for k in KEYS if table[k][2] > WIDE]
    exact = [k for k in KEYS if table[k][1] <= EXACT * abs(table[k][0])]
    about = (
        "Key numbers of the shortened default transfer chute "
        "(tests/cli/test_cli_transfer_chute.py: SHORT_HOPPER), 1 thread. The flow is chaotic: "
        "a change of seed, instruction set or summation order (round-off) acts like a new feed "
        "seed. So each value is the mean over feed seeds %d..%d of the binary at `commit`, "
        "`sigma` the sample standard deviation of one run, and each relative tolerance "
        "%g sigma / |mean|. The test runs seed 1 alone, one run of that spread: a run outside "
        "the band of a key (probability `p_outside` for a normal spread, Student's t "
        "prediction interval; Shapiro-Wilk p of the seeds in `shapiro_p`) says the physics "
        "moved, not the last bits. Bands over %d %% (%s: a maximum over the chute or a count "
        "of some 27 particles in a 0.25 s window) catch gross changes only. Deterministic "
        "over the seeds, tolerance %g: %s. Written by "
        "`/usr/bin/python3 tests/cli/golden/seed_spread.py BINARY --seeds %d --write`, never "
        "by hand; regenerate when a change of the model is intended, and say why in the "
        "commit (docs/validation.md, \"The golden numbers: a mean over feed seeds\")."
        % (seeds[0], seeds[-1], sigmas, 100 * WIDE, ", ".join(wide), EXACT, ", ".join(exact),
           len(seeds)))
    golden = {
        "about": about,
        "commit": commit(binary),
        "seeds": seeds,
        "sigmas": sigmas,
        "values": {k: table[k][0] for k in KEYS},
        "sigma": {k: table[k][1] for k in KEYS},
        "relative_tolerance": {k: table[k][2] for k in KEYS},
        "p_outside": {k: table[k][3] for k in KEYS},
        "shapiro_p": {k: table[k][4] for k in KEYS},
        "runs": {k: [runs[s][k] for s in seeds] for k in KEYS},
    }
    with open(GOLDEN, "w") as f:
        json.dump(golden, f, indent=2)
        f.write("\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binary")
    ap.add_argument("--seeds", type=int, default=16)
    ap.add_argument("--sigmas", type=float, default=5.0,
                    help="the tolerance in sample standard deviations of one run")
    ap.add_argument("--write", action="store_true",
                    help="rewrite transfer_chute_short.json from these runs")
    ap.add_argument("--cache", help="a folder keeping each seed's numbers, reused if there")
    a = ap.parse_args()
    seeds = list(range(1, a.seeds + 1))
    if a.cache:
        os.makedirs(a.cache, exist_ok=True)
    with concurrent.futures.ProcessPoolExecutor(2) as pool:
        runs = dict(zip(seeds, pool.map(numbers, [a.binary] * len(seeds), seeds,
                                        [a.cache] * len(seeds))))
    table = {}
    print("| key | mean | sigma | band (%g sigma) | seed 1 | p outside | Shapiro-Wilk p |"
          % a.sigmas)
    print("|---|---|---|---|---|---|---|")
    for key in KEYS:
        samples = [runs[s][key] for s in seeds]
        mean, s, tol, p_out = spread(samples, a.sigmas)
        shapiro = stats.shapiro(samples).pvalue if s > EXACT * abs(mean) else 1.0
        table[key] = (mean, s, tol, p_out, shapiro)
        z = (runs[1][key] - mean) / s if s > 0 else 0.0
        print("| `%s` | %.4g | %.3g | ±%.1f %% | %+.2f sigma | %.1e | %.2f |" %
              (key, mean, s, 100 * tol, z, p_out, shapiro))
    if a.write:
        write(a.binary, runs, a.sigmas, table)
        print("wrote", GOLDEN)


if __name__ == "__main__":
    main()
