# SPDX-License-Identifier: MIT
"""One case decomposed over MPI ranks (docs/mpi.md): `mpirun -np 2` and `mpirun -np 4
--oversubscribe` give bitwise the serial run's results (timeseries.csv, every particle, mesh
and clump frame, the summary's figures), with spheres, clumps, factories and outflows, a
coupled and a wear-evolving chute (their coupling.csv, FEM frames, liner_life.csv); a run
stopped by Ctrl-C or by kill -9 of one rank resumes
from its per-rank checkpoint, on the same or another rank count, to bitwise the same results;
what a decomposed run does not support yet, and a bad resume, are refused on every rank with
one message from rank 0, exit 2."""
import json
import os
import re
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

from cli_support import BIN, HERE, interrupt, pvd_files, run

MPIEXEC = os.environ.get("CHUTEWEAR_MPIEXEC", "mpirun")
POUR = os.path.join(HERE, "cases", "mpi_pour.yaml")
FEED = os.path.join(HERE, "cases", "mpi_feed.yaml")
CLUMPS = os.path.join(HERE, "cases", "mpi_clumps.yaml")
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


def run_serial_and_decomposed(cls, case):
    """Runs `case` serially (cls.serial, cls.serial_run) and over 2 and 4 ranks (cls.ranks[n]:
    folder and result) in the class's temporary folder cls.tmp."""
    cls.tmp = tempfile.TemporaryDirectory()
    cls.serial = os.path.join(cls.tmp.name, "serial")
    cls.serial_run = run("run", case, "--out", cls.serial, "--threads", "1", "--quiet",
                         timeout=600)
    cls.ranks = {}
    for n in (2, 4):
        out = os.path.join(cls.tmp.name, f"np{n}")
        cls.ranks[n] = (out, mpirun(n, "run", case, "--out", out, "--threads", "1", "--quiet"))


# The summary's keys that only a decomposed run writes (docs/mpi.md, "The summary").
DECOMPOSED_ONLY = ("mpi_ranks", "mpi_grid", "mpi_load", "checkpoint")


def key_paths(value, at=""):
    """Every key path of a JSON value ("a.b"; a list's elements at "a[]")."""
    paths = set()
    if isinstance(value, dict):
        for key, v in value.items():
            path = f"{at}.{key}" if at else key
            paths |= {path} | key_paths(v, path)
    elif isinstance(value, list):
        for v in value:
            paths |= key_paths(v, at + "[]")
    return paths


def check_bitwise(test, serial_out, out, n, series, frames, keys=(), files=()):
    """The run in `out` over n ranks is the serial run in `serial_out`: the summary's key paths
    (but DECOMPOSED_ONLY's) and figures (and `keys`), timeseries.csv (and `files`) and each of
    `series` (`frames` frames) byte for byte."""
    summary = json.loads(read(os.path.join(out, "summary.json")))
    serial = json.loads(read(os.path.join(serial_out, "summary.json")))
    # It was decomposed: n boxes, one per rank (a serial run, n = 1, says nothing of ranks).
    if n > 1:
        test.assertEqual(summary["mpi_ranks"], n)
        grid = summary["mpi_grid"]
        test.assertEqual(grid[0] * grid[1] * grid[2], n)
    # The serial summary's layout: the same keys, wall times too, and only a decomposed run's
    # own besides.
    test.assertEqual(key_paths({k: v for k, v in summary.items() if k not in DECOMPOSED_ONLY}),
                     key_paths(serial))
    test.assertEqual([k for k in DECOMPOSED_ONLY if k in summary],
                     list(DECOMPOSED_ONLY) if n > 1 else [])
    for key in ("status", "steps", "simulated_time", "neighbor_rebuilds", "particles",
                "meshes", "time_step", "rayleigh_time", "rayleigh_fraction",
                "hertz_contact_time", "steps_per_contact", "mass_balance", "warnings", *keys):
        test.assertEqual(summary[key], serial[key], key)
    for name in ("timeseries.csv", *files):
        test.assertEqual(read(os.path.join(out, name)), read(os.path.join(serial_out, name)), name)
    # Every frame byte for byte: positions, velocities, spins (float64, listed by id) and
    # each triangle's wear, energies and pressures.
    for name in series:
        listed = pvd_files(os.path.join(serial_out, name))
        test.assertEqual(len(listed), frames)
        for _, path in listed:
            other = os.path.join(out, os.path.basename(path))
            test.assertEqual(read(other), read(path), other)
        test.assertEqual(read(os.path.join(out, name)), read(os.path.join(serial_out, name)))


