# SPDX-License-Identifier: MIT
"""The transfer_chute scenario's expanded case is a YAML tree emitted by yaml-cpp (issue 20,
item 8): a user's string that holds YAML syntax (a comma and a key, a newline and a key) is
refused at the user's own file and key, and the file's path, which goes into the expanded
case's header comment, cannot end that comment."""
import os
import tempfile
import unittest

from cli_support import ROOT, run

DEFAULT_CASE = os.path.join(ROOT, "cases", "transfer-chute", "case.yaml")
INJECTIONS = ("x, interval: -1", "a\nb: 1", "two_way}\nend_time: 0.1", "'#")
CUSTOM = ("material: {name: %s, density: 3000, shear_modulus: 1.0e6, poisson_ratio: 0.3, "
          "restitution: 0.3, sliding_friction: 0.5, rolling_friction: 0.02, "
          "wall_sliding_friction: 0.4, wall_rolling_friction: 0.02, "
          "archard_coefficient: 1.0e-15}\nparticle: {radius: 0.01}\n")


def quoted(text):
    """A YAML double-quoted scalar holding `text`."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


class ScenarioStrings(unittest.TestCase):
    def check(self, path):
        return run("check", path)

    def test_strings_with_yaml_syntax_are_refused_at_the_users_key(self):
        places = {
            "name": "scenario: transfer_chute\nname: %s\n",
            "coupling.mode": "scenario: transfer_chute\ncoupling: {mode: %s}\n",
            "chute.supports": "scenario: transfer_chute\nchute: {supports: %s}\n",
            "material": "scenario: transfer_chute\nmaterial: %s\n",
            "particle.clump": "scenario: transfer_chute\nparticle: {clump: %s}\n",
            "material.name": "scenario: transfer_chute\n" + CUSTOM,
        }
        with tempfile.TemporaryDirectory() as d:
            case = os.path.join(d, "case.yaml")
            for key, template in places.items():
                for text in INJECTIONS:
                    with self.subTest(key=key, text=text):
                        with open(case, "w") as f:
                            f.write(template % quoted(text))
                        r = self.check(case)
                        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
                        self.assertIn(case + ":", r.stderr)
                        self.assertIn(key + ":", r.stderr)
                        self.assertNotIn("expanded scenario", r.stderr)

    def test_a_path_with_yaml_syntax_stays_inside_the_comment(self):
        """The path is quoted in the expanded case's first comment line; a newline in it once
        started a line of YAML there (`name: evil, materials: [` made the case unreadable)."""
        with open(DEFAULT_CASE) as f:
            text = f.read()
        with tempfile.TemporaryDirectory() as d:
            folder = os.path.join(d, "x\nname: evil, materials: [")
            os.mkdir(folder)
            case = os.path.join(folder, "case.yaml")
            with open(case, "w") as f:
                f.write(text)
            r = self.check(case)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("valid", r.stdout)


if __name__ == "__main__":
    unittest.main()
