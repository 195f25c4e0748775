# SPDX-License-Identifier: MIT
"""One case decomposed over MPI ranks (docs/mpi.md): `mpirun -np 2` and `mpirun -np 4
--oversubscribe` give bitwise the serial run's results (timeseries.csv, every particle and
mesh frame, the summary's figures), and what a decomposed run does not support yet is refused
on every rank with one message from rank 0, exit 2 and nothing written."""
import json
import os
import re
import subprocess
import tempfile
import unittest

from cli_support import BIN, HERE, pvd_files, run

MPIEXEC = os.environ.get("CHUTEWEAR_MPIEXEC", "mpirun")
POUR = os.path.join(HERE, "cases", "mpi_pour.yaml")
# Open MPI refuses root without these (CI runs as root) and more ranks than cores without
# oversubscription (CI has 2 cores); a rank waiting for a message yields its core rather than
# polling, since ctest runs other tests beside this one.
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           OMPI_MCA_rmaps_base_oversubscribe="1", OMPI_MCA_mpi_yield_when_idle="1")


def mpirun(ranks, *args, timeout=600):
    return subprocess.run([MPIEXEC, "-np", str(ranks), BIN, *args], capture_output=True,
                          text=True, timeout=timeout, env=ENV)


def read(path):
    with open(path, "rb") as f:
        return f.read()


class DecomposedRunIsTheSerialRun(unittest.TestCase):
    """1100 beads (above kMinSorted = 1024: the Morton sort runs every 8th rebuild, so the global
    order keys are re-assigned many times), five plane walls and a wearing STL plate; 2336
    steps, spheres migrating between boxes as they fall and slide."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.serial = os.path.join(cls.tmp.name, "serial")
        cls.serial_run = run("run", POUR, "--out", cls.serial, "--threads", "1", "--quiet",
                             timeout=600)
        cls.ranks = {}
        for n in (2, 4):
            out = os.path.join(cls.tmp.name, f"np{n}")
            cls.ranks[n] = (out, mpirun(n, "run", POUR, "--out", out, "--threads", "1",
                                        "--quiet"))

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def check_same_as_serial(self, n):
        self.assertEqual(self.serial_run.returncode, 0, self.serial_run.stderr)
        out, r = self.ranks[n]
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        summary = json.loads(read(os.path.join(out, "summary.json")))
        serial = json.loads(read(os.path.join(self.serial, "summary.json")))
        # It was decomposed: n boxes, one per rank.
        self.assertEqual(summary["mpi_ranks"], n)
        grid = summary["mpi_grid"]
        self.assertEqual(grid[0] * grid[1] * grid[2], n)
        for key in ("status", "steps", "simulated_time", "neighbor_rebuilds", "particles",
                    "meshes", "time_step"):
            self.assertEqual(summary[key], serial[key], key)
        self.assertEqual(read(os.path.join(out, "timeseries.csv")),
                         read(os.path.join(self.serial, "timeseries.csv")))
        # Every frame byte for byte: positions, velocities, spins (float64, listed by id) and
        # each triangle's wear, energies and pressures.
        for series in ("particles.pvd", "mesh_plate.pvd"):
            frames = pvd_files(os.path.join(self.serial, series))
            self.assertEqual(len(frames), 13)  # t = 0, 0.01, …, 0.12
            for _, path in frames:
                other = os.path.join(out, os.path.basename(path))
                self.assertEqual(read(other), read(path), other)
        self.assertEqual(read(os.path.join(out, "particles.pvd")),
                         read(os.path.join(self.serial, "particles.pvd")))

    def test_two_ranks_are_bitwise_the_serial_run(self):
        self.check_same_as_serial(2)

    def test_four_ranks_oversubscribed_are_bitwise_the_serial_run(self):
        self.check_same_as_serial(4)

    def test_four_ranks_share_the_work(self):
        # The beads fall and settle into the lower half of the 2 × 1 × 2 grid: boxes cut at the
        # start's equal widths would leave the upper two ranks a fifth of the work (imbalance
        # 1.57, measured); the cuts follow the work's quantiles at every rebuild (docs/mpi.md).
        out, r = self.ranks[4]
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        load = json.loads(read(os.path.join(out, "summary.json")))["mpi_load"]
        self.assertEqual(len(load["owned_sphere_steps"]), 4)
        serial = json.loads(read(os.path.join(self.serial, "summary.json")))
        self.assertEqual(sum(load["owned_sphere_steps"]), serial["particles"] * serial["steps"])
        self.assertLess(load["imbalance"], 1.15)

    def test_the_flow_crosses_the_boxes(self):
        # Not a trivial split: contacts and wear happen, and the case has more spheres than
        # the sort threshold (so keys are re-assigned).
        with open(os.path.join(self.serial, "timeseries.csv")) as f:
            rows = f.read().splitlines()
        header, last = rows[0].split(","), rows[-1].split(",")
        self.assertGreater(float(last[header.index("contacts_particle_particle")]), 100)
        self.assertGreater(float(last[header.index("plate.impacts")]), 100)
        self.assertGreater(int(last[header.index("particles")]), 1024)


class DecomposedRunRefuses(unittest.TestCase):
    """Bad or unsupported input: exit 2 from every rank, the reason once (rank 0) naming the
    case file and the key, no output folder, no hang (the checks depend on the case only)."""

    def refused(self, ranks, case, key, why, *extra):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "out")
            r = mpirun(ranks, "run", case, "--out", out, "--quiet", *extra, timeout=120)
            self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
            errors = re.findall(r"^error: .*$", r.stderr, re.M)
            self.assertEqual(len(errors), 1, r.stderr)
            self.assertIn(os.path.basename(case), errors[0])
            self.assertIn(key, errors[0])
            self.assertIn(why, errors[0])
            self.assertFalse(os.path.exists(out))

    def test_clumps(self):
        self.refused(2, os.path.join(HERE, "cases", "clumps.yaml"), "clumps:",
                     "not yet supported with more than one MPI rank")

    def test_factories(self):
        self.refused(2, os.path.join(HERE, "cases", "pour.yaml"), "factories:",
                     "not yet supported with more than one MPI rank")

    def test_traced_particles(self):
        self.refused(2, os.path.join(HERE, "cases", "tiny.yaml"), "outputs.trace:",
                     "not yet supported")

    def test_too_few_spheres_per_rank(self):
        # mesh.yaml has 60 beads: fewer than 50 for each of 2 ranks.
        self.refused(2, os.path.join(HERE, "cases", "mesh.yaml"), "particles:",
                     "60 spheres over 2 MPI ranks is fewer than 50 per rank")

    def test_boxes_narrower_than_the_halo(self):
        # 8 ranks cut every axis in two; 450 beads of 4 mm in a 12 mm layer (centres within
        # 8 mm) leave boxes 4 mm deep, less than the halo (diameter 4 mm + skin 4 mm).
        with open(POUR) as f:
            text = f.read().replace("max: [0.12, 0.06, 0.08]", "max: [0.12, 0.06, 0.032]")
        text = text.replace("count: 1100", "count: 450")
        with tempfile.TemporaryDirectory() as d:
            case = os.path.join(d, "layer.yaml")
            with open(case, "w") as f:
                f.write(text)
            with open(os.path.join(HERE, "cases", "plate_mm.stl"), "rb") as src, \
                    open(os.path.join(d, "plate_mm.stl"), "wb") as dst:
                dst.write(src.read())
            self.refused(8, case, "particles:", "narrower than the halo")

    def test_resume(self):
        self.refused(2, POUR, "--resume", "write no checkpoint yet", "--resume")


if __name__ == "__main__":
    unittest.main()
