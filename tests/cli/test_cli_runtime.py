# SPDX-License-Identifier: MIT
"""The CLI on a real machine (issue 20, items 3, 5, 6, 9–13): the thread count and OpenMP wait
policy it picks, checks that must refuse a case before its output folder is written, the folder
lock, damaged checkpoints, output paths, Ctrl-C during a long insertion, and a full disk."""
import json
import os
import re
import resource
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

from cli_support import BIN, HERE, ROOT, TINY, run

STREAM = os.path.join(HERE, "cases", "stream_on_plate.yaml")


def write(d, name, text):
    path = os.path.join(d, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def edited(path, old, new):
    with open(path) as f:
        text = f.read()
    if old not in text:
        raise AssertionError(f"{old!r} not in {path}")
    return text.replace(old, new)


def env_without_wait_policy(**extra):
    env = {k: v for k, v in os.environ.items() if k not in ("OMP_WAIT_POLICY", "GOMP_SPINCOUNT")}
    env.update(extra)
    return env


# A tiny case that runs for many seconds (1.5 million steps of 28 spheres), with few outputs.
LONG_TINY = (("end_time: 0.05", "end_time: 50"), ("every: 0.01", "every: 25"),
             ("  trace: {ids: [1, 28], every_steps: 5}\n", ""))


def long_tiny(d):
    with open(TINY) as f:
        text = f.read()
    for old, new in LONG_TINY:
        text = text.replace(old, new)
    return write(d, "long.yaml", text)


def wait_for(test, proc, path, seconds=60):
    deadline = time.time() + seconds
    while not os.path.exists(path):
        test.assertIsNone(proc.poll(), "the run ended before writing " + path)
        test.assertLess(time.time(), deadline, f"no {path} after {seconds} s")
        time.sleep(0.01)


class Threads(unittest.TestCase):
    def test_program_sets_a_passive_wait_policy(self):
        """libgomp spins at every barrier unless told otherwise, which made 2 threads 2-7x
        slower than 1 beside a busy process (item 3). The program makes it wait passively:
        libgomp reports the spin count it uses under OMP_DISPLAY_ENV=verbose (300000 by
        default, 0 when passive); a user's own setting is kept."""
        def spin_count(**env):
            r = subprocess.run([BIN, "check", TINY], capture_output=True, text=True,
                               env=env_without_wait_policy(OMP_DISPLAY_ENV="verbose", **env))
            self.assertEqual(r.returncode, 0, r.stderr)
            # The last report: the program's own start, after it set the policy and restarted.
            return re.findall(r"GOMP_SPINCOUNT = '(\d+)'", r.stderr)[-1]
        self.assertEqual(spin_count(), "0")
        self.assertEqual(spin_count(OMP_WAIT_POLICY="ACTIVE"), "30000000000")
        self.assertEqual(spin_count(GOMP_SPINCOUNT="10000"), "10000")

    def test_program_starts_no_blas_thread_pool(self):
        """OpenBLAS starts a thread per core when it loads, which spin in sched_yield and are
        never used (CHOLMOD runs its BLAS on one thread). The program sets
        OPENBLAS_NUM_THREADS=1 before its libraries load: a one-thread run is one thread; a
        user's own setting is kept."""
        if len(os.sched_getaffinity(0)) < 2:
            self.skipTest("needs 2 or more cores for OpenBLAS to start a pool")

        def running(**env):
            with tempfile.TemporaryDirectory() as d:
                case = long_tiny(d)
                out = os.path.join(d, "out")
                environment = {k: v for k, v in os.environ.items() if k != "OPENBLAS_NUM_THREADS"}
                environment.update(env)
                proc = subprocess.Popen([BIN, "run", case, "--out", out, "--threads", "1",
                                         "--quiet"], env=environment,
                                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                try:
                    wait_for(self, proc, os.path.join(out, "timeseries.csv"))
                    with open(f"/proc/{proc.pid}/environ", "rb") as f:
                        variables = dict(v.split(b"=", 1) for v in f.read().split(b"\0") if v)
                    return (variables.get(b"OPENBLAS_NUM_THREADS"),
                            len(os.listdir(f"/proc/{proc.pid}/task")))
                finally:
                    proc.kill()
                    proc.wait()

        self.assertEqual(running(), (b"1", 1))
        self.assertEqual(running(OPENBLAS_NUM_THREADS="2")[0], b"2")

    def test_default_thread_count_follows_the_affinity_mask(self):
        """A process bound to one core (taskset, a batch system) runs one thread by default."""
        if len(os.sched_getaffinity(0)) < 2:
            self.skipTest("needs a machine with 2 or more cores to tell the counts apart")
        one = min(os.sched_getaffinity(0))
        with tempfile.TemporaryDirectory() as d:
            r = subprocess.run([BIN, "run", TINY, "--out", d, "--quiet"], capture_output=True,
                               text=True, preexec_fn=lambda: os.sched_setaffinity(0, {one}))
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(d, "summary.json")) as f:
                self.assertEqual(json.load(f)["threads"], 1)

    def test_thread_and_checkpoint_options_are_checked(self):
        """--threads 0 used to print CLI11's bound (DBL_MAX, 309 digits); --checkpoint-every
        nan was accepted (item 6)."""
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "out")
            for args, value in ((["--threads", "0"], "0"), (["--threads", "1.5"], "1.5"),
                                (["--checkpoint-every", "nan"], "nan"),
                                (["--checkpoint-every", "inf"], "inf"),
                                (["--checkpoint-every", "-1"], "-1")):
                r = run("run", TINY, "--out", out, *args)
                self.assertEqual(r.returncode, 2, args)
                self.assertIn(args[0], r.stderr)
                self.assertIn(f"'{value}'", r.stderr)
                self.assertLess(len(r.stderr), 300, r.stderr)
                self.assertFalse(re.search(r"\d{20}", r.stderr), r.stderr)
            self.assertFalse(os.path.exists(out))