def came_and_went(test, serial_out, fed):
    """The serial run in `serial_out` fed more than `fed` particles (spheres or clumps), an
    outflow took more than 100, and the sphere count passed kMinSorted (1024) meanwhile."""
    balance = json.loads(read(os.path.join(serial_out, "summary.json")))["mass_balance"]
    test.assertGreater(balance["fed_particles"], fed)
    test.assertGreater(balance["removed_particles"], 100)
    with open(os.path.join(serial_out, "timeseries.csv")) as f:
        rows = [r.split(",") for r in f.read().splitlines()]
    counts = [int(r[rows[0].index("particles")]) for r in rows[1:]]
    test.assertGreater(max(counts), 1024)


def start_mpirun(ranks, *args):
    return subprocess.Popen([MPIEXEC, "-np", str(ranks), BIN, *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=ENV)


def wait_for(test, p, path, timeout=120):
    """Waits until `path` exists while the mpirun `p` runs."""
    deadline = time.time() + timeout
    while not os.path.exists(path):
        test.assertIsNone(p.poll(), "the run ended before writing " + path)
        test.assertLess(time.time(), deadline, "no " + path)
        time.sleep(0.01)


def rank_pids(mpirun_pid):
    """{rank: pid} of the chutewear processes mpirun started (its children)."""
    ranks = {}
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/stat") as f:
                ppid = int(f.read().rsplit(")", 1)[1].split()[1])
            if ppid != mpirun_pid:
                continue
            with open(f"/proc/{pid}/environ", "rb") as f:
                env = dict(v.split(b"=", 1) for v in f.read().split(b"\0") if b"=" in v)
        except OSError:
            continue
        if b"OMPI_COMM_WORLD_RANK" in env:
            ranks[int(env[b"OMPI_COMM_WORLD_RANK"])] = int(pid)
    return ranks


def copy_case(d, edit=lambda text: text):
    """mpi_pour.yaml (edited) with its STL in folder d; returns its path."""
    with open(POUR) as f:
        text = edit(f.read())
    case = os.path.join(d, "mpi_pour.yaml")
    with open(case, "w") as f:
        f.write(text)
    shutil.copy(os.path.join(HERE, "cases", "plate_mm.stl"), d)
    return case


class DecomposedRunIsTheSerialRun(unittest.TestCase):
    """1100 beads (above kMinSorted = 1024: the Morton sort runs every 8th rebuild, so the global
    order keys are re-assigned many times), five plane walls and a wearing STL plate; 2336
    steps, spheres migrating between boxes as they fall and slide."""

    @classmethod
    def setUpClass(cls):
        run_serial_and_decomposed(cls, POUR)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def check_same_as_serial(self, n, out=None):
        self.assertEqual(self.serial_run.returncode, 0, self.serial_run.stderr)
        if out is None:
            out, r = self.ranks[n]
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        check_bitwise(self, self.serial, out, n, ("particles.pvd", "mesh_plate.pvd"),
                      13)  # t = 0, 0.01, …, 0.12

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

    def test_checkpoints_per_rank(self):
        out, _ = self.ranks[2]
        summary = json.loads(read(os.path.join(out, "summary.json")))
        # t = 0, 0.01, …, 0.12 (the case's frame interval) and the one at the end.
        self.assertEqual(summary["checkpoint"],
                         {"manifest": "checkpoint_mpi.bin", "sequence": 14, "rank_files": 2})
        self.assertEqual(summary["resumed_from_step"], 0)
        names = sorted(n for n in os.listdir(out) if n.startswith("checkpoint"))
        self.assertEqual(names, ["checkpoint_mpi.0.0.bin", "checkpoint_mpi.0.1.bin",
                                 "checkpoint_mpi.1.0.bin", "checkpoint_mpi.1.1.bin",
                                 "checkpoint_mpi.bin"])

    def interrupt_and_resume(self, stop, resume_ranks=(2,)):
        """Runs the case on 2 ranks, stops it with `stop(mpirun)` once frame 5 is written (the
        checkpoint of frame 4 is then complete), resumes a copy of the folder on each rank
        count of `resume_ranks` and checks each against the serial run."""
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "parts")
            p = start_mpirun(2, "run", POUR, "--out", out, "--threads", "1", "--quiet")
            wait_for(self, p, os.path.join(out, "particles_00005.vtp"))
            stop(p)
            _, err = p.communicate(timeout=60)
            self.assertNotEqual(p.returncode, 0, err)
            # Before any resume: the folder holds a complete set, short of the end.
            self.assertTrue(os.path.exists(os.path.join(out, "checkpoint_mpi.bin")))
            for n in resume_ranks:
                copy = os.path.join(d, f"np{n}")
                shutil.copytree(out, copy)
                args = ("run", POUR, "--out", copy, "--threads", "1", "--quiet", "--resume")
                r = mpirun(n, *args) if n > 1 else run(*args)
                self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
                summary = json.loads(read(os.path.join(copy, "summary.json")))
                start = summary["resumed_from_step"]
                self.assertGreater(start, 0)
                self.check_same_as_serial(n, copy)
                # On 2 ranks the same boxes, cuts and load as the uninterrupted run; on another
                # count the load since the resume.
                if n == 1:
                    continue
                load = summary["mpi_load"]["owned_sphere_steps"]
                if n == 2:
                    whole = json.loads(read(os.path.join(self.ranks[2][0], "summary.json")))
                    self.assertEqual(summary["mpi_load"], whole["mpi_load"])
                else:
                    self.assertEqual(sum(load), summary["particles"] * (summary["steps"] - start))
            return err

    def test_ctrl_c_then_resume_on_two_three_and_one_rank(self):
        def ctrl_c(p):
            p.send_signal(signal.SIGINT)
        # One rank: a serial run resumes the set, read as its serial checkpoint.
        self.interrupt_and_resume(ctrl_c, (2, 3, 1))

    def test_a_serial_checkpoint_resumed_on_two_ranks(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "serial")
            os.mkdir(out)
            # A stale decomposed set in the folder: the fresh run removes it.
            np2 = self.ranks[2][0]
            for name in os.listdir(np2):
                if name.startswith("checkpoint_mpi"):
                    shutil.copy(os.path.join(np2, name), out)
            p = subprocess.Popen([BIN, "run", POUR, "--out", out, "--quiet"],
                                 stderr=subprocess.PIPE, text=True)
            wait_for(self, p, os.path.join(out, "particles_00005.vtp"))
            interrupt(self, p, out)
            self.assertEqual([n for n in os.listdir(out) if n.startswith("checkpoint")],
                             ["checkpoint.bin"])
            r = mpirun(2, "run", POUR, "--out", out, "--threads", "1", "--quiet", "--resume")
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertGreater(json.loads(read(os.path.join(out, "summary.json")))
                               ["resumed_from_step"], 0)
            self.check_same_as_serial(2, out)
            # The set it wrote replaced the serial checkpoint it resumed from.
            self.assertNotIn("checkpoint.bin", os.listdir(out))

    def test_kill_9_of_one_rank_then_resume(self):
        def kill_rank_1(p):
            pids = rank_pids(p.pid)
            self.assertEqual(sorted(pids), [0, 1])
            os.kill(pids[1], signal.SIGKILL)
        self.interrupt_and_resume(kill_rank_1)

    def test_the_flow_crosses_the_boxes(self):
        # Not a trivial split: contacts and wear happen, and the case has more spheres than
        # the sort threshold (so keys are re-assigned).
        with open(os.path.join(self.serial, "timeseries.csv")) as f:
            rows = f.read().splitlines()
        header, last = rows[0].split(","), rows[-1].split(",")
        self.assertGreater(float(last[header.index("contacts_particle_particle")]), 100)
        self.assertGreater(float(last[header.index("plate.impacts")]), 100)
        self.assertGreater(int(last[header.index("particles")]), 1024)


