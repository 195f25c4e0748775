# SPDX-License-Identifier: MIT
"""End to end: the bundled curved chutes (cases/spoon-chute, cases/hood-chute) given as STL,
shortened, two-way coupled through the extruded-wedge FEM, with the report; and the errors of a
support that picks nothing (docs/coupling.md, "A chute of any shape")."""
import json
import os
import re
import shutil
import tempfile
import unittest

from cli_support import ROOT, run


def shortened(text):
    """The bundled case cut to 0.85 s (the stream lands at about 0.75 s) at a sixth of the feed,
    the wear rate fitted from 0.75 s and no steady stop."""
    text = re.sub(r"^end_time: .*$", "end_time: 0.85", text, flags=re.M)
    text = re.sub(r"steady_from: [0-9.]+", "steady_from: 0.75", text)
    text = re.sub(r"^  steady_error: .*\n", "", text, flags=re.M)
    return re.sub(r"mass_rate: [0-9.]+", "mass_rate: 4.0", text)


def copy_case(name, tmp, edit=shortened):
    src = os.path.join(ROOT, "cases", name)
    dst = os.path.join(tmp, name)
    shutil.copytree(src, dst)
    path = os.path.join(dst, "case.yaml")
    with open(path) as f:
        text = edit(f.read())
    with open(path, "w") as f:
        f.write(text)
    return path


class CurvedChutes(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.runs = {}
        for name in ("spoon-chute", "hood-chute"):
            case = copy_case(name, cls.tmp.name)
            out = os.path.join(cls.tmp.name, "out-" + name)
            result = run("run", case, "--out", out, "--quiet", "--threads", "1", timeout=900)
            cls.runs[name] = (result, out)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def check_run(self, name):
        result, out = self.runs[name]
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(out, "summary.json")) as f:
            summary = json.load(f)
        coupling = summary["coupling"]
        self.assertEqual(coupling["mode"], "two_way")
        self.assertGreater(coupling["intervals"], 0)
        # The wedges share the DEM vertices: one count, the wedges (480 or 720 triangles x k^2
        # = 4 x 2 layers).
        self.assertTrue(coupling["dem_vertices_on_fem_nodes"])
        self.assertEqual(len(coupling["fem_elements"]), 1)
        self.assertGreater(coupling["fem_elements"][0], 1000)
        chute = summary["chute"]
        # The stream reached the chute: it deflects and wears.
        self.assertGreater(chute["max_displacement"]["value"], 0.0)
        self.assertGreater(chute["wear_volume"]["value"], 0.0)
        # The report with the maps drawn on the unfolded chute.
        report = os.path.join(out, "report", "index.html")
        self.assertTrue(os.path.isfile(report))
        with open(report) as f:
            html = f.read()
        self.assertIn("unfolded", html)
        figures = [f for f in os.listdir(os.path.join(out, "report")) if f.endswith(".png")]
        self.assertGreaterEqual(len(figures), 4, figures)
        return summary

    def test_spoon_runs_coupled_with_its_report(self):
        self.check_run("spoon-chute")

    def test_hood_with_side_walls_runs_coupled_with_its_report(self):
        self.check_run("hood-chute")


class CurvedChuteErrors(unittest.TestCase):
    def test_a_support_that_picks_nothing_is_refused_and_nothing_is_written(self):
        with tempfile.TemporaryDirectory() as tmp:
            def far_plane(text):
                return re.sub(r"point: \[0\.985313, 0, -0\.668258\]", "point: [5, 0, -0.668258]",
                              shortened(text))
            case = copy_case("hood-chute", tmp, far_plane)
            out = os.path.join(tmp, "out")
            result = run("run", case, "--out", out, "--quiet", "--threads", "1")
            self.assertEqual(result.returncode, 2, result.stderr)
            self.assertIn("case.yaml: chute.supports[0]: picks no boundary edge of the surface",
                          result.stderr)
            self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()
