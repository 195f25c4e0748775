# The decomposed-run case of the MPI tests (tests/cli/test_mpi.py, docs/mpi.md): 1100 beads,
# more than kMinSorted so the spheres are re-sorted in Morton order, poured between four plane
# walls onto a tilted triangulated plate that records wear (a mesh wall), the rest onto a floor.
name: mpi_pour
materials:
  - {name: bead, density: 2500, shear_modulus: 1.0e6, poisson_ratio: 0.25}
  - {name: steel, density: 7800, shear_modulus: 1.0e6, poisson_ratio: 0.3}
interactions:
  - {materials: [bead, bead], restitution: 0.5, sliding_friction: 0.5, rolling_friction: 0.01}
  - {materials: [bead, steel], restitution: 0.5, sliding_friction: 0.4, archard_coefficient: 1.0e-12}
time_step: {rayleigh_fraction: 0.15}
end_time: 0.12
fills:
  - {kind: random, material: bead, min: [0.0, 0.0, 0.02], max: [0.12, 0.06, 0.08],
     radius: 0.002, count: 1100, seed: 5}
walls:
  - kind: stl
    name: plate
    material: steel
    file: plate_mm.stl
    scale: 0.001
    placement: {axis: [0, 1, 0], angle_deg: 10, translate: [0.03, 0.0, 0.0]}
  - {kind: plane, name: floor, material: steel, point: [0, 0, -0.02], normal: [0, 0, 1]}
  - {kind: plane, name: side_low, material: steel, point: [0, 0, 0], normal: [0, 1, 0]}
  - {kind: plane, name: side_high, material: steel, point: [0, 0.06, 0], normal: [0, -1, 0]}
  - {kind: plane, name: back, material: steel, point: [-0.005, 0, 0], normal: [1, 0, 0]}
  - {kind: plane, name: front, material: steel, point: [0.125, 0, 0], normal: [-1, 0, 0]}
wear: {averaging_window: 0.02}
outputs: {every: 0.01}
