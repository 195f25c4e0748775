# chutewear case: "coal-chute" — coal lumps (the paper's coal preset: 9-sphere clumps of 6 mm,
# Table 2–4 properties) poured onto an inclined steel chute plate that records wear.
#
# 1. What it is: a factory feeds 0.1 kg/s of coal clumps for 0.4 s, thrown at 1 m/s towards a
#    35° steel plate of 1 cm triangles between two side walls; the lumps slide off its lower
#    end and leave through an outflow. Archard wear uses the paper's coal–chute coefficient
#    (Table 4) through the presets; energies, pressures and impacts are recorded per triangle.
# 2. Run it:   build/chutewear run cases/coal-chute/case.yaml    (results in results/coal-chute/)
# 3. ParaView: particles.pvd (Point Gaussian, scale by radius: the sub-spheres show the lumps),
#    bodies.pvd (one point per lump with its orientation), mesh_chute.pvd (colour by wear_depth).
name: coal-chute

materials:
  - {preset: coal}
  - {preset: steel}        # coal–steel: μs 0.47, μr 0.018, e 0.2, W 8.475e-15 1/Pa (presets)

clumps:
  - {name: lump, preset: coal}

time_step: {rayleigh_fraction: 0.15}   # ≥ 10 steps per coal–coal contact at 3.6 m/s
end_time: 0.5

factories:
  - name: feed
    region: {box: {min: [0.01, 0.01, 0.26], max: [0.08, 0.14, 0.30]}}
    material: coal
    clump: lump
    mass_rate: 0.1        # kg/s
    end: 0.4
    velocity: [1.0, 0.0, -0.5]
    seed: 11

outflows:
  - {name: below, beyond_plane: {point: [0, 0, -0.1], normal: [0, 0, -1]}}

walls:
  - kind: plate           # from (0, 0, 0.22) down to (0.33, 0, −0.01), normal up the slope
    name: chute
    material: steel
    length: 0.4
    width: 0.15
    triangle_size: 0.01
    placement: {translate: [0.0, 0.0, 0.22], axis: [0, 1, 0], angle_deg: 35}
  - {kind: plane, name: side_low, material: steel, point: [0, 0, 0], normal: [0, 1, 0]}
  - {kind: plane, name: side_high, material: steel, point: [0, 0.15, 0], normal: [0, -1, 0]}

wear:
  averaging_window: 0.05

outputs:
  every: 0.025
