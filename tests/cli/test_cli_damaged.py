# SPDX-License-Identifier: MIT
"""Damaged input (issue 20, items 4, 6, 7 and 8): each is refused with exit code 2, a message
naming the file and the key, and no output folder. First the issue's own cases, then a seeded
generator of damaged copies of the tiny case (duplicate keys, non-finite numbers, overflowing
counts, huge sizes, keys that are not names)."""
import os
import random
import re
import resource
import shutil
import subprocess
import tempfile
import unittest

from cli_support import BIN, HERE, ROOT, TINY, run

PLATE = os.path.join(HERE, "cases", "stream_on_plate.yaml")
WEAR = os.path.join(ROOT, "cases", "wear-tester", "case.yaml")
DISC = os.path.join(ROOT, "cases", "disc-tester", "case.yaml")
SEED = 20  # the generator's seed: the same damaged cases on every run
MUTANTS_PER_CLASS = 12


def run_limited(args, limit_bytes):
    """The CLI with at most `limit_bytes` of address space (None: no limit)."""
    def limit():
        if limit_bytes:
            resource.setrlimit(resource.RLIMIT_AS, (limit_bytes, limit_bytes))
    return subprocess.run([BIN, *args], capture_output=True, text=True, timeout=60,
                          preexec_fn=limit)


def read(path):
    with open(path) as f:
        return f.read()


class Refused(unittest.TestCase):
    """Helpers: a text is written as bad.yaml, then `check` and `run` must refuse it."""

    def assert_refused(self, text, *expected, commands=("check", "run"), limit_bytes=None):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "bad.yaml")
            with open(path, "w") as f:
                f.write(text)
            out = os.path.join(d, "out")
            for command in commands:
                args = ("check", path) if command == "check" else ("run", path, "--out", out,
                                                                     "--quiet")
                r = run_limited(args, limit_bytes)
                self.assertEqual(r.returncode, 2, f"{command} accepted:\n{text}\n{r.stderr}")
                for e in expected:
                    self.assertIn(e.replace("FILE", path), r.stderr, text)
                self.assertFalse(os.path.exists(out), "bad input must not create the output")
            return r.stderr


