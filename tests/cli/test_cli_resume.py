# SPDX-License-Identifier: MIT
"""End to end: a run stopped by Ctrl-C and resumed writes what the uninterrupted run writes, and
--resume refuses a changed case or a folder without a checkpoint."""
import os
import tempfile
import unittest

from cli_support import TINY, check_resume, run


class Resume(unittest.TestCase):
    def test_resumed_run_equals_uninterrupted_run(self):
        def longer(text):
            return text.replace("end_time: 0.05", "end_time: 4.0").replace("every: 0.01",
                                                                            "every: 0.05")
        err = check_resume(self, TINY, "particles_00005.vtp",
                           ("timeseries.csv", "trace.csv", "particles.pvd", "particles_00080.vtp"),
                           edit=longer)
        self.assertIn("--resume", err)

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
