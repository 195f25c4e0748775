# SPDX-License-Identifier: MIT
"""End to end: `chutewear calibrate disc|wear` on shortened rigs (docs/calibration.md): bad
input is exit code 2 naming file, key and value with nothing written; a disc search writes its
results and a material file that a case reads; the wear calibration returns W and its map."""
import csv
import json
import os
import re
import subprocess
import tempfile
import unittest

from cli_support import BIN, ROOT, run

DISC = os.path.join(ROOT, "cases", "disc-tester", "case.yaml")
WEAR = os.path.join(ROOT, "cases", "wear-tester", "case.yaml")


def shortened_disc(text):
    """The bundled disc tester at scale 0.2 (about 280 grains), 0.5 s, searching mu_s_pg alone
    with 4 design runs and one refinement round."""
    edits = [(r"scale: 0\.4", "scale: 0.2"), (r"end_time: 1\.5", "end_time: 0.5"),
             (r"from: 0\.9", "from: 0.3"),
             (r"mu_s_pp: \[0\.3, 0\.7\]", ""), (r"mu_r_pp: \[0\.005, 0\.06\]", ""),
             (r"mu_r_pg: \[0\.01, 0\.05\]", ""),
             (r"samples: 16", "samples: 4"), (r"refinements: 2", "refinements: 1")]
    for pattern, new in edits:
        text, n = re.subn(pattern, new, text)
        assert n == 1, pattern
    return text


def shortened_wear(text):
    """The bundled wear tester as a 60 mm disc at 600 rpm in a 30 mm slice for 0.16 s."""
    edits = [(r"disc_diameter: 0\.150", "disc_diameter: 0.06"), (r"spacing: 0\.080", "spacing: 0.03"),
             (r"shaft_diameter: 0\.030", "shaft_diameter: 0.012"),
             (r"bed_depth: 0\.040", "bed_depth: 0.02"), (r"rpm: 2000", "rpm: 600"),
             (r"radial_segments: 15", "radial_segments: 4"), (r"segments: 48", "segments: 16"),
             (r"end_time: 0\.6", "end_time: 0.16"), (r"steady_from: 0\.3 ", "steady_from: 0.08 ")]
    for pattern, new in edits:
        text, n = re.subn(pattern, new, text)
        assert n == 1, pattern
    return text


