# SPDX-License-Identifier: MIT
"""End-to-end tests of multi-sphere clumps: a preset shape in fills and factories, the bodies
.vtp series (orientation, angular velocity) next to the sub-spheres in the particle files, the
mass balance counted in clumps, and resume identity."""
import json
import os
import tempfile
import unittest

import numpy as np
from vtk.util.numpy_support import vtk_to_numpy

from cli_support import HERE, check_resume, pvd_files, read_vtp, run

CLUMPS = os.path.join(HERE, "cases", "clumps.yaml")


class ClumpOutputs(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.out = os.path.join(cls.tmp.name, "out")
        cls.result = run("run", CLUMPS, "--out", cls.out, "--quiet")

    def test_bodies_and_sub_spheres_open_in_vtk(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        bodies = pvd_files(os.path.join(self.out, "bodies.pvd"))
        particles = pvd_files(os.path.join(self.out, "particles.pvd"))
        self.assertEqual([t for t, _ in bodies], [t for t, _ in particles])
        for (_, bpath), (_, ppath) in zip(bodies, particles):
            b, p = read_vtp(bpath), read_vtp(ppath)
            # The coal preset has 9 sub-spheres; each sphere names its clump.
            self.assertEqual(p.GetNumberOfPoints(), 9 * b.GetNumberOfPoints())
            q = vtk_to_numpy(b.GetPointData().GetArray("orientation"))
            np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1.0, atol=1e-12)
            for name in ("id", "template", "mass", "velocity", "angular_velocity", "force",
                         "torque"):
                self.assertIsNotNone(b.GetPointData().GetArray(name), name)
            body = vtk_to_numpy(p.GetPointData().GetArray("body"))
            self.assertEqual(sorted(set(body.tolist())), list(range(b.GetNumberOfPoints())))

    def test_mass_balance_counts_clumps(self):
        with open(os.path.join(self.out, "summary.json")) as f:
            s = json.load(f)
        b = s["mass_balance"]
        self.assertGreater(b["fed_particles"], 5)
        last = read_vtp(pvd_files(os.path.join(self.out, "bodies.pvd"))[-1][1])
        present = vtk_to_numpy(last.GetPointData().GetArray("mass")).sum()
        fill_mass = 20 * present / last.GetNumberOfPoints()  # all clumps have the same mass
        self.assertAlmostEqual((fill_mass + b["fed_mass"]["value"] - b["removed_mass"]["value"])
                               / present, 1.0, places=9)
        self.assertEqual(20 + b["fed_particles"] - b["removed_particles"],
                         last.GetNumberOfPoints())

    def test_resume_identity(self):
        check_resume(self, CLUMPS, "bodies_00003.vtp",
                     ("timeseries.csv", "bodies_00006.vtp", "particles_00006.vtp",
                      "bodies.pvd"))


if __name__ == "__main__":
    unittest.main()
