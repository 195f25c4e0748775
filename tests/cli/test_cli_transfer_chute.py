# SPDX-License-Identifier: MIT
"""End to end: the bundled transfer chute (shortened), the chute load against the momentum flux
of a stream, the discharge trajectory, the mass balance, kill -9 and resume, and a golden
regression of the key numbers (docs/validation.md, "Transfer chute")."""
import csv
import json
import math
import os
import re
import tempfile
import time
import unittest

import vtk
from vtk.util.numpy_support import vtk_to_numpy

from cli_support import HERE, ROOT, assert_same_outputs, kill_when, pvd_files, read_vtp, run

G = 9.81
GOLDEN = os.path.join(HERE, "golden", "transfer_chute_short.json")


# The paper's hopper rig at a small feed (the scenario's `feed.inlet: hopper`), short enough for
# CI: a 2 m/s belt long enough to bring the lumps to its speed, a 0.5 m drop, 0.01 kg/s of
# unscaled coal lumps, ending 0.25 s after the stream reached the chute.
SHORT_HOPPER = """scenario: transfer_chute
name: transfer-chute
material: coal
belt: {width: 0.4, speed: 2.0, length: 0.8, shape: troughed, trough_angle: 20,
       pulley_diameter: 0.25}
feed: {inlet: hopper, mass_flow_rate: 0.01, seed: 1}
coarse_graining: {factor: 1}
chute: {angle: 30, drop_height: 0.5, length: 1.0, width: 0.6, triangle_size: 0.025,
        plate_thickness: 0.008, liner_thickness: 0.010, supports: clamped_edges,
        steady_from: 1.15, erosion_coefficient: 8.3e-11}
coupling: {mode: two_way, interval: 0.05, tolerance: 0.05, max_iterations: 4}
end_time: 1.4
outputs: {every: 0.05}
"""


