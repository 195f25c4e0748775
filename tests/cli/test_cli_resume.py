# SPDX-License-Identifier: MIT
"""End to end: a run stopped by Ctrl-C and resumed writes what the uninterrupted run writes, and
--resume refuses a changed case or a folder without a checkpoint."""
import json
import os
import subprocess
import tempfile
import time
import unittest

from cli_support import BIN, HERE, TINY, check_resume, interrupt, run


class Resume(unittest.TestCase):
    def test_resumed_run_equals_uninterrupted_run(self):
        def longer(text):
            return text.replace("end_time: 0.05", "end_time: 4.0").replace("every: 0.01",
                                                                            "every: 0.05")
        err = check_resume(self, TINY, "particles_00005.vtp",
                           ("timeseries.csv", "trace.csv", "particles.pvd", "particles_00080.vtp"),
                           edit=longer)
        self.assertIn("--resume", err)

    def test_a_chute_without_intervals_keeps_its_pressure_window(self):
        # A chute of mode none averages its pressures from the wear window's start (half the
        # run here); a run stopped past it and resumed must keep that start, which its
        # checkpoint once left out (the resumed run then averaged from the resume).
        with open(os.path.join(HERE, "cases", "stream_on_plate.yaml")) as f:
            text = f.read()
        for old, new in (("end_time: 1.2", "end_time: 0.25"),
                         ("min: [-0.02, -0.03, 0.30], max: [0.02, 0.03, 0.31]",
                          "min: [-0.02, -0.03, 0.10], max: [0.02, 0.03, 0.11]"),
                         ("mode: one_way, interval: 0.1", "mode: none"),
                         ("outputs: {every: 0.1, ", "outputs: {every: 0.05, ")):
            self.assertIn(old, text)
            text = text.replace(old, new)
        with tempfile.TemporaryDirectory() as d:
            case = os.path.join(d, "case.yaml")
            with open(case, "w") as f:
                f.write(text)
            whole, parts = os.path.join(d, "whole"), os.path.join(d, "parts")
            args = ("--threads", "1", "--quiet", "--no-report")
            self.assertEqual(run("run", case, "--out", whole, *args).returncode, 0)
            p = subprocess.Popen([BIN, "run", case, "--out", parts, *args],
                                 stderr=subprocess.PIPE, text=True)
            while not os.path.exists(os.path.join(parts, "particles_00004.vtp")):
                self.assertIsNone(p.poll(), "the run ended before t = 0.2 s")
                time.sleep(0.01)
            interrupt(self, p, parts)
            self.assertEqual(run("run", case, "--out", parts, *args, "--resume").returncode, 0)
            chutes = []
            for out in (whole, parts):
                with open(os.path.join(out, "summary.json")) as f:
                    chutes.append(json.load(f)["chute"])
            self.assertEqual(chutes[1]["pressure_window"], chutes[0]["pressure_window"])
            self.assertEqual(chutes[1]["mean_pressure"], chutes[0]["mean_pressure"])

    def test_resume_refuses_a_changed_case(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "case.yaml")
            with open(TINY) as f:
                text = f.read()
            with open(path, "w") as f:
                f.write(text)
            out = os.path.join(d, "out")
            self.assertEqual(run("run", path, "--out", out, "--quiet").returncode, 0)
            with open(path, "w") as f:
                f.write(text.replace("restitution: 0.5", "restitution: 0.6"))
            r = run("run", path, "--out", out, "--quiet", "--resume")
            self.assertEqual(r.returncode, 2)
            self.assertIn("checkpoint.bin: written for a different version of", r.stderr)
            r = run("run", path, "--out", os.path.join(d, "none"), "--quiet", "--resume")
            self.assertEqual(r.returncode, 2)
            self.assertIn("no checkpoint to resume from", r.stderr)


if __name__ == "__main__":
    unittest.main()