class IssueCases(Refused):
    def test_duplicate_key_names_both_lines(self):  # item 4
        text = read(TINY).replace("density: 2500,", "density: 2500, density: -2500,", 1)
        self.assert_refused(text, "FILE:4: materials[0].density: the key 'density' is given twice "
                                  "(first at line 4)")

    def test_duplicate_top_level_block(self):  # item 4
        text = read(TINY) + "end_time: 5\n"
        self.assert_refused(text, "FILE:20: end_time: the key 'end_time' is given twice (first at "
                                  "line 8)")

    def test_chute_element_counts(self):  # item 6
        base = read(PLATE)
        for elements, expected in [
                ("{along: 0}", "chute.elements.along: must be an integer in [1, 2000], got '0'"),
                ("{across: 4294967297}",
                 "chute.elements.across: must be an integer in [1, 2000], got '4294967297'"),
                ("{through: -1}", "chute.elements.through: expected a non-negative integer")]:
            text = base.replace("  liner: {thickness: 0.0}\n",
                                "  liner: {thickness: 0.0}\n  elements: " + elements + "\n", 1)
            self.assert_refused(text, "FILE:", expected)

    def test_wear_rate_overflowing_its_unit(self):  # item 6
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "out")
            for rate in ("1e308m/s", "1e-320mm/h", "5e6mm/h"):
                r = run("calibrate", "wear", WEAR, "--out", out, "--quiet", "--measured-rate", rate)
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertIn("--measured-rate", r.stderr)
                self.assertIn(rate, r.stderr)
                self.assertFalse(os.path.exists(out))
            r = run("calibrate", "wear", WEAR, "--out", out, "--quiet", "--measured-depth",
                    "1e300mm", "--duration", "1e-300h")
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn("--measured-depth '1e300mm'", r.stderr)
            self.assertFalse(os.path.exists(out))

    def test_long_chute_plate(self):  # item 7: 9.6e7 triangles, about 22 GiB
        text = read(PLATE).replace("length: 0.8", "length: 2500", 1).replace(
            "width: 0.2", "width: 2500", 1).replace("triangle_size: 0.02", "triangle_size: 0.36", 1)
        # Under an 8 GiB address-space limit, on any machine.
        stderr = self.assert_refused(text, "FILE:26: walls[0]: plate 'plate': 9.6",
                                     "e+07 triangles needs about 2.39e+10 bytes (22.3 GiB) of "
                                     "memory for the mesh, more than the", limit_bytes=8 << 30)
        self.assertRegex(stderr, r"more than the [0-9.]+ GiB available; use fewer segments")

    def test_chute_fem_size(self):  # item 7
        text = read(PLATE).replace("  liner: {thickness: 0.0}\n", "  liner: {thickness: 0.0}\n"
                                   "  elements: {along: 2000, across: 2000}\n", 1)
        self.assert_refused(text, "FILE:34: chute: the plate's FEM would have 4e+06 hex20 "
                                  "elements, more than 2e+06")

    def test_fill_counts_and_boxes(self):  # item 7
        tiny = read(TINY)
        random_fill = tiny.replace("kind: lattice", "kind: random", 1).replace(
            "spacing: 0.006, count: 27", "count: 2147483648", 1)
        self.assert_refused(random_fill, "FILE:11: fills[0].count: this fill of 2.14748e+09 "
                                         "spheres makes more particles than a case may hold")
        big_box = tiny.replace("max: [0.02, 0.02, 0.03]", "max: [1000, 1000, 1000]", 1).replace(
            ", count: 27", "", 1)
        self.assert_refused(big_box, "FILE:10: fills[0]: this fill of 4.6",
                            "e+15 spheres makes more particles than a case may hold")

    def test_primitive_segment_counts(self):  # item 7
        text = read(TINY).replace(
            "outputs:", "  - {kind: cylinder, material: glass, radius: 1, height: 1,\n"
                        "     segments: 100000, axial_segments: 100000}\noutputs:", 1)
        self.assert_refused(text, "FILE:17: walls[1]: cylinder 'cylinder1': 2e+10 triangles are "
                                  "more than a mesh can number")

    def test_device_files(self):  # item 7
        r = run("check", "/dev/zero", timeout=20)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("/dev/zero: not a regular file", r.stderr)
        mesh = read(os.path.join(HERE, "cases", "mesh.yaml")).replace("file: plate_mm.stl",
                                                                      "file: /dev/zero", 1)
        self.assert_refused(mesh, "FILE:16: walls[0]: /dev/zero: not a regular file")

    def test_far_sphere(self):  # item 7
        text = read(TINY).replace("position: [0.01, 0.01, 0.04]", "position: [1e300, 0.01, 0.04]")
        self.assert_refused(text, "FILE:13: particles[0].position: must lie within 1e5 m of the "
                                  "origin")

    def test_key_that_is_not_a_name(self):  # item 8
        self.assert_refused("? [a, b]\n: 1\n" + read(TINY),
                            "FILE:1: (top level): a key must be a name, got [a, b]")

    def test_study_base_that_is_not_a_map(self):  # item 8
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "base.yaml"), "w") as f:
                f.write("- just\n- a list\n")
            study = os.path.join(d, "study.yaml")
            with open(study, "w") as f:
                f.write("study: s\nbase: base.yaml\nvary: {end_time: [0.1, 0.2]}\n")
            out = os.path.join(d, "out")
            r = run("sweep", study, "--out", out)
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn(study + ":2: base: the base case", r.stderr)
            self.assertIn("base.yaml is not a YAML mapping", r.stderr)
            self.assertFalse(os.path.exists(out))

    def test_scenario_strings_cannot_add_keys(self):  # item 8
        # Pasted into the generated text the name broke the line (not valid YAML); an emitter
        # quotes it.
        for scenario in (DISC, WEAR):
            text = re.sub(r"^name: .*$", 'name: "two_way, interval: -1"', read(scenario),
                          count=1, flags=re.M)
            self.assertIn('name: "two_way', text)
            r = run("check", self.write_beside(scenario, text))
            self.assertEqual(r.returncode, 0, r.stderr)

    def write_beside(self, scenario, text):
        d = tempfile.mkdtemp()
        self.addCleanup(shutil.rmtree, d)
        for f in os.listdir(os.path.dirname(scenario)):
            os.symlink(os.path.join(os.path.dirname(scenario), f), os.path.join(d, f))
        path = os.path.join(d, "scenario.yaml")
        with open(path, "w") as f:
            f.write(text)
        return path


