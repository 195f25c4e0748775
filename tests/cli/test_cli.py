# SPDX-License-Identifier: MIT
"""End-to-end tests of the chutewear CLI on the tiny case: its outputs open in VTK, bad input
fails cleanly, `check` validates and Ctrl-C leaves valid outputs."""
import csv
import json
import os
import subprocess
import tempfile
import time
import unittest

from vtk.util.numpy_support import vtk_to_numpy

from cli_support import BIN, TINY, interrupt, pvd_files, read_vtp, run


class Outputs(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.out = os.path.join(cls.tmp.name, "out")
        cls.result = run("run", TINY, "--out", cls.out, "--threads", "2", "--quiet")

    def test_exit_code_and_files(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        for name in ("particles.pvd", "timeseries.csv", "trace.csv", "summary.json"):
            self.assertTrue(os.path.isfile(os.path.join(self.out, name)), name)
        self.assertEqual(self.result.stderr, "", "--quiet prints nothing on a clean run")

    def test_particles_open_in_vtk_with_all_fields(self):
        frames = pvd_files(os.path.join(self.out, "particles.pvd"))
        self.assertEqual(len(frames), 6)  # t = 0, 0.01, ..., 0.05
        self.assertEqual([t for t, _ in frames], sorted(t for t, _ in frames))
        for _, path in frames:
            poly = read_vtp(path)
            self.assertEqual(poly.GetNumberOfPoints(), 28)
            self.assertEqual(poly.GetNumberOfVerts(), 28)
            pd = poly.GetPointData()
            for name, comps in (("id", 1), ("radius", 1), ("material", 1), ("velocity", 3),
                                ("angular_velocity", 3), ("force", 3)):
                arr = pd.GetArray(name)
                self.assertIsNotNone(arr, name)
                self.assertEqual(arr.GetNumberOfComponents(), comps, name)
        first = read_vtp(frames[0][1])
        ids = vtk_to_numpy(first.GetPointData().GetArray("id"))
        self.assertEqual(sorted(ids.tolist()), list(range(1, 29)))
        radius = vtk_to_numpy(first.GetPointData().GetArray("radius"))
        # Explicit particles come first (id 1), then the fills.
        self.assertAlmostEqual(float(radius[0]), 0.0025)
        pts = vtk_to_numpy(first.GetPoints().GetData())
        self.assertAlmostEqual(float(pts[0][2]), 0.04)
        vel = vtk_to_numpy(first.GetPointData().GetArray("velocity"))
        self.assertAlmostEqual(float(vel[0][2]), -0.5)
        self.assertAlmostEqual(frames[-1][0], 0.05, delta=1e-4)

    def test_timeseries_and_trace(self):
        with open(os.path.join(self.out, "timeseries.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertGreaterEqual(len(rows), 6)
        self.assertEqual(int(rows[-1]["particles"]), 28)
        self.assertGreater(int(rows[-1]["contacts_particle_wall"]), 0)
        with open(os.path.join(self.out, "trace.csv")) as f:
            trace = list(csv.DictReader(f))
        self.assertEqual({r["id"] for r in trace}, {"1", "28"})
        steps = [int(r["step"]) for r in trace if r["id"] == "28"]
        self.assertEqual(steps[:3], [0, 5, 10])
        first = [r for r in trace if r["id"] == "1"][0]
        self.assertAlmostEqual(float(first["wy"]), 3.0)

    def test_summary(self):
        with open(os.path.join(self.out, "summary.json")) as f:
            s = json.load(f)
        self.assertEqual(s["status"], "completed")
        self.assertAlmostEqual(s["rayleigh_fraction"], 0.1)
        self.assertGreater(s["particle_steps_per_second"], 0)
        self.assertEqual(s["inputs"]["materials"][0]["shear_modulus"]["unit"], "Pa")
        self.assertEqual(s["threads"], 2)


class BadInput(unittest.TestCase):
    """Each bad case: exit code 2, a message naming file, line, key and value, nothing written."""

    def write(self, directory, text):
        path = os.path.join(directory, "bad.yaml")
        with open(path, "w") as f:
            f.write(text)
        return path

    def check_bad(self, replace_from, replace_to, expected):
        with open(TINY) as f:
            text = f.read()
        self.assertIn(replace_from, text)
        with tempfile.TemporaryDirectory() as d:
            path = self.write(d, text.replace(replace_from, replace_to, 1))
            out = os.path.join(d, "out")
            for args in (("run", path, "--out", out, "--quiet"), ("check", path)):
                r = run(*args)
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertIn(expected.replace("FILE", path), r.stderr)
                self.assertFalse(os.path.exists(out), "bad input must not create the output")

    def test_negative_radius(self):
        self.check_bad("radius: 0.0025", "radius: -0.0025",
                       "FILE:14: particles[0].radius: must be > 0, got '-0.0025'")

    def test_unknown_key(self):
        self.check_bad("end_time: 0.05", "end_time: 0.05\nend_tim: 1",
                       "FILE:9: end_tim: unknown key 'end_tim'")

    def test_wrong_type(self):
        self.check_bad("end_time: 0.05", "end_time: [0.05]",
                       "FILE:8: end_time: expected a number, got [0.05]")

    def test_missing_key(self):
        self.check_bad("time_step: {rayleigh_fraction: 0.1}\n", "",
                       "FILE:2: time_step: required key is missing")

    def test_restitution_out_of_range(self):
        self.check_bad("restitution: 0.5", "restitution: 0",
                       "FILE:6: interactions[0].restitution: must be in (0, 1], got '0'")

    def test_poisson_out_of_range(self):
        self.check_bad("poisson_ratio: 0.25", "poisson_ratio: 0.7",
                       "FILE:4: materials[0].poisson_ratio: must be in (-1, 0.5), got '0.7'")

    def test_nan(self):
        self.check_bad("sliding_friction: 0.5", "sliding_friction: .nan",
                       "FILE:6: interactions[0].sliding_friction: expected a finite number")

    def test_missing_file(self):
        r = run("run", "/nonexistent/case.yaml", "--quiet")
        self.assertEqual(r.returncode, 2)
        self.assertIn("/nonexistent/case.yaml: cannot open the case file", r.stderr)


class CheckAndInterrupt(unittest.TestCase):
    def test_check_valid(self):
        r = run("check", TINY)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("valid. 28 particles", r.stdout)

    def test_ctrl_c_leaves_valid_outputs(self):
        with tempfile.TemporaryDirectory() as d:
            with open(TINY) as f:
                text = f.read().replace("end_time: 0.05", "end_time: 500")
            path = os.path.join(d, "long.yaml")
            with open(path, "w") as f:
                f.write(text.replace("every: 0.01", "every: 0.002"))
            out = os.path.join(d, "out")
            p = subprocess.Popen([BIN, "run", path, "--out", out, "--quiet"],
                                 stderr=subprocess.PIPE, text=True)
            deadline = time.time() + 30
            while time.time() < deadline and len(os.listdir(out) if os.path.isdir(out) else []) < 6:
                time.sleep(0.1)
            time.sleep(0.3)
            interrupt(self, p, out)
            frames = pvd_files(os.path.join(out, "particles.pvd"))
            self.assertGreater(len(frames), 1)
            for _, frame in frames:
                self.assertEqual(read_vtp(frame).GetNumberOfPoints(), 28)
            self.assertFalse([n for n in os.listdir(out) if n.endswith(".tmp")])


if __name__ == "__main__":
    unittest.main()
