# chutewear case: "upscaling-slice-clumps" — the reference (scale factor s = 1) of the particle-
# upscaling check with the paper's coal lumps (docs/validation.md, "Particle upscaling";
# tools/upscaling/upscaling_check.py --clumps writes the s = 2, 3, 4 copies from this file).
#
# 1. What it is: the sphere check's slice (case.yaml: the 30° steel plate, 0.6 m down the slope,
#    6 cm triangles, frictionless side planes, the coal preset, the stream leaving its box at
#    (1, 0, -2) m/s) fed with the coal preset's 9-sphere clumps (d_v 4.15 mm, 56 mg) at the same
#    33 kg/s per metre of width — but half as wide (0.06 m, 2 kg/s): at s = 1 the slice holds
#    ~13 700 lumps of 9 sub-spheres with a 1.65e-5 s step (the smallest sub-sphere, 0.84 mm),
#    about 35 CPU-minutes per simulated second even so. The feed box is longer (0.2 m) and taller
#    (0.12 m = 2 m/s × 0.06 s): the factory places a clump by its bounding sphere, 3.26× the
#    lump's volume, and could not fill the sphere case's box (11 % solids) at s ≥ 2; this one
#    (5.6 % solids) fills at s = 1-4 (0.15 m long fell short at s = 3 in this width). The stream
#    lands on ξ ≈ 0.05-0.38 m down the slope and slides off the lower edge.
# 2. Run it:   build/chutewear run cases/upscaling-slice/clumps.yaml
#    (about 15 CPU-minutes for 0.6 s; results in results/upscaling-slice-clumps/)
# 3. ParaView: particles.pvd (Point Gaussian, scale by radius: the sub-spheres), bodies.pvd (one
#    point per lump), mesh_chute.pvd (colour by wear_depth or normal_energy_per_area).
# The upscaled copies change only the clump's `scale` (every sub-sphere × s, mass × s³); density,
# moduli, μ, e, μr, W, the mass rate and the inflow velocity stay, and the time step follows the
# Rayleigh rule (∝ the smallest sub-sphere, so ∝ s). The s = 4 lump (16.6 mm, 23 mm long) is a
# third of the triangles (6 cm) and of the slice's width.
name: upscaling-slice-clumps

materials:
  - {preset: coal}
  - {preset: steel}
  - {name: side, density: 7800, shear_modulus: 1.0e6, poisson_ratio: 0.31}

interactions:
  # The side planes are frictionless: no wall shear that would depend on the lump size.
  - {materials: [coal, side], restitution: 0.2, sliding_friction: 0.0, rolling_friction: 0.0}

clumps:
  - {name: lump, preset: coal, scale: 1}   # × s in the upscaled copies

time_step: {rayleigh_fraction: 0.15}   # dt ∝ the smallest sub-sphere: 1.65e-5 s at s = 1
end_time: 0.6

factories:
  - name: feed
    # Box height = |v_z| × insert_every (0.12 m = 2 m/s × 0.06 s): the slabs of one event follow
    # each other without gaps or overlap. Centred on x = 0.073 m like the sphere case's box.
    region: {box: {min: [-0.027, 0.0, 0.13], max: [0.173, 0.06, 0.25]}}
    material: coal
    clump: lump
    mass_rate: 2.0         # kg/s, 33 kg/s per metre of width as in the sphere case
    insert_every: 0.06
    velocity: [1.0, 0.0, -2.0]
    seed: 1

outflows:
  # Past the plate's lower edge (a plane normal to the plate through it), and below the rig.
  - {name: over_edge, beyond_plane: {point: [0.5196152423, 0, -0.3], normal: [0.8660254038, 0, -0.5]}}
  - {name: below, beyond_plane: {point: [0, 0, -0.4], normal: [0, 0, -1]}}

walls:
  - kind: plate            # from (0, 0, 0) down to (0.520, 0, -0.300); normal (0.5, 0, 0.866)
    name: chute
    material: steel
    length: 0.6
    width: 0.06
    triangle_size: 0.06
    placement: {axis: [0, 1, 0], angle_deg: 30}
  - {kind: plane, name: side_low, material: side, point: [0, 0, 0], normal: [0, 1, 0]}
  - {kind: plane, name: side_high, material: side, point: [0, 0.06, 0], normal: [0, -1, 0]}

wear:
  averaging_window: 0.05

outputs:
  every: 0.05
  timeseries_every: 0.01
