# SPDX-License-Identifier: MIT
"""End-to-end tests of mesh walls: STL and primitive walls in a case, the mesh .vtp series with
its per-triangle fields read back by VTK, the STL export, the totals in timeseries.csv and
summary.json, resume identity, and bad mesh input."""
import csv
import json
import os
import shutil
import tempfile
import unittest

from vtk.util.numpy_support import vtk_to_numpy

from cli_support import HERE, check_resume, pvd_files, read_vtp, run

MESH = os.path.join(HERE, "cases", "mesh.yaml")
CELL_FIELDS = ("wear_depth", "wear_volume", "normal_energy", "normal_energy_per_area",
               "tangential_energy", "tangential_energy_per_area", "mean_pressure", "mean_shear",
               "window_pressure", "window_shear", "window_force", "peak_pressure", "impacts",
               "mean_impact_speed", "area")


class MeshOutputs(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.out = os.path.join(cls.tmp.name, "out")
        cls.result = run("run", MESH, "--out", cls.out, "--quiet")

    def test_mesh_series_opens_in_vtk_with_every_field(self):
        self.assertEqual(self.result.returncode, 0, self.result.stderr)
        frames = pvd_files(os.path.join(self.out, "mesh_plate.pvd"))
        self.assertEqual(len(frames), 11)  # t = 0, 0.02, ..., 0.2
        last = read_vtp(frames[-1][1])
        self.assertEqual(last.GetNumberOfPolys(), 128)
        self.assertEqual(last.GetNumberOfPoints(), 81)
        cd = last.GetCellData()
        for name in CELL_FIELDS:
            self.assertIsNotNone(cd.GetArray(name), name)
        depth = vtk_to_numpy(cd.GetArray("wear_depth"))
        volume = vtk_to_numpy(cd.GetArray("wear_volume"))
        area = vtk_to_numpy(cd.GetArray("area"))
        self.assertGreater(depth.max(), 0.0)
        self.assertAlmostEqual(float((depth * area).sum() / volume.sum()), 1.0, places=12)
        self.assertAlmostEqual(float(area.sum()), 0.06 * 0.06, places=12)
        # The STL in mm is scaled to metres and tilted by 10° about y.
        pts = vtk_to_numpy(last.GetPoints().GetData())
        self.assertAlmostEqual(float(pts[:, 0].max()), 0.06 * 0.98480775, places=6)

    def test_stl_export_and_totals(self):
        for name in ("mesh_plate.stl", "mesh_belt.stl"):
            self.assertTrue(os.path.isfile(os.path.join(self.out, name)), name)
        with open(os.path.join(self.out, "summary.json")) as f:
            s = json.load(f)
        plate = next(m for m in s["meshes"] if m["name"] == "plate")
        self.assertEqual(plate["triangles"], 128)
        self.assertGreater(plate["impacts"], 0)
        self.assertEqual(plate["wear_volume"]["unit"], "m^3")
        with open(os.path.join(self.out, "timeseries.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertAlmostEqual(float(rows[-1]["plate.wear_volume"]) /
                               plate["wear_volume"]["value"], 1.0, places=6)
        self.assertGreater(int(rows[-1]["contacts_particle_mesh"]), 0)

    def test_resumed_run_equals_uninterrupted_run(self):
        check_resume(self, MESH, "mesh_plate_00012.vtp",
                     ("timeseries.csv", "mesh_plate.pvd", "mesh_plate_00050.vtp",
                      "mesh_belt_00050.vtp", "particles_00050.vtp"),
                     edit=lambda text: text.replace("end_time: 0.2", "end_time: 1.0"),
                     extra_files=("plate_mm.stl",))


class BadMeshInput(unittest.TestCase):
    """Exit code 2, a message naming the file, the key and the value, nothing written."""

    def check_bad(self, replace_from, replace_to, expected, stl=None):
        with open(MESH) as f:
            text = f.read()
        self.assertIn(replace_from, text)
        with tempfile.TemporaryDirectory() as d:
            shutil.copy(os.path.join(HERE, "cases", "plate_mm.stl"), d)
            if stl is not None:
                with open(os.path.join(d, "plate_mm.stl"), "wb") as f:
                    f.write(stl)
            path = os.path.join(d, "bad.yaml")
            with open(path, "w") as f:
                f.write(text.replace(replace_from, replace_to, 1))
            out = os.path.join(d, "out")
            for args in (("run", path, "--out", out, "--quiet"), ("check", path)):
                r = run(*args)
                self.assertEqual(r.returncode, 2, r.stderr)
                self.assertIn(expected.replace("FILE", path).replace("DIR", d), r.stderr)
                self.assertFalse(os.path.exists(out), "bad input must not create the output")

    def test_missing_stl(self):
        self.check_bad("file: plate_mm.stl", "file: nothere.stl", "DIR/nothere.stl")

    def test_empty_stl(self):
        self.check_bad("scale: 0.001", "scale: 0.001", "plate_mm.stl: ", stl=b"")

    def test_truncated_binary_stl(self):
        data = b"\0" * 80 + (12).to_bytes(4, "little") + b"\0" * 100
        self.check_bad("scale: 0.001", "scale: 0.001", "plate_mm.stl", stl=data)

    def test_negative_triangle_size(self):
        self.check_bad("triangle_size: 0.02", "triangle_size: -0.02",
                       "FILE:27: walls[1].triangle_size: must be > 0, got '-0.02'")

    def test_unknown_mesh_key(self):
        self.check_bad("triangle_size: 0.02", "triangle_size: 0.02\n    triangle_sise: 1",
                       "FILE:28: walls[1].triangle_sise: unknown key 'triangle_sise'")

    def test_bad_scale(self):
        self.check_bad("scale: 0.001", "scale: 0", "FILE:20: walls[0].scale: must be > 0, got '0'")

    def test_duplicate_name(self):
        self.check_bad("name: belt", "name: plate", "walls[1].name: two walls have this name, got")

    def test_unknown_kind(self):
        self.check_bad("kind: plate\n", "kind: slab\n", "walls[1].kind: must be one of plane")


if __name__ == "__main__":
    unittest.main()
