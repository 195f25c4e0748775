# SPDX-License-Identifier: MIT
"""Particle upscaling (coarse graining), the short version of tools/upscaling/upscaling_check.py
(docs/validation.md, "Particle upscaling"): the chute slice of cases/upscaling-slice/case.yaml
with spheres of r = 3 mm (s = 1) and 6 mm (s = 2), 0.9 s of flow, window 0.45-0.9 s, one seed.
What carries over between the two (mean pressures, the stream's speed, mass flow and mass per
area), what scales by a known law (impacts ∝ s^-3, contacts ∝ s^-2, the one-step peak pressure
grows) and the documented rise of the wear and energy rates with s. Then the coal-clump slice
(cases/upscaling-slice/clumps.yaml) at s = 2 and 4: loads, stream and — the lumps slide —
wear carry over; the normal energy rate does not."""
import os
import sys
import tempfile
import unittest

from cli_support import ROOT, run

sys.path.insert(0, os.path.join(ROOT, "tools", "upscaling"))
from scaled_case import TemplateError, scaled_case_text  # noqa: E402
from upscaling_check import CLUMP_TEMPLATE, TEMPLATE, measure_kw  # noqa: E402
from slice_metrics import measure  # noqa: E402

END, WINDOW = 0.9, (0.45, 0.9)

# Tolerances on s = 2 against s = 1, from this window measured on the runs of seeds 1-3 of
# tools/upscaling/upscaling_check.py (the first 0.9 s of those runs are this test's runs): the
# largest |ratio - 1| over the seeds, doubled (a chaotic flow; another CPU or summation order
# is another realisation), and at least 3 % (the s = 2 run has only ~900 lumps in the slice).
# Largest measured: pressures 1.1 %, 0.7 %; speed 1.3 %; section flow 1.5 %; mass per area
# 2.8 %; removed mass rate 1.7 %.
INVARIANT = {  # key: tolerance on |ratio - 1|
    "plate_pressure": 0.03,
    "zone_pressure": 0.03,
    "section_speed": 0.03,
    "section_mass_flow": 0.03,
    "section_holdup": 0.06,
    "removed_mass_rate": 0.04,
}


def run_family(tmp, template_path, scales, end, window, clumps=False):
    """Runs the template at each scale (seed 1, 1 thread) in tmp; the measurements by scale."""
    with open(template_path) as f:
        template = f.read()
    m = {}
    for s in scales:
        case = os.path.join(tmp, "s%d.yaml" % s)
        with open(case, "w") as f:
            f.write(scaled_case_text(template, s, end_time=end))
        out = os.path.join(tmp, "s%d" % s)
        r = run("run", case, "--out", out, "--quiet", "--threads", "1", timeout=600)
        if r.returncode != 0:
            raise AssertionError(r.stderr)
        m[s] = measure(out, window, **measure_kw(clumps))
    return m


