# SPDX-License-Identifier: MIT
"""The liner's life through the CLI (docs/liner-life.md): a wear-evolving run killed with
SIGKILL in the middle of an epoch and resumed gives the same files as one uninterrupted run;
bad wear_evolution input is exit 2, naming file, key and value, with nothing written; the
bundled case is valid."""
import os
import tempfile
import unittest

from test_cli import HERE, assert_same_outputs, kill_when, run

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


class BundledCase(unittest.TestCase):
    def test_the_liner_life_case_is_valid(self):
        r = run("check", os.path.join(ROOT, "cases", "liner-life", "case.yaml"))
        self.assertEqual(r.returncode, 0, r.stderr)


if __name__ == "__main__":
    unittest.main()
