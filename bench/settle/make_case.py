#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Write the chutewear case of the shared "settle" benchmark next to its generated positions.

The particles come from the shared generator (../shared/bench/settle/gen_settle.py), so
chutewear and LIGGGHTS start from the same positions. Usage:
    make_case.py SIZE WORKDIR [--steps N]      (SIZE: 10k, 50k or 200k)
Writes WORKDIR/settle_<N>.{data,csv,box.in} and WORKDIR/settle_<N>.yaml.
"""
import argparse
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SHARED = os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared", "bench", "settle"))
SIZES = {"10k": 10000, "50k": 50000, "200k": 200000}
DT = 5e-5

CASE = """# settle benchmark (../shared/bench/settle), {n} spheres, {steps} steps of {dt} s
name: settle_{n}
materials:
  - {{name: bead, density: 1500, shear_modulus: 1.0e6, poisson_ratio: 0.3}}
interactions:
  - {{materials: [bead, bead], restitution: 0.2, sliding_friction: 0.42, rolling_friction: 0.012}}
contact: {{rolling_model: constant_torque}}
gravity: [0, 0, -9.81]
time_step: {{value: {dt}, skin: 0.001}}
end_time: {end}
fills:
  - {{kind: csv, material: bead, file: settle_{n}.csv}}
walls:
  - {{kind: box, name: box, material: bead, min: [0, 0, 0], max: [{lx}, {ly}, {lz}], open: [z_max]}}
outputs: {{every: {end}, vtk: false}}
"""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("size", choices=sorted(SIZES))
    ap.add_argument("workdir")
    ap.add_argument("--steps", type=int, default=20000)
    a = ap.parse_args()
    os.makedirs(a.workdir, exist_ok=True)
    subprocess.run([sys.executable, os.path.join(SHARED, "gen_settle.py"), a.size,
                    "--outdir", a.workdir], check=True, stdout=subprocess.DEVNULL)
    n = SIZES[a.size]
    box = open(os.path.join(a.workdir, "settle_%d.box.in" % n)).read()
    lx, ly, lz = (float(re.search(r"variable L%s equal (\S+)" % k, box).group(1)) for k in "xyz")
    with open(os.path.join(a.workdir, "settle_%d.yaml" % n), "w") as f:
        f.write(CASE.format(n=n, steps=a.steps, dt=DT, end=a.steps * DT, lx=lx, ly=ly, lz=lz))
    print(os.path.join(a.workdir, "settle_%d.yaml" % n))


if __name__ == "__main__":
    main()
