# SPDX-License-Identifier: MIT
"""End to end: the bundled default transfer chute at the belt's design flow (80 % of its ISO 5048
capacity through the belt-bed inlet, upscaled lumps, stopping at a steady wear rate), made cheap
for CI; the scenario's bad throughput, upscaling and material input; the bundled custom-material
case (docs/transfer-chute.md, docs/validation.md "Coupling and the transfer chute")."""
import csv
import json
import os
import re
import tempfile
import unittest

from cli_support import ROOT, run

DEFAULT_CASE = os.path.join(ROOT, "cases", "transfer-chute", "case.yaml")


def write_case(d, text, name="case.yaml"):
    path = os.path.join(d, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def read_rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def default_text(**edits):
    """The bundled default case with `key: value` lines replaced (each must match once)."""
    with open(DEFAULT_CASE) as f:
        text = f.read()
    for pattern, new in edits.items():
        text, n = re.subn(pattern, new, text)
        assert n == 1, pattern
    return text


class RealThroughput(unittest.TestCase):
    """The bundled default at the belt's design flow (80 % of its ISO 5048 capacity through the
    belt-bed inlet), made cheap for CI with coarser lumps (s = 6) and a shorter budget: the
    throughput arrives on the chute, the bed on the belt carries it at belt speed, and the
    answer is stated in the units of the trade."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        text = default_text(**{r"factor: auto": "factor: 6", r"end_time: 3\.0": "end_time: 1.4",
                               r"steady_error: 0\.1 ": "steady_error: 0.3\n  steady_from: 1.0 "})
        cls.case = write_case(cls.tmp.name, text)
        cls.out = os.path.join(cls.tmp.name, "out")
        cls.result = run("run", cls.case, "--out", cls.out, "--quiet", "--threads", "2",
                         timeout=1200)
        if cls.result.returncode == 0:
            with open(os.path.join(cls.out, "summary.json")) as f:
                cls.summary = json.load(f)
            cls.rows = read_rows(os.path.join(cls.out, "timeseries.csv"))

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def setUp(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)

    def test_feeds_eighty_percent_of_the_belt_capacity(self):
        c = self.summary["chute"]
        self.assertAlmostEqual(c["belt_capacity"]["value"], 104.7, delta=0.1)
        # 10 significant digits in the expanded case.
        self.assertAlmostEqual(c["throughput"]["value"], 0.8 * c["belt_capacity"]["value"],
                               delta=1e-8 * c["throughput"]["value"])
        self.assertEqual(c["coarse_graining"], 6)
        with open(os.path.join(self.out, "case_expanded.yaml")) as f:
            expanded = f.read()
        self.assertIn("capacity 104.7 t/h", expanded)
        self.assertIn("(80 % of capacity) through the belt-bed inlet", expanded)
        # The factory keeps up: fed mass = rate × time within one insertion event (10 ms).
        q = c["throughput"]["kg_per_s"]
        t, fed = float(self.rows[-1]["time"]), float(self.rows[-1]["fed_mass"])
        self.assertAlmostEqual(fed, q * t, delta=0.01 * q + 1e-3 * q * t)

    def test_the_flow_over_the_chute_is_the_throughput(self):
        """Over the last 0.3 s the exit removes mass at the fed rate: the stream passes the
        chute without piling up. 10 %: a few hundred lumps leave in that time (counting noise
        ~5 %) and the bed on the chute still thickens slightly."""
        q = self.summary["chute"]["throughput"]["kg_per_s"]
        last = [r for r in self.rows if float(r["time"]) >= float(self.rows[-1]["time"]) - 0.3]
        span = float(last[-1]["time"]) - float(last[0]["time"])
        removed = (float(last[-1]["removed_mass"]) - float(last[0]["removed_mass"])) / span
        self.assertAlmostEqual(removed, q, delta=0.1 * q)

    def test_pressures_average_the_steady_window(self):
        """The answer's mean pressure averages the wear rate's window (from steady_from, the
        stream on the chute), not the whole run, of which the stream's approach is a large
        part: it must exceed the whole run's mean; the whole run's is kept beside it."""
        chute = self.summary["chute"]
        window = chute["pressure_window"]
        self.assertAlmostEqual(window[0], chute["wear_rate"]["window"][0], delta=0.05)
        self.assertAlmostEqual(window[1], self.summary["simulated_time"]["value"], delta=1e-6)
        self.assertGreater(chute["mean_pressure"]["value"],
                           1.2 * chute["whole_run_mean_pressure"]["value"])
        self.assertGreater(chute["normal_power"]["value"], 0.0)

    def test_answer_in_the_units_of_the_trade(self):
        c = self.summary["chute"]
        hours = c["duty"]["hours_per_year"]
        self.assertEqual(hours, 6000)
        for where in ("deepest_point", "p95_of_area", "mean"):
            w = c["wear"][where]
            self.assertGreater(w["mm_per_hour"], 0.0, where)
            self.assertAlmostEqual(w["mm_per_year"], w["mm_per_hour"] * hours,
                                   delta=1e-9 * w["mm_per_year"])
            self.assertAlmostEqual(w["mm_per_million_tonnes"],
                                   w["mm_per_hour"] / c["throughput"]["value"] * 1e6,
                                   delta=1e-9 * w["mm_per_million_tonnes"])
            self.assertAlmostEqual(w["liner_life_hours"], 10.0 / w["mm_per_hour"],
                                   delta=1e-9 * w["liner_life_hours"])
            self.assertGreater(w["mm_per_hour_std_error"], 0.0)
        deep, p95, mean = (c["wear"][k]["mm_per_hour"] for k in
                           ("deepest_point", "p95_of_area", "mean"))
        self.assertGreaterEqual(deep, p95)
        self.assertGreater(p95, mean)
        self.assertGreaterEqual(c["wear_rate"]["batches"], 6)
        with open(os.path.join(self.out, "report", "index.html")) as f:
            page = f.read()
        self.assertLess(page.index('id="answer"'), page.index('id="key-numbers"'))
        self.assertIn("mm/year", page)

    def test_the_default_computes_abrasion_and_says_so(self):
        # No measured Finnie k exists for coal on steel: the default case has no impact
        # erosion (docs/transfer-chute.md, "Abrasion and erosion"), and its life says so.
        c = self.summary["chute"]
        self.assertIsNone(c["abrasion_and_erosion"])
        self.assertEqual(c["liner_life"]["from"], "archard")
        self.assertTrue(any(a.startswith("sliding abrasion only")
                            for a in c["liner_life"]["assumptions"]))


class ScenarioInput(unittest.TestCase):
    """Bad throughput, upscaling and material input: exit 2, the user's file, key and value in
    the message, and nothing written."""

    def check_refused(self, text, *needles):
        with tempfile.TemporaryDirectory() as d:
            case = write_case(d, text)
            out = os.path.join(d, "out")
            r = run("run", case, "--out", out, "--quiet")
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn(case, r.stderr)
            self.assertNotIn("expanded scenario", r.stderr)
            for needle in needles:
                self.assertIn(needle, r.stderr)
            self.assertFalse(os.path.exists(out), "an output folder was written")

    def test_scale_factor_below_one(self):
        self.check_refused(default_text(**{r"factor: auto": "factor: 0.5"}),
                           "coarse_graining.factor", "0.5")

    def test_scale_factor_making_lumps_too_large_for_the_belt(self):
        self.check_refused(default_text(**{r"factor: auto": "factor: 9"}),
                           "coarse_graining.factor", "1/8 of the belt")

    def test_throughput_above_twice_the_capacity(self):
        self.check_refused(default_text(**{r"fill: 0\.8": "throughput: 250 t/h"}), "feed",
                           "more than twice the belt's capacity", "104.7 t/h")

    def test_throughput_without_a_unit(self):
        self.check_refused(default_text(**{r"fill: 0\.8": "throughput: 84"}),
                           "feed.throughput", "t/h or kg/s")

    def test_custom_material_without_a_shape_points_at_the_users_key(self):
        text = default_text(**{r"material: coal": "material: {name: ore, density: 3000, "
                               "shear_modulus: 1.0e6, poisson_ratio: 0.3, restitution: 0.3, "
                               "sliding_friction: 0.5, rolling_friction: 0.02, "
                               "wall_sliding_friction: 0.4, wall_rolling_friction: 0.02, "
                               "archard_coefficient: 1.0e-15}"})
        self.check_refused(text, "material", "particle: {radius: R}")

    def test_a_life_from_erosion_without_its_coefficient(self):
        self.check_refused(default_text(**{r"  supports: clamped_edges\n":
                                           "  supports: clamped_edges\n"
                                           "  liner_life_from: sum\n"}),
                           "chute.liner_life_from", "needs chute.erosion_coefficient", "sum")

    def test_injected_coupling_mode_is_refused(self):
        self.check_refused(default_text(**{r"mode: two_way": 'mode: "two_way, interval: -1"'}),
                           "coupling.mode", "two_way, one_way or none")

class CustomMaterial(unittest.TestCase):
    def test_the_bundled_custom_material_case_runs(self):
        """cases/transfer-chute-custom: a material given value by value, spheres, one-way
        coupling; shortened to the stream's first contact with the chute."""
        path = os.path.join(ROOT, "cases", "transfer-chute-custom", "case.yaml")
        with open(path) as f:
            text = f.read().replace("end_time: 2.5", "end_time: 1.2").replace(
                "steady_error: 0.15", "steady_from: 0.85")
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "out")
            r = run("run", write_case(d, text), "--out", out, "--quiet", "--no-report",
                    timeout=900)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(os.path.join(out, "case_expanded.yaml")) as f:
                expanded = f.read()
            self.assertIn("materials: [ore, steel]", expanded)
            with open(os.path.join(out, "summary.json")) as f:
                summary = json.load(f)
            # 60 t/h as 16.67 kg/s in the expanded case's 10 significant digits.
            self.assertAlmostEqual(summary["chute"]["throughput"]["value"], 60.0, delta=1e-6)
            self.assertGreater(summary["chute"]["normal_energy"]["value"], 0.0)


if __name__ == "__main__":
    unittest.main()