class DecomposedSourcesAreTheSerialRun(unittest.TestCase):
    """900 beads over a wearing STL plate, a factory feeding beads of mixed sizes from above
    (new spheres with the serial run's ids and order keys, inserted on every rank alike) and an
    outflow below (spheres deleted on their owner and their ghosts' ranks, the removed mass
    summed in key order); the count passes kMinSorted while they come and go."""

    @classmethod
    def setUpClass(cls):
        run_serial_and_decomposed(cls, FEED)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def check_same_as_serial(self, n):
        self.assertEqual(self.serial_run.returncode, 0, self.serial_run.stderr)
        out, r = self.ranks[n]
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        check_bitwise(self, self.serial, out, n, ("particles.pvd", "mesh_plate.pvd"),
                      11)  # t = 0, 0.02, …, 0.2

    def test_two_ranks_are_bitwise_the_serial_run(self):
        self.check_same_as_serial(2)

    def test_four_ranks_oversubscribed_are_bitwise_the_serial_run(self):
        self.check_same_as_serial(4)

    def test_spheres_came_and_went(self):
        came_and_went(self, self.serial, 100)


class DecomposedClumpsAreTheSerialRun(unittest.TestCase):
    """760 beads and 70 three-sphere clumps over a wearing STL plate, a factory feeding clumps
    from above (each clump owned whole by the box of its first sub-sphere, held whole by every
    rank near one of its sub-spheres, its body state exchanged each step) and an outflow below
    (clumps deleted whole); the count passes kMinSorted, so the units are re-sorted in Morton
    order (a clump at its centre of mass) while they come and go."""

    @classmethod
    def setUpClass(cls):
        run_serial_and_decomposed(cls, CLUMPS)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    SERIES = ("particles.pvd", "mesh_plate.pvd", "bodies.pvd")

    def check_same_as_serial(self, n):
        self.assertEqual(self.serial_run.returncode, 0, self.serial_run.stderr)
        out, r = self.ranks[n]
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        check_bitwise(self, self.serial, out, n, self.SERIES, 11)  # t = 0, 0.02, …, 0.2

    def test_two_ranks_are_bitwise_the_serial_run(self):
        self.check_same_as_serial(2)

    def test_four_ranks_oversubscribed_are_bitwise_the_serial_run(self):
        self.check_same_as_serial(4)

    def test_ctrl_c_on_two_ranks_then_resume_on_three(self):
        # The clumps come back from the rank files, the factory's and the outflow's state, the
        # sphere count and the next ids (of spheres and of clumps) from the manifest; the keys
        # continue on the new grid.
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "parts")
            p = start_mpirun(2, "run", CLUMPS, "--out", out, "--threads", "1", "--quiet")
            wait_for(self, p, os.path.join(out, "particles_00005.vtp"))
            p.send_signal(signal.SIGINT)
            _, err = p.communicate(timeout=60)
            self.assertNotEqual(p.returncode, 0, err)
            r = mpirun(3, "run", CLUMPS, "--out", out, "--threads", "1", "--quiet", "--resume")
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertGreater(json.loads(read(os.path.join(out, "summary.json")))
                               ["resumed_from_step"], 0)
            check_bitwise(self, self.serial, out, 3, self.SERIES, 11)

    def test_clumps_came_and_went(self):
        came_and_went(self, self.serial, 50)
        # Clumps both arrived and left: the bodies' count rose above the fill's and fell again.
        bodies = [int(re.search(rb'NumberOfPoints="(\d+)"', read(path)).group(1))
                  for _, path in pvd_files(os.path.join(self.serial, "bodies.pvd"))]
        self.assertEqual(bodies[0], 70)
        self.assertGreater(max(bodies), 100)
        self.assertLess(bodies[-1], max(bodies))