def write_case(d, text, name="case.yaml"):
    path = os.path.join(d, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def read_rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


class TransferChute(unittest.TestCase):
    """One uninterrupted shortened run shared by the tests."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.text = SHORT_HOPPER
        cls.case = write_case(cls.tmp.name, cls.text)
        cls.out = os.path.join(cls.tmp.name, "whole")
        started = time.time()
        cls.result = run("run", cls.case, "--out", cls.out, "--quiet", "--threads", "1",
                         timeout=900)
        cls.seconds = time.time() - started
        if cls.result.returncode == 0:
            with open(os.path.join(cls.out, "summary.json")) as f:
                cls.summary = json.load(f)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def setUp(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)

    def test_answer_has_every_key_number(self):
        c = self.summary["chute"]
        for key in ("wear_volume", "max_wear_depth", "normal_energy", "tangential_energy",
                    "mean_pressure", "peak_pressure", "max_displacement", "max_von_mises"):
            self.assertGreater(c[key]["value"], 0.0, key)
        self.assertEqual(c["wear_rate"]["unit"], "mm/h")
        # A dilute stream: the deepest triangle may see no hit in the 0.25 s window (its rate is
        # then 0 and the life null), the mean depth always grows.
        self.assertGreaterEqual(c["wear_rate"]["value"], 0.0)
        self.assertGreater(c["mean_wear_rate"]["value"], 0.0)
        life = c["liner_life"]
        if c["wear_rate"]["value"] > 0.0:
            self.assertAlmostEqual(life["value"], 0.010 / (c["wear_rate"]["value"] / 1000.0),
                                   delta=1e-6 * life["value"])
        else:
            self.assertIsNone(life["value"])
        self.assertGreaterEqual(len(life["assumptions"]), 3)
        # Given a Finnie k, the chute reports its impact erosion beside the abrasion; the life
        # stays Archard's (the default chute.liner_life_from).
        both = c["abrasion_and_erosion"]
        self.assertGreater(both["erosion_volume"]["value"], 0.0)
        self.assertGreater(both["erosion_dominates"]["share"], 0.0)
        self.assertEqual(life["from"], "archard")
        k = self.summary["coupling"]
        self.assertEqual(k["mode"], "two_way")
        self.assertTrue(k["all_converged"])
        self.assertTrue(k["dem_vertices_on_fem_nodes"])
        self.assertLessEqual(k["passes"], 2 * k["intervals"])

    def test_outputs_open_in_vtk_and_report_has_its_figures(self):
        frames = pvd_files(os.path.join(self.out, "fem.pvd"))
        # One FEM frame per particle frame (every 0.05 s = one coupling interval here).
        self.assertEqual(len(frames), self.summary["coupling"]["intervals"])
        reader = vtk.vtkXMLUnstructuredGridReader()
        reader.SetFileName(frames[-1][1])
        reader.Update()
        grid = reader.GetOutput()
        self.assertGreater(grid.GetNumberOfCells(), 0)
        u = vtk_to_numpy(grid.GetPointData().GetArray("displacement"))
        self.assertGreater(abs(u).max(), 0.0)
        mesh = read_vtp(pvd_files(os.path.join(self.out, "mesh_chute.pvd"))[-1][1])
        depth = vtk_to_numpy(mesh.GetCellData().GetArray("wear_depth"))
        self.assertAlmostEqual(depth.max(), self.summary["chute"]["max_wear_depth"]["value"],
                               delta=1e-9 * depth.max())
        with open(os.path.join(self.out, "report", "index.html")) as f:
            images = re.findall(r'<img[^>]+src="([^"]+)"', f.read())
        self.assertGreaterEqual(len(images), 4)
        for name in images:
            self.assertGreater(os.path.getsize(os.path.join(self.out, "report", name)), 1000)

    def test_mass_balance_at_every_output(self):
        rows = read_rows(os.path.join(self.out, "timeseries.csv"))
        for row in rows:
            fed, removed, present = (float(row[k]) for k in ("fed_mass", "removed_mass", "mass"))
            self.assertAlmostEqual(fed, present + removed, delta=1e-9 + 1e-6 * fed, msg=row["time"])
        self.assertGreater(float(rows[-1]["removed_mass"]), 0.0)
        # Each frame's lumps, on the belt side of the head pulley (x < 0) and beyond it (the
        # stream and the chute), add up to the mass of the row written at that time.
        by_time = {round(float(r["time"]), 6): float(r["mass"]) for r in rows}
        checked = 0
        for t, path in pvd_files(os.path.join(self.out, "bodies.pvd")):
            if round(t, 6) not in by_time:
                continue
            data = read_vtp(path)
            if data.GetNumberOfPoints() == 0:
                continue
            x = vtk_to_numpy(data.GetPoints().GetData())[:, 0]
            m = vtk_to_numpy(data.GetPointData().GetArray("mass"))
            on_belt, beyond = m[x < 0].sum(), m[x >= 0].sum()
            self.assertAlmostEqual(on_belt + beyond, by_time[round(t, 6)], delta=1e-9)
            checked += 1
        self.assertGreater(checked, 10)

    def test_stream_leaves_the_head_pulley_on_the_free_fall_parabola(self):
        """At 2 m/s over a 0.125 m pulley v²/(g R) = 3.3 > 1, so the material leaves the belt at
        the top tangent point, horizontally, and falls freely (the classical discharge
        trajectory: CEMA, Belt Conveyors for Bulk Materials, 7th ed., ch. 12). A lump that left
        with horizontal speed vx is then at vz = −g x / vx, at a height z_r − g x² / (2 vx²)
        with z_r its release height. Lumps that still roll on the belt leave slower than it
        (a rolling body gains speed only through rolling resistance), none faster."""
        v = 2.0
        vx, vz_err, release = [], [], []
        for t, path in pvd_files(os.path.join(self.out, "bodies.pvd")):
            if t < 0.9:
                continue
            data = read_vtp(path)
            if data.GetNumberOfPoints() == 0:
                continue
            x = vtk_to_numpy(data.GetPoints().GetData())
            vel = vtk_to_numpy(data.GetPointData().GetArray("velocity"))
            flying = (x[:, 0] > 0.05) & (x[:, 0] < 0.4) & (x[:, 2] > -0.25)
            for p, u in zip(x[flying], vel[flying]):
                vx.append(u[0])
                vz_err.append(u[2] + G * p[0] / u[0])
                release.append(p[2] + G * p[0] ** 2 / (2 * u[0] ** 2))
        self.assertGreater(len(vx), 50)
        vx.sort()
        release.sort()
        self.assertLess(vx[int(0.95 * len(vx))], 1.03 * v)   # none faster than the belt
        self.assertGreater(vx[len(vx) // 2], 0.9 * v)         # most at its speed
        # Released horizontally: 0.1 m/s is g times 10 ms of spread in when a lump leaves the
        # pulley's arc; the rest were struck by a neighbour in the stream. How many were struck
        # is chaotic: the share is 0.82-0.93 over feed seeds and last-bit changes (mean 0.87,
        # sigma 0.037 over 9 runs, docs/validation.md), so the bound is the mean − 4.5 sigma,
        # the golden file's treatment; a release that is not horizontal gives a share near 0.
        self.assertGreater(sum(abs(e) < 0.1 for e in vz_err) / len(vz_err), 0.70)
        # From the belt surface: a lump's centre rides 1–5 mm above it (half a lump).
        self.assertTrue(0.0 < release[len(release) // 2] < 0.01, release[len(release) // 2])

    def test_golden_numbers(self):
        with open(GOLDEN) as f:
            golden = json.load(f)
        for key, ref in golden["values"].items():
            section, name = key.split(".")
            got = self.summary[section][name]
            got = got["value"] if isinstance(got, dict) else got
            tol = golden["relative_tolerance"][key]
            self.assertAlmostEqual(got, ref, delta=tol * abs(ref), msg=key)

    def test_kill_9_then_resume_gives_the_same_results(self):
        """Killed mid-flow and resumed, the run writes what the uninterrupted one above wrote
        (the report, written after the run, touches none of the files compared)."""
        with tempfile.TemporaryDirectory() as d:
            parts = os.path.join(d, "parts")
            ck = os.path.join(parts, "checkpoint.bin")

            # Kill it mid-flow: after the stream has reached the chute (coupling rows with a
            # load) and a checkpoint was written since.
            def ready():
                coupling = os.path.join(parts, "coupling.csv")
                return os.path.exists(coupling) and len(read_rows(coupling)) >= 19 \
                    and os.path.exists(ck)
            self.assertTrue(kill_when(["run", self.case, "--out", parts, "--quiet", "--threads",
                                       "1", "--no-report", "--checkpoint-every", "0.5"], ready,
                                      0.7),
                            "the run ended before it could be killed")
            r = run("run", self.case, "--out", parts, "--quiet", "--threads", "1", "--no-report",
                    "--resume", timeout=900)
            self.assertEqual(r.returncode, 0, r.stderr)
            # A kill during a write leaves that file's temporary (the file itself is whole or
            # absent: written to NAME.tmp, then renamed); the resume removes it.
            self.assertFalse([n for n in os.listdir(parts) if n.endswith(".tmp")])
            assert_same_outputs(self, self.out, parts,
                                ("timeseries.csv", "coupling.csv", "fem.pvd", "mesh_chute.pvd"),
                                ("chute", "coupling", "mass_balance", "meshes", "steps"))


class MomentumFlux(unittest.TestCase):
    def test_chute_load_equals_the_stream_momentum_flux(self):
        """A frictionless stream of ṁ = 0.1 kg/s lands on a 30° plate. Between landing and leaving
        the lower edge a bead receives the normal impulse m (v_n + g cos α t_res): its normal
        momentum, then its weight's normal part while it slides (bounces do not matter: with
        μ = 0 the tangential motion, hence t_res, ignores them). So F_n = ṁ <v_n + g cos α t_res>
        over the feed box. Tolerance 3 %: the beads leave the edge up to a radius late and
        arrive in steps of insert_every, each about 1 %."""
        case = os.path.join(HERE, "cases", "stream_on_plate.yaml")
        with tempfile.TemporaryDirectory() as d:
            r = run("run", case, "--out", d, "--quiet", "--threads", "1")
            self.assertEqual(r.returncode, 0, r.stderr)
            rows = [r for r in read_rows(os.path.join(d, "coupling.csv"))
                    if float(r["time_start"]) >= 0.5]
        alpha = math.radians(30.0)
        n = (math.sin(alpha), 0.0, math.cos(alpha))
        measured = sum(abs(float(r["force_x"]) * n[0] + float(r["force_z"]) * n[2])
                       for r in rows) / len(rows)
        radius, v0, half_length = 0.003, 1.0, 0.4
        samples = []
        for i in range(21):           # feed box x from -0.02 to 0.02 m
            for j in range(11):       # and z from 0.30 to 0.31 m
                x, z = -0.02 + 0.002 * i, 0.30 + 0.001 * j
                drop = z - (-x * math.tan(alpha)) - radius / math.cos(alpha)
                v = math.sqrt(v0 ** 2 + 2 * G * drop)
                vn, vt = v * math.cos(alpha), v * math.sin(alpha)
                left = half_length - x / math.cos(alpha)   # down the slope to the lower edge
                a = G * math.sin(alpha)
                t_res = (-vt + math.sqrt(vt * vt + 2 * a * left)) / a
                samples.append(vn + G * math.cos(alpha) * t_res)
        expected = 0.1 * sum(samples) / len(samples)
        self.assertAlmostEqual(measured, expected, delta=0.03 * expected)


if __name__ == "__main__":
    unittest.main()
