# SPDX-License-Identifier: MIT
"""End-to-end tests of particle factories and outflows: the mass balance (fed = present +
removed) at the end and in every timeseries row, traces of particles that appear and leave,
resume identity of a run whose particle count changes, and bad factory input."""
import csv
import json
import math
import os
import tempfile
import unittest

from vtk.util.numpy_support import vtk_to_numpy

from cli_support import HERE, check_resume, pvd_files, read_vtp, run

POUR = os.path.join(HERE, "cases", "pour.yaml")
DENSITY = 2500.0


class MassBalance(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.out = os.path.join(cls.tmp.name, "out")
        cls.result = run("run", POUR, "--out", cls.out, "--quiet")

    def test_fed_equals_present_plus_removed(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        with open(os.path.join(self.out, "summary.json")) as f:
            s = json.load(f)
        b = s["mass_balance"]
        self.assertGreater(b["removed_particles"], 50)  # the outflow really works
        self.assertEqual(b["fed_particles"] - b["removed_particles"], s["particles"])
        last = read_vtp(pvd_files(os.path.join(self.out, "particles.pvd"))[-1][1])
        r = vtk_to_numpy(last.GetPointData().GetArray("radius"))
        present = float((DENSITY * 4.0 / 3.0 * math.pi * r ** 3).sum())
        self.assertAlmostEqual((b["fed_mass"]["value"] - b["removed_mass"]["value"]) / present,
                               1.0, places=10)
        # 0.05 kg/s over 0.6 s, events every 10 ms: within one event's worth (2 %).
        self.assertAlmostEqual(b["fed_mass"]["value"] / (0.05 * 0.6), 1.0, delta=0.02)

    def test_every_timeseries_row_balances(self):
        with open(os.path.join(self.out, "timeseries.csv")) as f:
            rows = list(csv.DictReader(f))
        frames = pvd_files(os.path.join(self.out, "particles.pvd"))
        self.assertEqual(len(rows), len(frames))
        for row, (t, path) in zip(rows, frames):
            self.assertAlmostEqual(float(row["time"]), t, places=6)
            poly = read_vtp(path)
            self.assertEqual(poly.GetNumberOfPoints(), int(row["particles"]))
            if poly.GetNumberOfPoints() == 0:
                continue
            r = vtk_to_numpy(poly.GetPointData().GetArray("radius"))
            present = float((DENSITY * 4.0 / 3.0 * math.pi * r ** 3).sum())
            fed, removed = float(row["fed_mass"]), float(row["removed_mass"])
            self.assertAlmostEqual((fed - removed) / present, 1.0, places=7)

    def test_trace_follows_a_particle_until_it_leaves(self):
        with open(os.path.join(self.out, "trace.csv")) as f:
            trace = list(csv.DictReader(f))
        ids = {r["id"] for r in trace}
        self.assertEqual(ids, {"1", "5"})
        # Particle 1 is fed at the first event and leaves through the outflow before the end.
        times = [float(r["time"]) for r in trace if r["id"] == "1"]
        self.assertLess(max(times), 0.6)


    def test_a_second_identical_run_writes_the_same_checkpoint_bytes(self):
        """Checkpoints write the factories' state as it lies in memory; its padding bytes are
        explicit zeros, so two identical runs write identical files (they differed in 13
        bytes: the padding and the hash)."""
        with tempfile.TemporaryDirectory() as d:
            again = os.path.join(d, "again")
            r = run("run", POUR, "--out", again, "--quiet", "--no-report")
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(self.out, "checkpoint.bin"), "rb") as first, \
                    open(os.path.join(again, "checkpoint.bin"), "rb") as second:
                self.assertEqual(first.read(), second.read())


class Resume(unittest.TestCase):
    def test_resumed_run_equals_uninterrupted_run(self):
        check_resume(self, POUR, "particles_00006.vtp",
                     ("timeseries.csv", "trace.csv", "particles_00012.vtp",
                      "mesh_plate_00012.vtp"))


class BadFactoryInput(unittest.TestCase):
    def check_bad(self, replace_from, replace_to, expected):
        with open(POUR) as f:
            text = f.read()
        self.assertIn(replace_from, text)
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "bad.yaml")
            with open(path, "w") as f:
                f.write(text.replace(replace_from, replace_to, 1))
            r = run("check", path)
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn(expected.replace("FILE", path), r.stderr)

    def test_negative_rate(self):
        self.check_bad("mass_rate: 0.05", "mass_rate: -1",
                       "FILE:17: factories[0].mass_rate: must be > 0, got '-1'")

    def test_inverted_sizes(self):
        self.check_bad("uniform: [0.0015, 0.0025]", "uniform: [0.0025, 0.0015]",
                       "factories[0].size.uniform: low must be below high")

    def test_region_smaller_than_a_particle(self):
        self.check_bad("max: [0.03, 0.04, 0.07]", "max: [0.03, 0.04, 0.052]", "factories[0]")

    def test_unknown_material(self):
        self.check_bad("material: bead\n    size", "material: sand\n    size",
                       "factories[0].material: no material of that name, got 'sand'")


