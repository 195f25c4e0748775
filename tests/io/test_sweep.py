# SPDX-License-Identifier: MIT
"""End to end: `chutewear sweep` expands a study into named cases, runs them, writes study.csv,
resumes after being killed, gives the same table over 2 MPI ranks, and refuses bad studies
before writing anything (docs/studies.md)."""
import csv
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

from test_cli import BIN, HERE, run

BASE = os.path.join(HERE, "cases", "stream_on_plate.yaml")
STUDY = f"""study: tiny-study
base: {BASE}
set:
  chute.coupling.interval: 0.1
vary:
  end_time: {{from: 0.3, to: 0.4, step: 0.1}}
  time_step.rayleigh_fraction: [0.1, 0.15]
run: {{threads_per_case: 1, parallel_cases: 2}}
"""
NAMES = ["end_time-0.3_rayleigh_fraction-0.1", "end_time-0.3_rayleigh_fraction-0.15",
         "end_time-0.4_rayleigh_fraction-0.1", "end_time-0.4_rayleigh_fraction-0.15"]


def write_study(d, text=STUDY):
    path = os.path.join(d, "study.yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


def table(folder):
    """study.csv without the wall time (the one column a rerun may change)."""
    with open(os.path.join(folder, "study.csv")) as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        r.pop("wall_time")
    return rows


class Sweep(unittest.TestCase):
    def test_cases_are_named_run_and_tabulated(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "study")
            r = run("sweep", write_study(d), "--out", out, "--quiet", timeout=600)
            self.assertEqual(r.returncode, 0, r.stderr)
            rows = table(out)
            self.assertEqual([row["name"] for row in rows], NAMES)
            for row in rows:
                self.assertEqual(row["status"], "completed")
                self.assertGreater(float(row["chute.normal_energy"]), 0.0)
                self.assertAlmostEqual(float(row["simulated_time"]), float(row["end_time"]),
                                       delta=1e-4)
                with open(os.path.join(out, row["name"], "case.yaml")) as f:
                    text = f.read()
                self.assertIn("rayleigh_fraction: " + row["time_step.rayleigh_fraction"], text)
                self.assertIn("interval: 0.1", text)
            # Run again: nothing left to do, the same table.
            r = run("sweep", write_study(d), "--out", out, timeout=600)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("(0 to run)", r.stderr)
            self.assertEqual(table(out), rows)

    def test_killed_study_resumes_to_the_same_table(self):
        with tempfile.TemporaryDirectory() as d:
            study = write_study(d)
            whole, parts = os.path.join(d, "whole"), os.path.join(d, "parts")
            self.assertEqual(run("sweep", study, "--out", whole, "--quiet").returncode, 0)
            p = subprocess.Popen([BIN, "sweep", study, "--out", parts, "--quiet"],
                                 start_new_session=True, stderr=subprocess.DEVNULL)
            first = os.path.join(parts, NAMES[0], "out", "summary.json")
            deadline = time.time() + 300
            while not os.path.exists(first) and time.time() < deadline and p.poll() is None:
                time.sleep(0.05)
            os.killpg(p.pid, signal.SIGKILL)   # the sweep and its running cases, mid-way
            p.wait(timeout=30)
            r = run("sweep", study, "--out", parts, "--quiet", timeout=600)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(table(parts), table(whole))

    @unittest.skipUnless(shutil.which("mpirun"), "Open MPI (openmpi-bin) is not installed")
    def test_two_mpi_ranks_give_the_serial_table(self):
        with tempfile.TemporaryDirectory() as d:
            study = write_study(d)
            serial, ranks = os.path.join(d, "serial"), os.path.join(d, "mpi")
            self.assertEqual(run("sweep", study, "--out", serial, "--quiet").returncode, 0)
            env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
                       OMPI_MCA_rmaps_base_oversubscribe="1")
            r = subprocess.run(["mpirun", "-np", "2", BIN, "sweep", study, "--out", ranks],
                               capture_output=True, text=True, timeout=600, env=env)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            if "built without MPI" in r.stderr:
                self.skipTest("this build has no MPI")
            self.assertIn("rank 0:", r.stderr)
            self.assertIn("rank 1:", r.stderr)   # both ranks took cases
            self.assertEqual(table(ranks), table(serial))


class BadStudies(unittest.TestCase):
    def check_refused(self, text, message):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "study")
            r = run("sweep", write_study(d, text), "--out", out)
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn(message, r.stderr)
            self.assertFalse(os.path.exists(out))

    def test_unknown_key(self):
        self.check_refused(STUDY.replace("run:", "runs:"), "unknown key 'runs'")

    def test_inverted_range(self):
        self.check_refused(STUDY.replace("from: 0.3, to: 0.4", "from: 0.4, to: 0.3"),
                           "vary.end_time.to: must not be below from")

    def test_empty_list(self):
        self.check_refused(STUDY.replace("[0.1, 0.15]", "[]"), "needs at least one value")

    def test_a_case_the_reader_refuses(self):
        self.check_refused(STUDY.replace("[0.1, 0.15]", "[0.1, 1.5]"),
                           "case end_time-0.3_rayleigh_fraction-1.5 is not valid")

    def test_study_names_that_are_not_folder_names(self):
        """`study: ../escape` wrote the study beside results/, `study: ''` straight into it."""
        for name in ("../escape", "''", "a/b", ".."):
            with tempfile.TemporaryDirectory() as d:
                study = write_study(d, STUDY.replace("study: tiny-study", "study: " + name))
                work = os.path.join(d, "work")
                os.mkdir(work)
                r = subprocess.run([BIN, "sweep", study, "--quiet"], cwd=work,
                                   capture_output=True, text=True, timeout=120)
                self.assertEqual(r.returncode, 2, name + ": " + r.stderr)
                self.assertIn(study + ":1: study", r.stderr)
                self.assertIn("must be a folder name", r.stderr)
                self.assertEqual(sorted(os.listdir(d)), ["study.yaml", "work"], name)
                self.assertEqual(os.listdir(work), [], name)

    def test_missing_base(self):
        self.check_refused(STUDY.replace(BASE, BASE + ".missing"), "no such file")


if __name__ == "__main__":
    unittest.main()