class RefusedBeforeWriting(unittest.TestCase):
    """Item 5: a chute the FEM cannot take is refused with file, key and value, exit 2, and
    no output folder (these checks used to run after mesh_*.stl and timeseries.csv)."""

    def refused(self, text, *expected):
        with tempfile.TemporaryDirectory() as d:
            case = write(d, "case.yaml", text)
            out = os.path.join(d, "out")
            for command in (["check", case], ["run", case, "--out", out, "--quiet"]):
                r = run(*command)
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertIn(case, r.stderr)
                for e in expected:
                    self.assertIn(e, r.stderr)
            self.assertFalse(os.path.exists(out), os.listdir(out) if os.path.exists(out) else "")

    def test_moving_chute(self):
        self.refused(edited(STREAM, "    triangle_size: 0.02\n",
                            "    triangle_size: 0.02\n    motion: {velocity: [0.1, 0, 0]}\n"),
                     "chute.mesh", "'plate' moves", "(0.1, 0, 0)")

    def test_folded_chute_held_by_a_support_that_misses_it(self):
        # A chute need not be flat any more (the wedge FEM takes any surface, docs/fem.md): an
        # open box is accepted, but a support whose plane meets none of its edges is refused.
        box = edited(STREAM, "  - kind: plate ", "  - kind: open_box ").replace(
            "    width: 0.2\n", "    width: 0.2\n    height: 0.1\n")
        self.refused(box.replace("  mesh: plate\n", "  mesh: plate\n  supports:\n    - {type: "
                                 "clamped, plane: {point: [5, 0, 0], normal: [1, 0, 0]}}\n"),
                     "chute.supports[0]", "picks no")

    def test_chute_plate_with_a_singular_stiffness_matrix(self):
        """A liner a quadrillion times softer than the steel leaves its nodes with round-off
        stiffness: the message used to have neither file nor key."""
        self.refused(edited(STREAM, "liner: {thickness: 0.0}",
                            "liner: {thickness: 0.01, youngs_modulus: 1.0e-4}"),
                     "chute:", "liner: thickness 0.01 m, youngs_modulus 0.0001 Pa", "singular")

    def test_disc_calibration_with_an_empty_name(self):
        """It used to leave an empty out/runs/ and cite a line of the expanded scenario."""
        case = os.path.join(HERE, "..", "..", "cases", "disc-tester", "case.yaml")
        with tempfile.TemporaryDirectory() as d:
            shutil.copy(os.path.join(os.path.dirname(case), "measured_profile.csv"), d)
            path = write(d, "disc.yaml", edited(case, "\nname: disc-tester", "\nname: ''"))
            out = os.path.join(d, "out")
            r = run("calibrate", "disc", path, "--out", out, "--quiet")
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn(path + ":", r.stderr)
            self.assertIn("name", r.stderr)
            self.assertNotIn("expanded", r.stderr)
            self.assertFalse(os.path.exists(out))