def run_chute_serially(cls, make_case):
    """The case make_case(folder) in the class's temporary folder cls.tmp (cls.case), run
    serially into cls.serial (cls.serial_run)."""
    cls.tmp = tempfile.TemporaryDirectory()
    cls.case = make_case(cls.tmp.name)
    cls.serial = os.path.join(cls.tmp.name, "serial")
    cls.serial_run = run("run", cls.case, "--out", cls.serial, "--threads", "1", "--quiet",
                         "--no-report", timeout=600)


def check_chute_bitwise(test, out, n, frames, series, files=()):
    """The coupled chute's run in `out` over n ranks is test's serial run (run_chute_serially):
    check_bitwise with the particle and mesh frames (`frames` each), the answer, coupling.csv,
    trace.csv and `files`, and each of `series` ({.pvd: its frame count}) frame by frame."""
    test.assertEqual(test.serial_run.returncode, 0, test.serial_run.stderr)
    check_bitwise(test, test.serial, out, n, ("particles.pvd", "mesh_plate.pvd"), frames,
                  keys=("stopped", "chute", "coupling"),
                  files=("coupling.csv", "trace.csv", *series, *files))
    for name, count in series.items():
        listed = pvd_files(os.path.join(test.serial, name))
        test.assertEqual(len(listed), count, name)
        for _, path in listed:
            test.assertEqual(read(os.path.join(out, os.path.basename(path))), read(path), path)