# A "key: scalar" in the tiny case, block or flow style.
PAIR = re.compile(r"(?P<pre>^ *|[{,] *)(?P<key>[a-z_]+): (?P<value>[A-Za-z0-9_.+-]+)", re.M)


class DamagedCases(Refused):
    """Seeded mutants of the tiny case, MUTANTS_PER_CLASS of each class."""

    def setUp(self):
        self.tiny = read(TINY)
        self.pairs = list(PAIR.finditer(self.tiny))
        self.rng = random.Random(SEED)

    def mutants(self, make):
        for _ in range(MUTANTS_PER_CLASS):
            yield make()

    def check_all(self, make):
        for text, *expected in self.mutants(make):
            with self.subTest(text=text):
                self.assert_refused(text, "FILE:", *expected, commands=("run",))

    def test_duplicate_keys(self):
        def make():
            m = self.rng.choice(self.pairs)
            key, end = m["key"], m.end()
            before = self.tiny[:m.start("key")]
            if before.count("{") > before.count("}"):  # in a flow map: a second pair after it
                dup = f", {key}: {self.rng.choice(['0', '-1', 'x', '1e9'])}"
            else:  # a block line: the same line again below
                dup = "\n" + m["pre"] + f"{key}: " + self.rng.choice(['0', '-1', 'x', '1e9'])
            return self.tiny[:end] + dup + self.tiny[end:], f"the key '{key}' is given twice"
        self.check_all(make)

    def test_non_finite_numbers(self):
        numeric = [m for m in self.pairs if re.fullmatch(r"-?[0-9.]+(e-?[0-9]+)?", m["value"])]

        def make():
            m = self.rng.choice(numeric)
            bad = self.rng.choice([".nan", ".inf", "-.inf", ".NaN", "1e999", "-1e400"])
            return (self.tiny[:m.start("value")] + bad + self.tiny[m.end("value"):],
                    m["key"])
        self.check_all(make)

    def test_overflowing_counts(self):
        counts = [m for m in self.pairs if m["key"] in ("count", "seed", "every_steps")]
        self.assertTrue(counts)

        def make():
            m = self.rng.choice(counts)
            bad = self.rng.choice(["-1", "2.5", "18446744073709551616", "1e30",
                                   str(2 ** 64 + self.rng.randrange(10 ** 6))])
            return (self.tiny[:m.start("value")] + bad + self.tiny[m.end("value"):],
                    m["key"])
        self.check_all(make)

    def test_huge_sizes(self):
        def make():
            exponent = self.rng.randrange(7, 300)
            kind = self.rng.randrange(3)
            if kind == 0:  # a sphere far out
                return (self.tiny.replace("position: [0.01,", f"position: [1e{exponent},", 1),
                        "particles[0].position")
            if kind == 1:  # a lattice fill over a huge box
                return (self.tiny.replace("max: [0.02, 0.02, 0.03]",
                                          f"max: [1e{exponent}, 0.02, 0.03]", 1)
                        .replace(", count: 27", "", 1), "fills[0]")
            return (self.tiny.replace("count: 27", f"count: {2 ** 31 + 10 ** (exponent // 10)}", 1)
                    .replace("kind: lattice", "kind: random", 1)
                    .replace("spacing: 0.006, ", "", 1), "fills[0].count")
        self.check_all(make)

    def test_keys_that_are_not_names(self):
        def make():
            key = self.rng.choice(["[a, b]", "{x: 1}", "[]", "{}"])
            m = self.rng.choice([p for p in self.pairs if p["pre"].strip()])
            return (self.tiny[:m.end()] + f", ? {key}: 1" + self.tiny[m.end():],
                    "a key must be a name")
        self.check_all(make)


if __name__ == "__main__":
    unittest.main()