class OutputFolder(unittest.TestCase):
    def test_second_run_into_the_same_folder_is_refused(self):
        """Item 9: two runs into one --out used to mix their rows in one timeseries.csv."""
        with tempfile.TemporaryDirectory() as d:
            case, out = long_tiny(d), os.path.join(d, "out")
            first = subprocess.Popen([BIN, "run", case, "--out", out, "--quiet"],
                                     stderr=subprocess.PIPE, text=True)
            try:
                wait_for(self, first, os.path.join(out, "checkpoint.bin"))
                r = run("run", TINY, "--out", out, "--quiet")
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertIn("another chutewear run", r.stderr)
                self.assertIn(f"process {first.pid}", r.stderr)
                self.assertIsNone(first.poll(), "the first run stopped")
            finally:
                first.send_signal(signal.SIGINT)
                _, err = first.communicate(timeout=60)
            self.assertEqual(first.returncode, 130, err)
            with open(os.path.join(out, "timeseries.csv")) as f:
                steps = [int(line.split(",")[1]) for line in list(f)[1:]]
            self.assertEqual(steps, sorted(steps), "rows of two runs in one file")
            # Once the first has ended, the folder is free again.
            r = run("run", TINY, "--out", out, "--quiet")
            self.assertEqual(r.returncode, 0, r.stderr)

    def test_damaged_checkpoint_is_refused(self):
        """Item 10: a checkpoint with one flipped byte used to resume silently."""
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "out")
            self.assertEqual(run("run", TINY, "--out", out, "--quiet").returncode, 0)
            path = os.path.join(out, "checkpoint.bin")
            with open(path, "r+b") as f:
                data = bytearray(f.read())
                data[len(data) // 2] ^= 0x04
                f.seek(0)
                f.write(data)
            r = run("run", TINY, "--out", out, "--quiet", "--resume")
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn(path, r.stderr)
            self.assertIn("damaged", r.stderr)

    def test_out_naming_a_file(self):
        """Item 11: exit 2 (bad input), not 1, and the file is left alone."""
        with tempfile.TemporaryDirectory() as d:
            path = write(d, "taken", "mine\n")
            r = run("run", TINY, "--out", path, "--quiet")
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn(path, r.stderr)
            self.assertIn("not a folder", r.stderr)
            with open(path) as f:
                self.assertEqual(f.read(), "mine\n")

    def test_fem_out_naming_a_file(self):
        """`fem --out FILE` gave exit 1 after solving; now exit 2 before, as `run` does."""
        plate = os.path.join(ROOT, "cases", "plate", "case.yaml")
        with tempfile.TemporaryDirectory() as d:
            path = write(d, "taken", "mine\n")
            r = run("fem", plate, "--out", path, "--quiet")
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn(path, r.stderr)
            self.assertIn("not a folder", r.stderr)
            with open(path) as f:
                self.assertEqual(f.read(), "mine\n")
            self.assertEqual(os.listdir(d), ["taken"])

    def test_case_names_that_are_not_folder_names(self):
        """Item 11: `name: ../escape` wrote outside results/, an empty name into results/."""
        for name, shown in (("../escape", "../escape"), ("''", "''"), ("a/b", "a/b"), ("..", "..")):
            with tempfile.TemporaryDirectory() as d:
                case = write(d, "case.yaml", edited(TINY, "name: tiny", "name: " + name))
                work = os.path.join(d, "work")
                os.mkdir(work)
                r = subprocess.run([BIN, "run", case, "--quiet"], cwd=work, capture_output=True,
                                   text=True, timeout=120)
                self.assertEqual(r.returncode, 2, name + ": " + r.stderr)
                self.assertIn(case + ":2: name", r.stderr)
                self.assertEqual(sorted(os.listdir(d)), ["case.yaml", "work"], name)
                self.assertEqual(os.listdir(work), [], name)


class LongRuns(unittest.TestCase):
    def test_ctrl_c_during_a_long_first_insertion(self):
        """Item 12: a factory placing 200 000 spheres in a region the 20 000 triangles of a
        plate cut through (so each attempt is tested against all of them: an insertion tests
        only the triangles its region can reach) takes minutes in its first insertion event;
        Ctrl-C used to wait for it. Now the run stops within the 30 s allowed here (in practice
        at once) and can be resumed from the checkpoint written before the loop."""
        text = """name: slow-insertion
materials:
  - {name: glass, density: 2500, shear_modulus: 1.0e6, poisson_ratio: 0.25}
interactions:
  - {materials: [glass, glass], restitution: 0.5, sliding_friction: 0.5}
time_step: {rayleigh_fraction: 0.1}
end_time: 0.001
factories:
  - {name: feed, region: {box: {min: [0, 0, -0.5], max: [1, 1, 0.5]}}, material: glass,
     radius: 0.002, count: 200000, seed: 1}
walls:
  - {kind: plate, name: floor, material: glass, length: 1, width: 1, triangle_size: 0.01}
"""
        with tempfile.TemporaryDirectory() as d:
            case, out = write(d, "case.yaml", text), os.path.join(d, "out")
            p = subprocess.Popen([BIN, "run", case, "--out", out, "--quiet"],
                                 stderr=subprocess.PIPE, text=True)
            try:
                wait_for(self, p, os.path.join(out, "checkpoint.bin"))
                time.sleep(0.5)  # into the insertion event
                p.send_signal(signal.SIGINT)
                _, err = p.communicate(timeout=30)
            finally:
                if p.poll() is None:
                    p.kill()
                    p.communicate()
            self.assertEqual(p.returncode, 130, err)
            with open(os.path.join(out, "summary.json")) as f:
                summary = json.load(f)
            self.assertEqual(summary["status"], "interrupted")
            self.assertEqual(summary["steps"], 0)
            self.assertIn("--resume", err)

    def full_disk(self, limit):
        """Runs the tiny case with every file limited to `limit` bytes (RLIMIT_FSIZE, as a full
        disk: a write past it fails with EFBIG once SIGXFSZ is ignored)."""
        def limit_files():
            signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
        d = tempfile.mkdtemp()
        self.addCleanup(subprocess.run, ["rm", "-rf", d])
        out = os.path.join(d, "out")
        r = subprocess.run([BIN, "run", TINY, "--out", out, "--quiet"], capture_output=True,
                           text=True, preexec_fn=limit_files, timeout=120)
        return r, out

    def test_full_disk_leaves_no_temporaries_and_says_why(self):
        """Item 13: the run used to leave *.tmp files and no summary.json. The checkpoint is the
        largest file (~10 kB): a limit above the frames and below it fails the first one."""
        r, out = self.full_disk(6000)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertFalse([n for n in os.listdir(out) if n.endswith(".tmp")], os.listdir(out))
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
        self.assertEqual(summary["status"], "failed")
        self.assertIn("checkpoint.bin", summary["error"])
        self.assertIn(summary["error"], r.stderr)

    def test_full_disk_without_room_for_the_summary(self):
        """When even summary.json cannot be written, stderr says why the run stopped and that
        the summary could not record it."""
        r, out = self.full_disk(100)
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("summary.json could not record it", r.stderr)
        self.assertFalse([n for n in os.listdir(out) if n.endswith(".tmp")], os.listdir(out))


if __name__ == "__main__":
    unittest.main()
