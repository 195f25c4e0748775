#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Multi-sphere settling benchmark: chutewear against LIGGGHTS 3.8 `fix multisphere`.

For each bulk preset (coal, soybean, corn), N clumps of the preset's shape are inserted at
random into a box (all at once, no overlaps) and settle under gravity for STEPS steps of DT.
Both codes get the same sub-spheres (chutewear writes them, in the clumps' principal frame, to
clumps.json; this script turns them into LIGGGHTS' particletemplate/multisphere), materials and
interactions (the presets: G = 1 MPa, Table 2/3 values), and the same box of planes. Prints the
median loop time, clump-steps and sub-sphere-steps per second and the ratio, per core count
(chutewear: OpenMP threads; LIGGGHTS: MPI ranks).
    compare_liggghts.py [--clumps 3000] [--steps 10000] [--repeat 2] [--materials coal ...]
Needs: liggghts, mpirun (Debian liggghts, openmpi-bin).
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
DT = 2e-5
BOX = (0.1, 0.1, 0.3)         # m
FILL = (0.005, 0.095, 0.05, 0.25)  # insertion region: x = y ∈ [a, b], z ∈ [c, d]
# Table 2 (Poisson, density, restitution) and Table 3 (pp and pg friction) of Ye et al. 2021.
PRESETS = {"coal": (0.3, 1500, 0.2, 0.42, 0.012, 0.47, 0.018),
           "soybean": (0.25, 2000, 0.1, 0.34, 0.009, 0.34, 0.015),
           "corn": (0.438, 780, 0.1, 0.31, 0.008, 0.32, 0.016)}

CASE = """# multi-sphere settling benchmark: {n} {mat} clumps, {steps} steps of {dt} s
name: clumps_{mat}
materials:
  - {{preset: {mat}}}
  - {{preset: steel}}
clumps:
  - {{name: shape, preset: {mat}}}
time_step: {{value: {dt}, skin: 0.001}}
end_time: {end}
factories:
  - {{name: fill, region: {{box: {{min: [{a}, {a}, {c}], max: [{b}, {b}, {d}]}}}}, material: {mat},
     clump: shape, count: {n}, insert_every: {end}, seed: 5}}
walls:
  - {{kind: box, name: box, material: steel, min: [0, 0, 0], max: [{lx}, {ly}, {lz}], open: [z_max]}}
outputs: {{every: {end}, vtk: false}}
"""

LIGGGHTS = """# multi-sphere settling benchmark (written by bench/clumps/compare_liggghts.py)
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region domain block 0 {lx} 0 {ly} 0 {lz} units box
create_box 2 domain
neighbor 0.001 bin
neigh_modify delay 0
soft_particles yes
fix m1 all property/global youngsModulus peratomtype {e1} {e2}
fix m2 all property/global poissonsRatio peratomtype {nu} 0.3
fix m3 all property/global coefficientRestitution peratomtypepair 2 {rest} {rest} {rest} {rest}
fix m4 all property/global coefficientFriction peratomtypepair 2 {mupp} {mupg} {mupg} {mupg}
fix m5 all property/global coefficientRollingFriction peratomtypepair 2 {mrpp} {mrpg} {mrpg} {mrpg}
pair_style gran model hertz tangential history rolling_friction cdt
pair_coeff * *
timestep {dt}
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix xw0 all wall/gran model hertz tangential history rolling_friction cdt primitive type 2 xplane 0.0
fix xw1 all wall/gran model hertz tangential history rolling_friction cdt primitive type 2 xplane {lx}
fix yw0 all wall/gran model hertz tangential history rolling_friction cdt primitive type 2 yplane 0.0
fix yw1 all wall/gran model hertz tangential history rolling_friction cdt primitive type 2 yplane {ly}
fix zw0 all wall/gran model hertz tangential history rolling_friction cdt primitive type 2 zplane 0.0
fix pts1 all particletemplate/multisphere 15485863 atom_type 1 density constant {rho} nspheres {ns} ntry 1000000 spheres {spheres} type 1
fix pdd1 all particledistribution/discrete 32452843 1 pts1 1.0
region insreg block {a} {b} {a} {b} {c} {d} units box
fix ins all insert/pack seed 32452867 distributiontemplate pdd1 insert_every once overlapcheck yes all_in yes particles_in_region {n} region insreg ntry_mc 100000
fix ms all multisphere
thermo 1000
thermo_modify lost ignore norm no
run 1
run {steps}
"""


def run_chutewear(binary, work, mat, threads):
    out = os.path.join(work, "out_%s_%d" % (mat, threads))
    subprocess.run([binary, "run", "clumps_%s.yaml" % mat, "--out", out, "--threads",
                    str(threads), "--quiet"], cwd=work, check=True, stderr=subprocess.DEVNULL)
    s = json.load(open(os.path.join(out, "summary.json")))
    return s["wall_time"]["value"], json.load(open(os.path.join(out, "clumps.json")))[0]


def write_liggghts(work, mat, tmpl, n, steps):
    nu, rho, rest, mupp, mrpp, mupg, mrpg = PRESETS[mat]
    spheres = " ".join("%.9g %.9g %.9g %.9g" % tuple(s) for s in tmpl["spheres_principal_frame_m"])
    a, b, c, d = FILL
    text = LIGGGHTS.format(lx=BOX[0], ly=BOX[1], lz=BOX[2], e1=2e6 * (1 + nu),
                           e2=2e6 * (1 + 0.3), nu=nu, rest=rest, mupp=mupp, mupg=mupg, mrpp=mrpp,
                           mrpg=mrpg, dt=DT, rho=rho, ns=len(tmpl["spheres_principal_frame_m"]),
                           spheres=spheres, a=a, b=b, c=c, d=d, n=n, steps=steps)
    with open(os.path.join(work, "in.clumps_%s" % mat), "w") as f:
        f.write(text)


def run_liggghts(work, mat, ranks):
    log = "log.%s.%d" % (mat, ranks)
    cmd = ["liggghts", "-in", "in.clumps_%s" % mat, "-log", log, "-screen", "screen.%d" % ranks]
    if ranks > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + cmd
    subprocess.run(cmd, cwd=work, check=True, stdout=subprocess.DEVNULL)
    text = open(os.path.join(work, log)).read()
    loops = re.findall(r"Loop time of (\S+) on \d+ procs for (\d+) steps with (\d+) atoms", text)
    loop, _, atoms = loops[-1]
    return float(loop), int(atoms)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--clumps", type=int, default=3000)
    ap.add_argument("--steps", type=int, default=10000)
    ap.add_argument("--repeat", type=int, default=2)
    ap.add_argument("--materials", nargs="+", default=list(PRESETS), choices=list(PRESETS))
    ap.add_argument("--chutewear", default=os.path.join(ROOT, "build", "chutewear"))
    a = ap.parse_args()
    work = tempfile.mkdtemp(prefix="clumps_")
    binary = os.path.abspath(a.chutewear)
    end = a.steps * DT
    rows = []
    for mat in a.materials:
        with open(os.path.join(work, "clumps_%s.yaml" % mat), "w") as f:
            f.write(CASE.format(n=a.clumps, mat=mat, steps=a.steps, dt=DT, end=end, a=FILL[0],
                                b=FILL[1], c=FILL[2], d=FILL[3], lx=BOX[0], ly=BOX[1], lz=BOX[2]))
        for cores in (1, 2):
            cw, lg = [], []
            for _ in range(a.repeat):
                t, tmpl = run_chutewear(binary, work, mat, cores)
                cw.append(t)
                write_liggghts(work, mat, tmpl, a.clumps, a.steps)
                t_lg, atoms = run_liggghts(work, mat, cores)
                lg.append(t_lg)
                print("  %s cores=%d chutewear %.2f s  liggghts %.2f s (%d sub-spheres)" %
                      (mat, cores, cw[-1], lg[-1], atoms), file=sys.stderr)
            ns = len(tmpl["spheres_principal_frame_m"])
            rows.append((mat, ns, cores, statistics.median(cw), statistics.median(lg)))
    print("| material | spheres/clump | cores | chutewear [s] | LIGGGHTS [s] | ratio | "
          "chutewear [M clump-steps/s] | LIGGGHTS [M clump-steps/s] | "
          "chutewear [M sub-sphere-steps/s] |")
    print("|---|---|---|---|---|---|---|---|---|")
    for mat, ns, cores, cw, lg in rows:
        cs, ls = a.clumps * a.steps / cw, a.clumps * a.steps / lg
        print("| %s | %d | %d | %.2f | %.2f | %.2f | %.3f | %.3f | %.2f |" %
              (mat, ns, cores, cw, lg, lg / cw, cs / 1e6, ls / 1e6, cs * ns / 1e6))

if __name__ == "__main__":
    main()