class FamilyPair:
    """A fine and a coarse member of a family (SCALES), run once per class; the invariants
    (INVARIANT: key → tolerance on |coarse / fine − 1|) carry over."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.m = run_family(cls.tmp.name, cls.TEMPLATE_PATH, cls.SCALES, cls.END, cls.WINDOW,
                           cls.CLUMPS)

    def ratio(self, key):
        fine, coarse = self.SCALES
        return self.m[coarse][key] / self.m[fine][key]

    def test_mean_loads_and_stream_carry_over(self):
        for key, tol in self.INVARIANT.items():
            with self.subTest(key=key):
                self.assertAlmostEqual(self.ratio(key), 1.0, delta=tol)


class Upscaling(FamilyPair, unittest.TestCase):
    TEMPLATE_PATH, SCALES, END, WINDOW, CLUMPS, INVARIANT = (TEMPLATE, (1, 2), END, WINDOW,
                                                            False, INVARIANT)

    def test_counts_follow_the_particle_number(self):
        # Impacts per area and time ∝ s^-3 (lumps per second); contacts ∝ s^-2 (lumps per
        # area of the bed's base). Measured over seeds 1-3: 0.114-0.121 and 0.275-0.292 at
        # s = 2 (1/8, 1/4 expected); 30 % covers that with room for other realisations.
        self.assertAlmostEqual(self.ratio("plate_impact_rate") / 2.0 ** -3, 1.0, delta=0.3)
        self.assertAlmostEqual(self.ratio("mesh_contacts") / 2.0 ** -2, 1.0, delta=0.3)

    def test_peak_pressure_is_not_invariant(self):
        # The force of one contact ∝ s² on a triangle of fixed area; summed over the few
        # contacts of one step the peak grows between s and s² (measured × 1.96-3.73 over
        # seeds 1-3 at s = 2: the maximum of one run is itself a noisy figure).
        self.assertGreater(self.ratio("peak_pressure"), 1.5)
        self.assertLess(self.ratio("peak_pressure"), 6.0)

    def test_wear_and_energy_rates_rise_with_s_as_documented(self):
        # Not invariant (docs/validation.md): the spheres roll, so the slip at the plate comes
        # from the particle-scale agitation (∝ γ̇ d ∝ s). Measured at s = 2 over seeds 1-3
        # (this window): wear rate × 1.19-1.29, tangential × 1.16-1.27, normal × 1.72-1.78.
        # A change that moves them out of these bands changes the table in the docs.
        for key, low, high in (("plate_wear_rate", 1.1, 1.45),
                               ("plate_tangential_power", 1.1, 1.4),
                               ("plate_normal_power", 1.4, 2.0)):
            with self.subTest(key=key):
                self.assertGreater(self.ratio(key), low)
                self.assertLess(self.ratio(key), high)


# The coal-clump family (cases/upscaling-slice/clumps.yaml): s = 2 against s = 4, the cheapest
# factor-2 pair (s = 1 costs ~15 CPU-minutes; docs/validation.md), 0.6 s, window 0.45-0.6 s,
# seed 1. Tolerances: twice the largest |ratio - 1| over seeds 1-3 of
# `upscaling_check.py --clumps --scales 2 4 --seeds 1 2 3 --end 0.6 --window 0.45 0.6` in this
# window (these are its seed-1 runs), rounded up; re-measured 2026-12-17 with the no-tension
# normal damping (issue 20), under which the s = 4 stream runs 3.5-5 % faster and 3-9 % thinner
# than the s = 2 one on every seed: a small systematic change, not noise. Largest measured:
# pressures 0.9 %, 2.2 %; speed 5.1 %; section flow 5.6 %; mass per area 9.3 %; removed mass
# rate 5.0 % (the EDEM damping's: 1.8, 1.5, 2.5, 3.9, 3.9, 3.6 %).
CLUMP_END, CLUMP_WINDOW = 0.6, (0.45, 0.6)
CLUMP_INVARIANT = {
    "plate_pressure": 0.04,
    "zone_pressure": 0.05,
    "section_speed": 0.11,
    "section_mass_flow": 0.12,
    "section_holdup": 0.19,
    "removed_mass_rate": 0.11,
}


class UpscalingClumps(FamilyPair, unittest.TestCase):
    TEMPLATE_PATH, SCALES, END, WINDOW, CLUMPS, INVARIANT = (CLUMP_TEMPLATE, (2, 4), CLUMP_END,
                                                            CLUMP_WINDOW, True, CLUMP_INVARIANT)

    def test_sliding_lumps_keep_the_wear_rate(self):
        # Clumps slide (the effective slip E_t/(μ p) is ~70 % of the stream speed, against
        # ~20 % for the rolling spheres), so the wear and tangential energy rates carry over
        # within the 10 % aim for a factor 2; measured × 0.950-0.973 (plate wear),
        # × 0.909-0.946 (impact-zone wear), × 0.946-0.968 (plate tangential) over seeds 1-3.
        for key in ("plate_wear_rate", "zone_wear_rate", "plate_tangential_power"):
            with self.subTest(key=key):
                self.assertAlmostEqual(self.ratio(key), 1.0, delta=0.10)

    def test_normal_energy_rate_rises_with_s_as_documented(self):
        # Not invariant (docs/validation.md): Σ|Fn vn| grows with the lumps' agitation, ∝ s;
        # measured × 1.98-2.35 over seeds 1-3 (plate and impact zone).
        for key in ("plate_normal_power", "zone_normal_power"):
            with self.subTest(key=key):
                self.assertGreater(self.ratio(key), 1.5)
                self.assertLess(self.ratio(key), 3.0)


class ScaledCaseInput(unittest.TestCase):
    def test_radius_only_is_scaled(self):
        with open(TEMPLATE) as f:
            template = f.read()
        text = scaled_case_text(template, 3, end_time=0.2, seed=7)
        changed = [(a, b) for a, b in zip(template.splitlines(), text.splitlines()) if a != b]
        self.assertEqual(len(changed), 3, changed)  # radius, end_time, seed
        self.assertIn("radius: 0.009", text)

    def test_clump_scale_only_is_scaled(self):
        with open(CLUMP_TEMPLATE) as f:
            template = f.read()
        text = scaled_case_text(template, 4, end_time=0.2, seed=7)
        changed = [(a, b) for a, b in zip(template.splitlines(), text.splitlines()) if a != b]
        self.assertEqual(len(changed), 3, changed)  # the clump's scale, end_time, seed
        self.assertIn("{name: lump, preset: coal, scale: 4}", text)

    def test_bad_templates_are_refused(self):
        with open(TEMPLATE) as f:
            template = f.read()
        with self.assertRaisesRegex(TemplateError, "must be >= 1"):
            scaled_case_text(template, 0.5)
        fixed = template.replace("time_step: {rayleigh_fraction: 0.15}",
                                 "time_step: {value: 5.0e-5}")
        with self.assertRaisesRegex(TemplateError, "rayleigh_fraction"):
            scaled_case_text(fixed, 2)
        with open(CLUMP_TEMPLATE) as f:
            implicit = f.read().replace("preset: coal, scale: 1}", "preset: coal}")
        with self.assertRaisesRegex(TemplateError, "explicit `scale`"):
            scaled_case_text(implicit, 2)


if __name__ == "__main__":
    unittest.main()
