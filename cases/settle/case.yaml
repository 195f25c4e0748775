# chutewear case: "settle" — the bundled default case.
#
# 1. What it is: 2 000 glass beads (r = 2 mm) drop from a loose, jittered lattice into an open
#    steel box and settle under gravity. It exercises every part of the DEM engine: Hertz–Mindlin
#    contacts with Coulomb sliding and rolling friction, planar walls, the neighbour grid.
# 2. Run it:   build/chutewear run cases/settle/case.yaml      (results in results/settle/)
# 3. Look at it in ParaView: open results/settle/particles.pvd, apply the "Point Gaussian"
#    representation with "radius" as the scale array.
name: settle

materials:
  - name: glass
    density: 2500            # kg/m³
    shear_modulus: 1.0e6     # Pa — a softened DEM value, as in the paper's Table 1
    poisson_ratio: 0.25
  - name: steel
    density: 7800
    shear_modulus: 1.0e6
    poisson_ratio: 0.31

interactions:                # per material pair (EDEM "Interactions")
  - materials: [glass, glass]
    restitution: 0.5
    sliding_friction: 0.5
    rolling_friction: 0.01
  - materials: [glass, steel]
    restitution: 0.5
    sliding_friction: 0.4
    rolling_friction: 0.01

contact:
  rolling_model: constant_torque   # none | constant_torque (EDEM standard) | epsd (Type C)

gravity: [0, 0, -9.81]             # m/s²

time_step:
  rayleigh_fraction: 0.15          # of the Rayleigh time (EDEM suggests 10–40 %)
  skin: 0.001                      # neighbour-list skin [m]

end_time: 0.6                      # s

fills:
  - kind: lattice
    material: glass
    min: [0.0, 0.0, 0.01]
    max: [0.06, 0.06, 0.15]
    radius: 0.002
    spacing: 0.006
    jitter: 0.0009
    count: 2000
    seed: 12345

walls:
  - kind: box
    name: bin
    material: steel
    min: [0.0, 0.0, 0.0]
    max: [0.06, 0.06, 0.2]
    open: [z_max]

outputs:
  every: 0.02                      # s between particle frames and timeseries rows
  trace:
    ids: [1, 1000]
    every_steps: 10
