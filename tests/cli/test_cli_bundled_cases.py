# SPDX-License-Identifier: MIT
"""End to end: every bundled case under cases/ runs to completion."""
import json
import os
import re
import tempfile
import unittest

from cli_support import ROOT, run


# Bundled cases too long for this test, each run shortened by its own test module. The curved
# chutes feed 23 kg/s of clumps for up to 3 s, two-way coupled: more than 10 minutes each on one
# core, where test_cli_curved_chute runs each to the stream's first wear on the chute in ~30 s.
SHORTENED_ELSEWHERE = {"transfer-chute": "test_cli_throughput",
                       "transfer-chute-custom": "test_cli_throughput",
                       "disc-tester": "test_cli_calibration", "wear-tester": "test_cli_calibration",
                       "upscaling-slice": "test_upscaling", "liner-life": "test_cli_liner_life",
                       "spoon-chute": "test_cli_curved_chute", "hood-chute": "test_cli_curved_chute"}


class BundledCases(unittest.TestCase):
    def test_every_bundled_case_runs(self):
        cases_dir = os.path.join(ROOT, "cases")
        for name in sorted(os.listdir(cases_dir)):
            path = os.path.join(cases_dir, name, "case.yaml")
            if not os.path.isfile(path) or name in SHORTENED_ELSEWHERE:
                continue
            with open(path) as f:
                is_dem = re.search(r"^(particles|fills|factories):", f.read(), re.M) is not None
            with self.subTest(case=name), tempfile.TemporaryDirectory() as d:
                if is_dem:
                    r = run("run", path, "--out", d, "--quiet", "--threads", "1", timeout=600)
                else:  # a standalone plate FEM case
                    r = run("fem", path, "--out", d, "--quiet", timeout=600)
                self.assertEqual(r.returncode, 0, r.stderr)
                with open(os.path.join(d, "summary.json")) as f:
                    summary = json.load(f)
                if is_dem:
                    self.assertEqual(summary["status"], "completed")


if __name__ == "__main__":
    unittest.main()
