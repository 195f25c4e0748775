# The clumps case of the MPI tests (tests/cli/test_mpi.py, docs/mpi.md): beads and 3-sphere
# clumps filled over a tilted triangulated plate that records wear, a factory feeding more
# clumps from above (the count rises past kMinSorted, so the units are re-sorted in Morton
# order while they come and go) and an outflow below that takes those falling past the plate.
name: mpi_clumps
materials:
  - {name: bead, density: 2500, shear_modulus: 1.0e6, poisson_ratio: 0.25}
  - {name: steel, density: 7800, shear_modulus: 1.0e6, poisson_ratio: 0.3}
interactions:
  - {materials: [bead, bead], restitution: 0.5, sliding_friction: 0.5, rolling_friction: 0.01}
  - {materials: [bead, steel], restitution: 0.5, sliding_friction: 0.4, archard_coefficient: 1.0e-12}
clumps:
  - name: bean
    spheres: [[-0.0015, 0, 0, 0.0015], [0, 0, 0, 0.0018], [0.0015, 0, 0, 0.0015]]
    resolution: 100
time_step: {rayleigh_fraction: 0.15}
end_time: 0.2
fills:
  - {kind: random, material: bead, min: [0.0, 0.0, 0.02], max: [0.12, 0.06, 0.05],
     radius: 0.002, count: 760, seed: 5}
  - {kind: random, material: bead, clump: bean, min: [0.0, 0.0, 0.055], max: [0.12, 0.06, 0.07],
     count: 70, seed: 6}
factories:
  - name: feed
    region: {box: {min: [0.03, 0.0, 0.075], max: [0.09, 0.06, 0.09]}}
    material: bead
    clump: bean
    mass_rate: 0.06
    insert_every: 0.01
    end: 0.12
    velocity: [0.1, 0, -0.2]
    velocity_spread: [0.05, 0.05, 0.05]
    seed: 7
outflows:
  - {name: below, beyond_plane: {point: [0, 0, -0.01], normal: [0, 0, -1]}, check_every: 0.005}
walls:
  - kind: stl
    name: plate
    material: steel
    file: plate_mm.stl
    scale: 0.001
    placement: {axis: [0, 1, 0], angle_deg: 10, translate: [0.03, 0.0, 0.0]}
  - {kind: plane, name: side_low, material: steel, point: [0, 0, 0], normal: [0, 1, 0]}
  - {kind: plane, name: side_high, material: steel, point: [0, 0.06, 0], normal: [0, -1, 0]}
wear: {averaging_window: 0.02}
outputs: {every: 0.02}
