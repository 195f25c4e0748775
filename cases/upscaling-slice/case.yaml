# chutewear case: "upscaling-slice" — the reference (scale factor s = 1) of the particle-upscaling
# check (docs/validation.md, "Particle upscaling"; bench/upscaling/upscaling_table.py writes the
# s = 2 and s = 3 cases from this file).
#
# 1. What it is: a 0.12 m wide slice of a 30° steel chute plate (0.6 m down the slope, 6 cm
#    triangles that record wear) between two frictionless side planes, fed 4 kg/s of coal (the
#    paper's coal preset: ρ 1500, G 1 MPa, e 0.2, μs,pg 0.47, μr,pg 0.018, W from Table 4) as
#    spheres of r = 3 mm. The stream leaves the feed box at (1, 0, -2) m/s, drops 0.25 m and
#    lands about 0.2 m down the plate at ~3 m/s; the lumps slide off the lower edge and are
#    deleted there. Spheres, not the preset's 9-sphere clumps: they keep the unscaled run
#    affordable (one contact per lump pair instead of up to 81).
# 2. Run it:   build/chutewear run cases/upscaling-slice/case.yaml
#    (about 70 CPU-seconds; results in results/upscaling-slice/)
# 3. ParaView: particles.pvd (Point Gaussian, scale by radius), mesh_chute.pvd (colour by
#    wear_depth or normal_energy_per_area).
# The upscaled copies change only the sphere radius (r = 3 mm × s); density, moduli, μ, e, μr, W,
# the mass rate and the inflow velocity stay, and the time step follows the Rayleigh rule
# (∝ r). Per-triangle fields stay comparable because the triangles (6 cm) are more than three
# s = 3 diameters (18 mm) across.
name: upscaling-slice

materials:
  - {preset: coal}
  - {preset: steel}
  - {name: side, density: 7800, shear_modulus: 1.0e6, poisson_ratio: 0.31}

interactions:
  # The side planes are frictionless: no wall shear that would depend on the lump size.
  - {materials: [coal, side], restitution: 0.2, sliding_friction: 0.0, rolling_friction: 0.0}

time_step: {rayleigh_fraction: 0.15}   # dt ∝ r: 5.9e-5 s at r = 3 mm
end_time: 1.5

factories:
  - name: feed
    # Box height = |v_z| × insert_every (0.04 m = 2 m/s × 0.02 s): the slabs of one event follow
    # each other without gaps or overlap, a steady stream of ~11 % solids.
    region: {box: {min: [0.023, 0.0, 0.13], max: [0.123, 0.12, 0.17]}}
    material: coal
    radius: 0.003          # m; × s in the upscaled copies
    mass_rate: 4.0         # kg/s, 33 kg/s per metre of width (the paper's belt: ~57)
    insert_every: 0.02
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
    width: 0.12
    triangle_size: 0.06
    placement: {axis: [0, 1, 0], angle_deg: 30}
  - {kind: plane, name: side_low, material: side, point: [0, 0, 0], normal: [0, 1, 0]}
  - {kind: plane, name: side_high, material: side, point: [0, 0.12, 0], normal: [0, -1, 0]}

wear:
  averaging_window: 0.05

outputs:
  every: 0.05
  timeseries_every: 0.01