def chute_case(d, edits=(), name="mpi_chute.yaml"):
    """stream_on_plate.yaml made a small two-way coupled chute in folder d (its path): the
    stream lands on the plate within 0.05 s, so three of the five 0.05 s coupling intervals are
    rerun (each first pass starts from the previous interval's displacement), and two beads are
    traced; then `edits` (old, new) made to it."""
    with open(os.path.join(HERE, "cases", "stream_on_plate.yaml")) as f:
        text = f.read()
    for old, new in (("end_time: 1.2", "end_time: 0.25"),
                     ("min: [-0.02, -0.03, 0.30], max: [0.02, 0.03, 0.31]",
                      "min: [-0.02, -0.03, 0.10], max: [0.02, 0.03, 0.11]"),
                     ("mode: one_way, interval: 0.1", "mode: two_way, interval: 0.05"),
                     ("outputs: {every: 0.1, timeseries_every: 0.02}",
                      "outputs: {every: 0.05, timeseries_every: 0.01,\n"
                      "          trace: {ids: [5, 60], every_steps: 100}}"),
                     *edits):
        assert old in text, old
        text = text.replace(old, new)
    case = os.path.join(d, name)
    with open(case, "w") as f:
        f.write(text)
    return case


class DecomposedCoupledChuteIsTheSerialRun(unittest.TestCase):
    """The two-way coupled chute over 2 ranks (docs/mpi.md, "The coupled chute"): every rank
    solves the FEM under the per-triangle loads reduced in key order, so all accept or rerun an
    interval alike, go back to its start from the snapshot held in memory and deform their copy
    of the chute alike; rank 0 writes coupling.csv, the FEM frames, the answer and the report.
    (A coupled run stopped mid-interval and resumed: DecomposedWearEvolvingChuteIsTheSerialRun.)"""

    @classmethod
    def setUpClass(cls):
        run_chute_serially(cls, chute_case)
        cls.np2 = os.path.join(cls.tmp.name, "np2")
        cls.np2_run = mpirun(2, "run", cls.case, "--out", cls.np2, "--threads", "1", "--quiet")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def check_same_as_serial(self, out, n):
        check_chute_bitwise(self, out, n, 6,  # t = 0, 0.05, …, 0.25
                            {"fem.pvd": 5})  # one per interval

    def test_two_ranks_are_bitwise_the_serial_run(self):
        self.assertEqual(self.np2_run.returncode, 0, self.np2_run.stdout + self.np2_run.stderr)
        self.check_same_as_serial(self.np2, 2)
        # Reruns happened, and the chute moved under the beads.
        coupling = json.loads(read(os.path.join(self.np2, "summary.json")))["coupling"]
        self.assertGreaterEqual(coupling["passes"], coupling["intervals"] + 2)
        self.assertGreater(read(os.path.join(self.serial, "trace.csv")).count(b"\n"), 50)
        self.assertTrue(os.path.exists(os.path.join(self.np2, "report", "index.html")))