class BadSizeDistribution(unittest.TestCase):
    """A coal-clump factory with a sieve table or a Rosin-Rammler law: each bad table or law is
    exit code 2 with file, line, key and value, for `run` and `check`, and nothing written."""

    CASE = """name: graded
materials:
  - {preset: coal}
  - {preset: steel}
clumps:
  - {name: lump, preset: coal}
time_step: {rayleigh_fraction: 0.2}
end_time: 0.01
factories:
  - name: feed
    region: {box: {min: [0, 0, 0.1], max: [0.2, 0.2, 0.2]}}
    material: coal
    clump: lump
    mass_rate: 1
    size: {sieve: {aperture: [0.004, 0.008, 0.016], passing: [0, 0.4, 1]}}
walls:
  - {kind: plane, material: steel, point: [0, 0, 0], normal: [0, 0, 1]}
outputs: {vtk: false}
"""
    SIEVE = "size: {sieve: {aperture: [0.004, 0.008, 0.016], passing: [0, 0.4, 1]}}"

    def check_bad(self, size, expected):
        self.assertIn(self.SIEVE, self.CASE)
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "graded.yaml")
            with open(path, "w") as f:
                f.write(self.CASE.replace(self.SIEVE, size))
            out = os.path.join(d, "out")
            for args in (("run", path, "--out", out, "--quiet"), ("check", path)):
                r = run(*args)
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertIn(expected.replace("FILE", path), r.stderr)
                self.assertFalse(os.path.exists(out), "bad input must not create the output")

    def test_the_good_table_runs(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "graded.yaml")
            with open(path, "w") as f:
                f.write(self.CASE)
            out = os.path.join(d, "out")
            r = run("run", path, "--out", out, "--quiet")
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(out, "summary.json")) as f:
                s = json.load(f)
            classes = s["inputs"]["factories"][0]["size"]["size_classes"]
            self.assertEqual([c["template"] for c in classes], ["feed/lump/0", "feed/lump/1"])
            self.assertEqual([c["mass_fraction"] for c in classes], [0.4, 0.6])

    def test_empty_table(self):
        self.check_bad("size: {sieve: {aperture: [], passing: []}}",
                       "FILE:15: factories[0].size.sieve: the sieve table is empty")

    def test_apertures_not_increasing(self):
        self.check_bad("size: {sieve: {aperture: [0.004, 0.016, 0.008], passing: [0, 0.4, 1]}}",
                       "FILE:15: factories[0].size.sieve: sieve aperture[2] = 0.008 m is not "
                       "above aperture[1] = 0.016 m")

    def test_passing_decreasing(self):
        self.check_bad("size: {sieve: {aperture: [0.004, 0.008, 0.016, 0.032], "
                       "passing: [0, 0.6, 0.4, 1]}}",
                       "FILE:15: factories[0].size.sieve: sieve passing[2] = 0.4 is below "
                       "passing[1] = 0.6")

    def test_uniformity_not_positive(self):
        self.check_bad("size: {rosin_rammler: {d50: 0.01, n: 0}}",
                       "FILE:15: factories[0].size.rosin_rammler.n: must be > 0, got '0'")

    def test_size_not_positive(self):
        self.check_bad("size: {rosin_rammler: {d63: -0.01, n: 1.5}}",
                       "FILE:15: factories[0].size.rosin_rammler.d63: must be > 0, got '-0.01'")


class Shortfall(unittest.TestCase):
    """A factory asked for more than its region can take says so, with the achieved rate, on
    stderr and in summary.json, and the run still completes."""

    CASE = """name: shortfall
materials:
  - {preset: soybean}
  - {preset: steel}
time_step: {rayleigh_fraction: 0.2}
end_time: 0.05
factories:
  - {name: feed, region: {box: {min: [0, 0, 0.05], max: [0.02, 0.02, 0.06]}}, material: soybean,
     radius: 0.002, mass_rate: 5.0, insert_every: 0.01}
walls:
  - {kind: plane, material: steel, point: [0, 0, 0], normal: [0, 0, 1]}
outputs: {vtk: false}
"""

    def test_the_run_reports_the_achieved_rate(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "shortfall.yaml")
            with open(path, "w") as f:
                f.write(self.CASE)
            out = os.path.join(d, "out")
            r = run("run", path, "--out", out, "--quiet")
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(out, "summary.json")) as f:
                s = json.load(f)
        (feed,) = s["mass_balance"]["factories"]
        self.assertTrue(feed["shortfall"])
        achieved = feed["achieved_rate"]["value"]
        # The achieved rate is the placed mass over the run, far below the 5 kg/s asked for.
        self.assertAlmostEqual(achieved, feed["placed_mass"]["value"] / 0.05, delta=0.01 * achieved)
        self.assertLess(achieved, 0.5)
        said = f"factory 'feed' placed {achieved:.3g} kg/s of the requested 5 kg/s"
        self.assertIn(said, r.stderr)
        self.assertTrue(any(said in w for w in s["warnings"]), s["warnings"])


if __name__ == "__main__":
    unittest.main()
