# SPDX-License-Identifier: MIT
"""Steady-window measurements of a stream on an inclined plate mesh, read from a chutewear
results folder (timeseries.csv, particles.pvd, mesh_NAME.pvd): the quantities the particle
upscaling check compares across scale factors (docs/validation.md, "Particle upscaling").

Plate frame, from the mesh itself: n the unit normal (upwards), t the steepest-descent
direction in the plate, ξ the distance down the slope from the plate's top edge, ζ the height of
a sphere centre above the plate. A window [t1, t2] must start and end at written frames; the
per-triangle fields are cumulative, so a window's rate is the difference of the two frames over
t2 - t1 (the run-mean pressure p(t) = |J(t)·n| / (A t), so the window's is
(p(t2) t2 - p(t1) t1) / (t2 - t1): the normal impulse per area and time, wear.md).
"""
import csv
import math
import os
import xml.etree.ElementTree as ET

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

SECONDS_PER_HOUR = 3600.0


def pvd_frames(path):
    root = ET.parse(path).getroot()
    return [(float(d.get("timestep")), os.path.join(os.path.dirname(path), d.get("file")))
            for d in root.iter("DataSet")]


def read_polydata(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    if reader.GetErrorCode() != 0:
        raise RuntimeError("VTK could not read " + path)
    return reader.GetOutput()


def frame_at(frames, t, path):
    """The (time, file) of the frame written at t: frames fall on the first step at or after
    their nominal time, so they lie up to a step (< 1 ms here) away from it."""
    time, file = min(frames, key=lambda f: abs(f[0] - t))
    if abs(time - t) > 1e-3:
        raise ValueError("%s: no frame at t = %g s (frames at %s)"
                         % (path, t, ", ".join("%g" % f[0] for f in frames)))
    return time, file


class Plate:
    """The plate frame of a mesh frame's triangles and each triangle's area and centroid ξ."""

    def __init__(self, poly):
        pts = vtk_to_numpy(poly.GetPoints().GetData()).astype(float)
        cells = vtk_to_numpy(poly.GetPolys().GetConnectivityArray()).reshape(-1, 3)
        a, b, c = pts[cells[:, 0]], pts[cells[:, 1]], pts[cells[:, 2]]
        cross = np.cross(b - a, c - a)
        n = cross.sum(axis=0)
        n /= np.linalg.norm(n)
        if n[2] < 0:
            n = -n
        g = np.array([0.0, 0.0, -1.0])
        t = g - g.dot(n) * n
        t /= np.linalg.norm(t)
        self.n, self.t = n, t
        self.origin = pts[np.argmin(pts @ t)]
        self.length = float((pts - self.origin).dot(t).max())
        self.area = 0.5 * np.linalg.norm(cross, axis=1)
        self.xi = ((a + b + c) / 3.0 - self.origin) @ t

    def xi_zeta(self, x):
        d = x - self.origin
        return d @ self.t, d @ self.n


def cell_array(poly, name):
    return vtk_to_numpy(poly.GetCellData().GetArray(name)).astype(float)


def triangle_rates(plate, first, last, t1, t2, select):
    """Per-area rates over the window of the triangles `select` (a boolean mask)."""
    dt = t2 - t1
    area = plate.area[select].sum()

    def delta(name):
        return (cell_array(last, name)[select] - cell_array(first, name)[select]).sum()

    impulse = (cell_array(last, "mean_pressure") * t2 - cell_array(first, "mean_pressure") * t1)
    impacts = delta("impacts")
    speed_sum = (cell_array(last, "impacts") * cell_array(last, "mean_impact_speed")
                 - cell_array(first, "impacts") * cell_array(first, "mean_impact_speed"))
    return {
        "pressure": (impulse[select] * plate.area[select]).sum() / (area * dt),
        "wear_rate": delta("wear_volume") / (area * dt),
        "normal_power": delta("normal_energy") / (area * dt),
        "tangential_power": delta("tangential_energy") / (area * dt),
        "impact_rate": impacts / (area * dt),
        "mean_impact_speed": speed_sum[select].sum() / impacts if impacts > 0 else 0.0,
    }


def lump_masses(poly, density):
    """Each point's mass [kg]: a bodies frame's `mass` (a clump's: its sub-spheres overlap, so
    their volumes do not add up to it), else the solid sphere's ρ 4/3 π r³."""
    data = poly.GetPointData()
    if data.HasArray("mass"):
        return vtk_to_numpy(data.GetArray("mass")).astype(float)
    r = vtk_to_numpy(data.GetArray("radius")).astype(float)
    return density * 4.0 / 3.0 * math.pi * r ** 3


def stream_in_section(plate, poly, density, section):
    """Mass flux [kg/s] through, mass-weighted downslope speed [m/s], depth 2⟨ζ⟩ [m] (of the
    centres — of mass, for clumps; a uniform layer of thickness h has ⟨ζ⟩ = h/2 at any lump
    size) and mass per plate area [kg/m²] of the lumps whose centres lie over the section
    ξ ∈ [a, b]."""
    x = vtk_to_numpy(poly.GetPoints().GetData()).astype(float)
    v = vtk_to_numpy(poly.GetPointData().GetArray("velocity")).astype(float)
    xi, zeta = plate.xi_zeta(x)
    a, b = section
    on = (xi >= a) & (xi < b) & (zeta > 0.0)
    m = lump_masses(poly, density)[on]
    mass = m.sum()
    if mass == 0.0:
        return {"mass_flow": 0.0, "speed": 0.0, "depth": 0.0, "holdup": 0.0}
    u = v[on] @ plate.t
    width = plate.area.sum() / plate.length
    return {"mass_flow": (m * u).sum() / (b - a),
            "speed": (m * u).sum() / mass,
            "depth": 2.0 * (m * zeta[on]).sum() / mass,
            "holdup": mass / ((b - a) * width)}


def removed_mass_rate(results, t1, t2):
    with open(os.path.join(results, "timeseries.csv")) as f:
        rows = [(float(r["time"]), float(r["removed_mass"]), float(r["contacts_particle_mesh"]))
                for r in csv.DictReader(f)]
    m1 = min(rows, key=lambda row: abs(row[0] - t1))[1]
    m2 = min(rows, key=lambda row: abs(row[0] - t2))[1]
    contacts = [c for t, m, c in rows if t1 <= t <= t2]
    return (m2 - m1) / (t2 - t1), sum(contacts) / len(contacts)


def measure(results, window, *, mesh="chute", density, impact_zone, section):
    """The upscaling check's quantities over the window (t1, t2): plate means, impact-zone
    means (triangles whose centroid ξ lies in `impact_zone`), the stream in `section` (frame
    average), the mass removed per second, the mean number of sphere-mesh contacts and the
    largest one-step peak pressure of the run. The stream is read from bodies.pvd (the clumps'
    centres of mass, velocities and masses) when the run has clumps, else from particles.pvd."""
    mesh_pvd = os.path.join(results, "mesh_%s.pvd" % mesh)
    mesh_frames = pvd_frames(mesh_pvd)
    t1, first = frame_at(mesh_frames, window[0], mesh_pvd)
    t2, last = frame_at(mesh_frames, window[1], mesh_pvd)
    first, last = read_polydata(first), read_polydata(last)
    plate = Plate(last)
    zone = (plate.xi >= impact_zone[0]) & (plate.xi <= impact_zone[1])
    if not zone.any():
        raise ValueError("impact zone %s holds no triangle centroid" % (impact_zone,))
    out = {"plate_" + k: v for k, v in
           triangle_rates(plate, first, last, t1, t2, np.ones_like(zone)).items()}
    out.update({"zone_" + k: v for k, v in
                triangle_rates(plate, first, last, t1, t2, zone).items()})
    out["peak_pressure"] = float(cell_array(last, "peak_pressure").max())

    lumps = os.path.join(results, "bodies.pvd")
    if not os.path.exists(lumps):
        lumps = os.path.join(results, "particles.pvd")
    particle_frames = [(t, p) for t, p in pvd_frames(lumps) if t1 - 1e-9 <= t <= t2 + 1e-9]
    stream = [stream_in_section(plate, read_polydata(p), density, section)
              for _, p in particle_frames]
    for key in stream[0]:
        out["section_" + key] = float(np.mean([s[key] for s in stream]))
    out["removed_mass_rate"], out["mesh_contacts"] = removed_mass_rate(results, t1, t2)
    return out


def batch_means(results, window, batches, **kw):
    """`measure` over `batches` equal parts of the window (each must end at a frame)."""
    t1, t2 = window
    edges = np.linspace(t1, t2, batches + 1)
    return [measure(results, (a, b), **kw) for a, b in zip(edges[:-1], edges[1:])]