def wear_chute_case(d):
    """chute_case with a 4 mm plate under a 2 mm liner that wears (docs/liner-life.md): epochs
    of one 0.05 s interval from 0.05 s, each moving the deepest vertex by 0.3 mm (a tenth of
    the 3 mm beads' radius), so the deepest triangle reaches the 1.5 mm allowance at the third
    epoch's end (t = 0.2 s): worn through. A coarse FEM (20 × 5 elements per layer) keeps each
    epoch's refactorisation short; intervals 2 to 4 are rerun once."""
    return chute_case(d, (("liner: {thickness: 0.0}",
                           "plate: {thickness: 0.004}\n"
                           "  liner: {thickness: 0.002}\n"
                           "  elements: {along: 20, across: 5}\n"
                           "  wear_evolution: {start: 0.05, window: 0.05, max_step_over_radius: 0.1,"
                           " allowance: 0.0015}"),), "mpi_wear.yaml")


class DecomposedWearEvolvingChuteIsTheSerialRun(unittest.TestCase):
    """The wear-evolving chute over ranks (docs/mpi.md, "The coupled chute"): at each epoch's
    end every rank wears its copy of the chute mesh and thins its FEM liner from the same
    per-triangle wear (reduced in key order), so all go on alike and stop at wear-through at the
    same step; rank 0 writes liner_life.csv and liner.pvd. A run stopped on 2 ranks mid-interval
    after the first epoch resumes from its interval's start on 3 ranks, across the later epochs,
    and the files are the serial run's: the part before the stop comes from 2 ranks, the part
    after from 3 (2 and 4 ranks uninterrupted, and a resume on 2, checked by hand)."""

    @classmethod
    def setUpClass(cls):
        run_chute_serially(cls, wear_chute_case)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def check_same_as_serial(self, out, n):
        # The FEM frames, one per interval; the worn surface at the first epoch's start and
        # after each epoch.
        check_chute_bitwise(self, out, n, 5,  # t = 0, 0.05, …, 0.2
                            {"fem.pvd": 4, "liner.pvd": 4}, files=("liner_life.csv",))

    def test_stopped_after_an_epoch_on_two_ranks_then_resumed_on_three(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "parts")
            p = start_mpirun(2, "run", self.case, "--out", out, "--threads", "1", "--quiet",
                             "--no-report")
            # The SIGTERM that mpirun passes on for a Ctrl-C, sent to the ranks at once (mpirun
            # itself takes about 2 s), once the first epoch has closed (t = 0.1 s).
            wait_for(self, p, os.path.join(out, "liner_00001.vtp"))
            for pid in rank_pids(p.pid).values():
                os.kill(pid, signal.SIGTERM)
            _, err = p.communicate(timeout=60)
            self.assertNotEqual(p.returncode, 0, err)
            self.assertEqual(json.loads(read(os.path.join(out, "summary.json")))["status"],
                             "interrupted")
            r = mpirun(3, "run", self.case, "--out", out, "--threads", "1", "--quiet",
                       "--no-report", "--resume")
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            # From the start of an interval after the first epoch (1675 steps each) and before
            # the last epoch's end (step 6700): the worn chute and the thinned liner came back
            # from the set, and an epoch closed after the resume.
            summary = json.loads(read(os.path.join(out, "summary.json")))
            self.assertIn(summary["resumed_from_step"], (3350, 5025))
            self.check_same_as_serial(out, 3)
            self.assertEqual(summary["stopped"], "worn through")
            self.assertEqual(summary["chute"]["wear_evolution"]["epochs"], 3)
            self.assertGreaterEqual(summary["coupling"]["passes"],
                                    summary["coupling"]["intervals"] + 2)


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



