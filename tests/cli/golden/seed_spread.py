#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""How far the golden transfer chute's key numbers move with the feed seed: runs the golden
test's shortened case (test_cli_transfer_chute.py, SHORT_HOPPER) with seeds 1..N, two at a
time, and prints, per key of transfer_chute_short.json, the reference, the other seeds' range,
the range over all seeds relative to the reference and the tolerance (docs/validation.md,
"The golden numbers' tolerances"). A binary that reproduces the reference gives seed 1's
numbers exactly. Usage, from the repository root (Debian's python3, which has VTK):
    /usr/bin/python3 tests/cli/golden/seed_spread.py build/chutewear [--seeds 9]
About 70 s of one core per seed.
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
CLI = os.path.dirname(HERE)
GOLDEN = os.path.join(HERE, "transfer_chute_short.json")


def numbers(binary, seed):
    """The golden keys of one run of the shortened case with feed seed `seed`."""
    os.environ.setdefault("CHUTEWEAR_ROOT", os.path.dirname(os.path.dirname(CLI)))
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
            summary = json.load(f)
    values = {}
    for key in json.load(open(GOLDEN))["values"]:
        section, name = key.split(".")
        v = summary[section][name]
        values[key] = v["value"] if isinstance(v, dict) else v
    return values


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binary")
    ap.add_argument("--seeds", type=int, default=9)
    a = ap.parse_args()
    golden = json.load(open(GOLDEN))
    with concurrent.futures.ProcessPoolExecutor(2) as pool:
        runs = dict(zip(range(1, a.seeds + 1),
                        pool.map(numbers, [a.binary] * a.seeds, range(1, a.seeds + 1))))
    print("| key | reference | seed 1 | seeds 2–%d | range / reference | tolerance |" % a.seeds)
    print("|---|---|---|---|---|---|")
    for key, ref in golden["values"].items():
        others = [runs[s][key] for s in range(2, a.seeds + 1)]
        every = [runs[s][key] for s in runs]
        spread = (max(every) - min(every)) / abs(ref)
        print("| `%s` | %.4g | %.4g | %.4g–%.4g | %.0f %% | %.0f %% |" %
              (key, ref, runs[1][key], min(others), max(others), 100 * spread,
               100 * golden["relative_tolerance"][key]))


if __name__ == "__main__":
    main()
