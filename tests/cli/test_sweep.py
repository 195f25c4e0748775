# SPDX-License-Identifier: MIT
"""End to end: `chutewear sweep` expands a study into named cases, runs them, writes study.csv,
resumes after being killed, gives the same table over 2 MPI ranks, and refuses bad studies
before writing anything (docs/studies.md)."""
import csv
import json
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

from cli_support import BIN, HERE, run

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
    """One uninterrupted serial run of the study, the table the other runs must give."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.study = write_study(cls.tmp.name)
        cls.whole = os.path.join(cls.tmp.name, "whole")
        cls.result = run("sweep", cls.study, "--out", cls.whole, "--quiet", timeout=600)
        cls.rows = table(cls.whole) if cls.result.returncode == 0 else None

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def setUp(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)

    def test_cases_are_named_run_and_tabulated(self):
        self.assertEqual([row["name"] for row in self.rows], NAMES)
        for row in self.rows:
            self.assertEqual(row["status"], "completed")
            self.assertGreater(float(row["chute.normal_energy"]), 0.0)
            self.assertAlmostEqual(float(row["simulated_time"]), float(row["end_time"]),
                                   delta=1e-4)
            with open(os.path.join(self.whole, row["name"], "case.yaml")) as f:
                text = f.read()
            self.assertIn("rayleigh_fraction: " + row["time_step.rayleigh_fraction"], text)
            self.assertIn("interval: 0.1", text)
        # Run again: nothing left to do, the same table.
        r = run("sweep", self.study, "--out", self.whole, timeout=600)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("(0 to run)", r.stderr)
        self.assertEqual(table(self.whole), self.rows)

    def test_killed_study_resumes_to_the_same_table(self):
        with tempfile.TemporaryDirectory() as d:
            parts = os.path.join(d, "parts")
            p = subprocess.Popen([BIN, "sweep", self.study, "--out", parts, "--quiet"],
                                 start_new_session=True, stderr=subprocess.DEVNULL)
            first = os.path.join(parts, NAMES[0], "out", "summary.json")
            deadline = time.time() + 300
            while not os.path.exists(first) and time.time() < deadline and p.poll() is None:
                time.sleep(0.05)
            os.killpg(p.pid, signal.SIGKILL)   # the sweep and its running cases, mid-way
            p.wait(timeout=30)
            r = run("sweep", self.study, "--out", parts, "--quiet", timeout=600)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(table(parts), self.rows)

    @unittest.skipUnless(shutil.which("mpirun"), "Open MPI (openmpi-bin) is not installed")
    def test_two_mpi_ranks_give_the_serial_table(self):
        with tempfile.TemporaryDirectory() as d:
            ranks = os.path.join(d, "mpi")
            env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
                       OMPI_MCA_rmaps_base_oversubscribe="1")
            r = subprocess.run(["mpirun", "-np", "2", BIN, "sweep", self.study, "--out", ranks],
                               capture_output=True, text=True, timeout=600, env=env)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            if "built without MPI" in r.stderr:
                self.skipTest("this build has no MPI")
            self.assertIn("rank 0:", r.stderr)
            self.assertIn("rank 1:", r.stderr)   # both ranks took cases
            self.assertEqual(table(ranks), self.rows)


def calibrated(mu_s_pp):
    """A material file as `chutewear calibrate` writes it, with a given μs,pp."""
    return ("materials:\n  - {preset: coal}\n  - {preset: steel}\n  - {preset: belt}\n"
            "interactions:\n"
            f"  - {{materials: [coal, coal], sliding_friction: {mu_s_pp}, rolling_friction: 0.01}}\n"
            "  - {materials: [coal, steel], sliding_friction: 0.5, rolling_friction: 0.02, "
            "archard_coefficient: 9e-15}\n"
            "  - {materials: [coal, belt], sliding_friction: 0.5, rolling_friction: 0.02}\n")


def write_files(d, files):
    for name, text in files.items():
        os.makedirs(os.path.join(d, os.path.dirname(name)), exist_ok=True)
        with open(os.path.join(d, name), "w") as f:
            f.write(text)


# A transfer chute for 0.05 s: the case it ran is in summary.json.
CHUTE_BASE = """scenario: transfer_chute
material: {file: ../materials/a.yaml}
particle: {radius: 0.006}
feed: {mass_flow_rate: 0.5}
coupling: {mode: none}
chute: {steady_from: 0.01}
end_time: 0.05
"""


class CalibratedMaterials(unittest.TestCase):
    """A study varies over calibrated material files, named relative to the study file; a base
    case's own relative file names are resolved from the base's folder."""

    def test_a_study_varies_over_material_files(self):
        with tempfile.TemporaryDirectory() as d:
            write_files(d, {"materials/a.yaml": calibrated(0.45), "materials/b.yaml":
                            calibrated(0.6), "base/chute.yaml": CHUTE_BASE})
            study = write_study(d, "study: materials\nbase: base/chute.yaml\nvary:\n"
                                   "  material.file: [materials/a.yaml, materials/b.yaml]\n"
                                   "run: {threads_per_case: 1, parallel_cases: 2}\n")
            out = os.path.join(d, "study")
            r = run("sweep", study, "--out", out, "--quiet", timeout=600)
            self.assertEqual(r.returncode, 0, r.stderr)
            rows = table(out)
            self.assertEqual([row["name"] for row in rows],
                             ["file-materialsxa.yaml", "file-materialsxb.yaml"])
            for row, mu in zip(rows, (0.45, 0.6)):
                with open(os.path.join(out, row["name"], "out", "summary.json")) as f:
                    inputs = json.load(f)["inputs"]
                pp = [x for x in inputs["interactions"] if x["materials"][0] == x["materials"][1]]
                self.assertEqual(pp[0]["sliding_friction"], mu)

    def test_the_base_case_files_resolve_from_the_base_folder(self):
        """The first case validates only if its material file is found; the second is refused
        (end_time beyond 600 s), so the sweep stops before running anything."""
        with tempfile.TemporaryDirectory() as d:
            write_files(d, {"materials/a.yaml": calibrated(0.45), "base/chute.yaml": CHUTE_BASE})
            study = write_study(d, "study: base-files\nbase: base/chute.yaml\n"
                                   "vary: {end_time: [0.05, 1000]}\n")
            r = run("sweep", study, "--out", os.path.join(d, "study"))
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn("case end_time-1000 is not valid", r.stderr)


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