class BadResumes(unittest.TestCase):
    """A checkpoint set that cannot be resumed: exit 2 from every rank, the reason once
    (rank 0) naming the file, no hang; the folder stays as it was."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.case = copy_case(cls.tmp.name, lambda t: t.replace("end_time: 0.12", "end_time: 0.02"))
        cls.done = os.path.join(cls.tmp.name, "done")
        cls.first = mpirun(2, "run", cls.case, "--out", cls.done, "--threads", "1", "--quiet")
        with open(os.path.join(cls.done, "summary.json")) as f:
            cls.slot = json.load(f)["checkpoint"]["sequence"] % 2

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def resume(self, edit, why, case=None):
        self.assertEqual(self.first.returncode, 0, self.first.stderr)
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "out")
            shutil.copytree(self.done, out)
            named = edit(out)
            # The lock file holds the pid of the last run that took it.
            def files():
                return {n: read(os.path.join(out, n)) for n in os.listdir(out)
                        if n != ".chutewear.lock"}
            before = files()
            args = ["run", case or self.case, "--out", out, "--quiet", "--resume"]
            r = mpirun(2, *args, timeout=120)
            self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
            errors = re.findall(r"^error: .*$", r.stderr, re.M)
            self.assertEqual(len(errors), 1, r.stderr)
            self.assertIn(named, errors[0])
            self.assertIn(why, errors[0])
            self.assertEqual(files(), before)

    def rank_file(self, out, rank):
        return os.path.join(out, f"checkpoint_mpi.{self.slot}.{rank}.bin")

    def test_a_missing_rank_file(self):
        def remove(out):
            os.remove(self.rank_file(out, 1))
            return self.rank_file(out, 1)
        self.resume(remove, "missing: rank 1's file of checkpoint")

    def test_a_damaged_rank_file(self):
        def damage(out):
            path = self.rank_file(out, 0)
            data = bytearray(read(path))
            data[len(data) // 2] ^= 0xFF
            with open(path, "wb") as f:
                f.write(data)
            return path
        self.resume(damage, "the checkpoint is damaged")

    def test_a_rank_file_of_another_set(self):
        def swap(out):
            other = os.path.join(out, f"checkpoint_mpi.{1 - self.slot}.1.bin")
            shutil.copy(other, self.rank_file(out, 1))
            return self.rank_file(out, 1)
        self.resume(swap, "MPI ranks, not of checkpoint")

    def test_no_checkpoint(self):
        def remove(out):
            os.remove(os.path.join(out, "checkpoint_mpi.bin"))
            return "checkpoint_mpi.bin"
        self.resume(remove, "no checkpoint to resume from")

    def test_a_changed_case(self):
        with tempfile.TemporaryDirectory() as d:
            case = copy_case(d, lambda t: t.replace("end_time: 0.12", "end_time: 0.02")
                             .replace("restitution: 0.5, sliding", "restitution: 0.6, sliding"))
            self.resume(lambda out: "checkpoint_mpi.bin", "written for a different version of",
                        case=case)



class AFailedRankSaysWhy(unittest.TestCase):
    """A run that fails (here a checkpoint file that cannot be written: a folder stands where
    its temporary goes) writes summary.json with its status and error, as a serial run does,
    and the rank that failed; the failed rank ends every rank (no hang)."""

    def failed(self, ranks, blocked):
        d = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, d)
        out = os.path.join(d, "out")
        os.makedirs(os.path.join(out, blocked, "keep"))
        args = ("run", POUR, "--out", out, "--threads", "1", "--quiet")
        r = mpirun(ranks, *args, timeout=120) if ranks > 1 else run(*args, timeout=120)
        self.assertNotEqual(r.returncode, 0, r.stdout + r.stderr)
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
        self.assertEqual(summary["status"], "failed")
        self.assertIn(blocked, summary["error"])
        self.assertIn(summary["error"], r.stderr)
        return summary

    def test_like_the_serial_run_with_the_rank(self):
        serial = self.failed(1, "checkpoint.bin.tmp")
        # The first checkpoint (sequence 1) of rank 1.
        decomposed = self.failed(2, "checkpoint_mpi.1.1.bin.tmp")
        self.assertEqual(decomposed.pop("mpi_rank"), 1)
        self.assertEqual(sorted(decomposed), sorted(serial))
        self.assertEqual(decomposed["resumable"], False)


if __name__ == "__main__":
    unittest.main()