class CalibrationFiles(unittest.TestCase):
    """A temporary folder with the bundled disc tester's text and its measured profile."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.d = self.tmp.name
        with open(DISC) as f:
            self.disc = f.read()
        with open(os.path.join(ROOT, "cases", "disc-tester", "measured_profile.csv")) as f:
            self.write("measured_profile.csv", f.read())

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, name, text):
        path = os.path.join(self.d, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w") as f:
            f.write(text)
        return path


class CalibrationCli(CalibrationFiles):
    def expect_bad(self, args, *fragments):
        out = os.path.join(self.d, "out")
        r = run(*args, "--out", out)
        self.assertEqual(r.returncode, 2, r.stderr)
        for fragment in fragments:
            self.assertIn(fragment, r.stderr)
        self.assertFalse(os.path.exists(out), "nothing may be written on bad input")

    def test_bad_disc_input(self):
        self.write("empty.csv", "")
        cfg = self.write("empty.yaml", self.disc.replace("measured_profile.csv", "empty.csv"))
        self.expect_bad(["calibrate", "disc", cfg], "empty.yaml:", "calibration.measured",
                        "empty.csv: empty file")
        cfg = self.write("inverted.yaml", self.disc.replace("[0.3, 0.5]", "[0.5, 0.3]"))
        self.expect_bad(["calibrate", "disc", cfg], "calibration.parameters.mu_s_pg",
                        "low < high", "[0.5, 0.3]")
        cfg = self.write("unknown.yaml", self.disc.replace("mu_r_pg: [", "mu_x_pg: ["))
        self.expect_bad(["calibrate", "disc", cfg], "calibration.parameters", "mu_x_pg")

    def test_bad_wear_input(self):
        self.expect_bad(["calibrate", "wear", WEAR, "--measured-rate", "4.317e-5mm/week"],
                        "--measured-rate", "mm/week")
        self.expect_bad(["calibrate", "wear", WEAR], "--measured-rate")
        self.expect_bad(["calibrate", "wear", DISC, "--measured-rate", "1mm/h"],
                        "scenario: wear_tester")

    def test_disc_calibration_end_to_end(self):
        cfg = self.write("disc.yaml", shortened_disc(self.disc))
        out = os.path.join(self.d, "cal")
        r = run("calibrate", "disc", cfg, "--out", out, timeout=600)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(out, "calibration.json")) as f:
            j = json.load(f)
        self.assertEqual([p["name"] for p in j["parameters"]], ["mu_s_pg"])
        self.assertTrue(0.3 <= j["best"]["mu_s_pg"] <= 0.5)
        self.assertEqual(j["best"]["mu_s_pp"], 0.34)  # not searched: the rig's value
        # The verdict: identified with an interval around the value inside the range, or left
        # at its prior with the whole range as its interval.
        p = j["parameters"][0]
        self.assertEqual(p["value"], j["best"]["mu_s_pg"])
        self.assertEqual(j["not_identified"], [] if p["identified"] else ["mu_s_pg"])
        if p["identified"]:
            self.assertTrue(0.3 <= p["interval"][0] <= p["value"] <= p["interval"][1] <= 0.5)
        else:
            self.assertEqual(p["value"], p["prior"])
            self.assertEqual(p["interval"], [0.3, 0.5])
        self.assertGreater(j["cv_sigma_m"], 0.0)
        with open(os.path.join(out, "doe.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertGreaterEqual(len(rows), 5)
        self.assertTrue(os.path.exists(os.path.join(out, "confirmation", "particles.pvd")))
        # The material file at the top of a case: the case reads it.
        with open(os.path.join(out, "material.yaml")) as f:
            fragment = f.read()
        case = self.write("uses_material.yaml", fragment + (
            "time_step: {value: 1.0e-5}\nend_time: 0.001\n"
            "particles:\n  - {position: [0, 0, 0.01], radius: 0.002, material: soybean}\n"
            "walls:\n  - {kind: plane, name: floor, material: steel, point: [0, 0, 0], "
            "normal: [0, 0, 1]}\n"))
        r = run("check", case)
        self.assertEqual(r.returncode, 0, r.stderr)

    def test_wear_calibration_end_to_end(self):
        with open(WEAR) as f:
            cfg = self.write("wear.yaml", shortened_wear(f.read()))
        out = os.path.join(self.d, "wear")
        r = run("calibrate", "wear", cfg, "--measured-depth", "0.079mm", "--duration", "70d",
                "--out", out, timeout=600)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(out, "calibration.json")) as f:
            j = json.load(f)
        self.assertAlmostEqual(j["measured_rate_mm_h"], 0.079 / 1680, places=12)
        w = j["archard_coefficient_1_Pa"]
        self.assertAlmostEqual(w / j["reference_archard_1_Pa"],
                               j["measured_rate_mm_h"] / j["simulated_rate_mm_h"], places=9)
        with open(os.path.join(out, "wear_map.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 4 + 4 + 1)  # two faces of 4 rings and the rim
        with open(os.path.join(out, "material.yaml")) as f:
            self.assertIn("archard_coefficient: %.6g" % w, f.read())

    def test_wear_calibration_runs_on_the_cores_it_may_use(self):
        """It took min(2, hardware_concurrency) threads, 2 even when bound to one core (a batch
        system's binding, taskset); now min(2, available cores), as `run` (AvailableCores.*)."""
        if len(os.sched_getaffinity(0)) < 2:
            self.skipTest("needs a machine with 2 or more cores to tell the counts apart")
        one = min(os.sched_getaffinity(0))
        with open(WEAR) as f:
            cfg = self.write("wear.yaml", shortened_wear(f.read()))
        out = os.path.join(self.d, "wear")
        r = subprocess.run([BIN, "calibrate", "wear", cfg, "--measured-depth", "0.079mm",
                            "--duration", "70d", "--out", out], capture_output=True, text=True,
                           timeout=600, preexec_fn=lambda: os.sched_setaffinity(0, {one}))
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(os.path.join(out, "run", "summary.json")) as f:
            self.assertEqual(json.load(f)["threads"], 1)


# The chain's chute: the transfer chute's default rig, fed lightly, for 0.05 s — long enough to
# read the case it ran (summary.json inputs), not to measure wear.
TINY_CHUTE = """scenario: transfer_chute
material: {file: wear/material.yaml}
feed: {mass_flow_rate: 0.5}
coarse_graining: {factor: 2}
coupling: {mode: none}
chute: {steady_from: 0.01}
end_time: 0.05
"""


class LabToChute(CalibrationFiles):
    """The paper's chain (docs/calibration.md, "From the lab to the chute"): the disc
    calibration's material file starts the wear calibration, whose file feeds the chute."""

    def test_disc_then_wear_then_chute(self):
        disc_out, wear_out = os.path.join(self.d, "disc"), os.path.join(self.d, "wear")
        # Priors unlike the presets' and the wear tester's own, so the chute shows where its
        # values came from (an unidentified μs,pg stays at its prior 0.36).
        disc, n = re.subn(r"coefficients: \{.*\}", "coefficients: {mu_s_pp: 0.37, mu_r_pp: "
                          "0.011, mu_s_pg: 0.36, mu_r_pg: 0.017}", shortened_disc(self.disc))
        self.assertEqual(n, 1)
        cfg = self.write("disc.yaml", disc)
        r = run("calibrate", "disc", cfg, "--out", disc_out, "--quiet", timeout=600)
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(WEAR) as f:
            wear = shortened_wear(f.read())
        wear, n = re.subn(r"material: soybean\n", "material: {file: disc/material.yaml}\n", wear)
        self.assertEqual(n, 1)
        wear, n = re.subn(r"coefficients: .*\n", "", wear)   # the file's coefficients, not these
        self.assertEqual(n, 1)
        r = run("calibrate", "wear", self.write("wear.yaml", wear), "--measured-rate",
                "4.317e-5mm/h", "--out", wear_out, "--quiet", timeout=600)
        self.assertEqual(r.returncode, 0, r.stderr)
        chute_out = os.path.join(self.d, "chute")
        r = run("run", self.write("chute.yaml", TINY_CHUTE), "--out", chute_out, "--quiet",
                "--threads", "1", timeout=600)
        self.assertEqual(r.returncode, 0, r.stderr)

        with open(os.path.join(disc_out, "calibration.json")) as f:
            disc = json.load(f)
        with open(os.path.join(wear_out, "calibration.json")) as f:
            wear = json.load(f)
        with open(os.path.join(chute_out, "summary.json")) as f:
            chute = json.load(f)
        best, w = disc["best"], wear["archard_coefficient_1_Pa"]
        # The material file keeps 6 significant digits: relative 5e-6 at most.
        for k in ("mu_s_pp", "mu_r_pp", "mu_s_pg", "mu_r_pg"):
            self.assertAlmostEqual(wear["friction"][k] / best[k], 1.0, delta=5e-6, msg=k)
        self.assertEqual(wear["material_file"], os.path.join(self.d, "disc", "material.yaml"))
        self.assertEqual(best["mu_s_pp"], 0.37)   # the disc's prior, not soybean's 0.34
        pairs = {tuple(x["materials"]): x for x in chute["inputs"]["interactions"]}
        bulk = "soybean-calibrated"
        pp, steel, belt = pairs[(bulk, bulk)], pairs[(bulk, "steel")], pairs[(bulk, "belt")]
        for got, want in ((pp["sliding_friction"], best["mu_s_pp"]),
                          (pp["rolling_friction"], best["mu_r_pp"]),
                          (steel["sliding_friction"], best["mu_s_pg"]),
                          (steel["rolling_friction"], best["mu_r_pg"]),
                          (belt["sliding_friction"], best["mu_s_pg"]),
                          (steel["archard_coefficient"]["value"], w)):
            self.assertAlmostEqual(got / want, 1.0, delta=5e-6)

    def test_a_run_is_not_resumed_after_its_material_file_changed(self):
        material = ("materials:\n  - {preset: soybean}\n  - {preset: steel}\n"
                    "  - {preset: belt}\ninteractions:\n"
                    "  - {materials: [soybean, soybean], sliding_friction: 0.36, "
                    "rolling_friction: 0.01}\n"
                    "  - {materials: [soybean, steel], sliding_friction: 0.34, "
                    "rolling_friction: 0.015}\n"
                    "  - {materials: [soybean, belt], sliding_friction: 0.34, "
                    "rolling_friction: 0.015}\n")
        self.write("wear/material.yaml", material)
        chute, out = self.write("chute.yaml", TINY_CHUTE), os.path.join(self.d, "chute")
        r = run("run", chute, "--out", out, "--quiet", "--threads", "1", timeout=600)
        self.assertEqual(r.returncode, 0, r.stderr)
        # The case text is unchanged; only the file it names differs.
        self.write("wear/material.yaml", material.replace("sliding_friction: 0.36",
                                                          "sliding_friction: 0.37"))
        r = run("run", chute, "--out", out, "--quiet", "--threads", "1", "--resume")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("checkpoint.bin: written for a different version of", r.stderr)
        self.assertIn("or of a file it names (a material file)", r.stderr)

    def test_a_bad_material_file_is_refused_naming_the_case(self):
        self.write("wear/material.yaml", "materials: [{preset: soybean}]\n")
        out = os.path.join(self.d, "chute")
        r = run("run", self.write("chute.yaml", TINY_CHUTE), "--out", out)
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertIn("chute.yaml:2: material.file: the material file wear/material.yaml is "
                      "refused", r.stderr)
        self.assertIn("must list a bulk preset, steel and belt", r.stderr)
        self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()
