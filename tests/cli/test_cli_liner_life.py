# SPDX-License-Identifier: MIT
"""The liner's life through the CLI (docs/liner-life.md): a wear-evolving run killed with
SIGKILL in the middle of an epoch and resumed gives the same files as one uninterrupted run;
bad wear_evolution input is exit 2, naming file, key and value, with nothing written; the
bundled case, a transfer_chute scenario with chute.wear_evolution, expands to the block (and
no steady_error) and is valid; the scenario refuses bad wear_evolution values naming the
user's file and key."""
import os
import tempfile
import unittest

import yaml

from cli_support import HERE, assert_same_outputs, kill_when, run
from test_cli_throughput import write_case

ROOT = os.environ.get("CHUTEWEAR_ROOT", os.path.join(HERE, "..", ".."))
SLIDE = os.path.join(HERE, "cases", "uniform_slide.yaml")


def rows(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return f.read().splitlines()[1:]


class KillAndResume(unittest.TestCase):
    def test_kill_9_mid_epoch_then_resume_gives_the_same_life(self):
        with tempfile.TemporaryDirectory() as d:
            whole, parts = os.path.join(d, "whole"), os.path.join(d, "parts")
            r = run("run", SLIDE, "--out", whole, "--quiet", "--threads", "1", "--no-report",
                    timeout=600)
            self.assertEqual(r.returncode, 0, r.stderr)
            ck = os.path.join(parts, "checkpoint.bin")

            # Kill it once a few epochs have closed and a checkpoint was written since.
            def ready():
                return len(rows(os.path.join(parts, "liner_life.csv"))) >= 4 and os.path.exists(ck)
            self.assertTrue(kill_when(["run", SLIDE, "--out", parts, "--quiet", "--threads", "1",
                                       "--no-report", "--checkpoint-every", "0.2"], ready, 0.3),
                            "the run ended before it could be killed")
            self.assertLess(len(rows(os.path.join(parts, "liner_life.csv"))), 20,
                            "killed after the last epoch")
            r = run("run", SLIDE, "--out", parts, "--quiet", "--threads", "1", "--no-report",
                    "--resume", timeout=600)
            self.assertEqual(r.returncode, 0, r.stderr)
            sa, _ = assert_same_outputs(
                self, whole, parts,
                ("liner_life.csv", "liner.pvd", "coupling.csv", "timeseries.csv",
                 "liner_00005.vtp"),
                ("chute", "coupling", "meshes", "steps", "stopped"))
            self.assertEqual(sa["stopped"], "worn through")


class BadInput(unittest.TestCase):
    def test_allowance_above_the_liner_is_exit_2_and_writes_nothing(self):
        with open(SLIDE) as f:
            text = f.read().replace("allowance: 0.002", "allowance: 0.005")
        with tempfile.TemporaryDirectory() as d:
            case = os.path.join(d, "slide.yaml")
            with open(case, "w") as f:
                f.write(text)
            out = os.path.join(d, "out")
            r = run("run", case, "--out", out, "--quiet", "--threads", "1", "--no-report")
            self.assertEqual(r.returncode, 2, r.stderr)
            for part in ("slide.yaml", "chute.wear_evolution.allowance", "0.005"):
                self.assertIn(part, r.stderr)
            self.assertFalse(os.path.exists(out))


BUNDLED = os.path.join(ROOT, "cases", "liner-life", "case.yaml")


class BundledCase(unittest.TestCase):
    def test_the_liner_life_case_is_valid(self):
        r = run("check", BUNDLED)
        self.assertEqual(r.returncode, 0, r.stderr)

    def test_the_scenario_passes_wear_evolution_through(self):
        r = run("check", BUNDLED, "--expanded")
        self.assertEqual(r.returncode, 0, r.stderr)
        chute = yaml.safe_load(r.stdout)["chute"]
        # The keys given, and the first epoch's start: chute.steady_from when not given.
        self.assertEqual(chute["wear_evolution"],
                         {"window": 0.1, "max_step_over_radius": 0.25, "allowance": 0.01,
                          "start": chute["steady_from"]})
        self.assertNotIn("steady_error", chute, "exclusive with wear_evolution")


class ScenarioBadInput(unittest.TestCase):
    """The transfer_chute scenario checks chute.wear_evolution against the user's own file."""

    def check_refused(self, old, new, *parts):
        with open(BUNDLED) as f:
            text = f.read()
        self.assertIn(old, text)
        with tempfile.TemporaryDirectory() as d:
            r = run("check", write_case(d, text.replace(old, new), "my_chute.yaml"))
            self.assertEqual(r.returncode, 2, r.stderr)
            for part in ("my_chute.yaml:", *parts):
                self.assertIn(part, r.stderr)
            self.assertNotIn("expanded", r.stderr, "named in the user's file, not the expansion")

    def test_an_allowance_above_the_liner(self):
        self.check_refused("allowance: 0.010 ", "allowance: 0.012 ",
                           "chute.wear_evolution.allowance", "liner thickness", "0.012")

    def test_a_window_shorter_than_the_coupling_interval(self):
        self.check_refused("window: 0.1 ", "window: 0.01 ", "chute.wear_evolution.window",
                           "coupling interval", "0.01")

    def test_steady_error_beside_it(self):
        self.check_refused("  supports: clamped_edges\n",
                           "  supports: clamped_edges\n  steady_error: 0.1\n",
                           "chute.wear_evolution", "cannot be combined with chute.steady_error")

    def test_no_coupling(self):
        self.check_refused("mode: two_way", "mode: none", "chute.wear_evolution",
                           "coupling.mode")


if __name__ == "__main__":
    unittest.main()
