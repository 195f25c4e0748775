# chutewear standalone FEM case: a steel chute plate under the bulk-material load.
# Run:  chutewear fem cases/plate/case.yaml --out results/plate
# Format reference: docs/fem.md. Units are SI throughout (m, N, Pa).
name: plate

# 1. The plate, meshed by the structured generator: x along the chute (length), y across it
#    (width), z through the thickness; the top face (z = 10 mm) is where the material runs.
#    30 x 20 x 2 20-node hexahedra = 50 mm elements, 2 through the 10 mm thickness: 20 across
#    the 1 m side, the default mesh's rule (leave `elements` out to get it), within 2 % of the
#    converged deflection and stresses (docs/fem.md, "Default mesh"; docs/validation-fem.md).
plate:
  length: 1.5
  width: 1.0
  thickness: 0.010
  elements: [30, 20, 2]
  element: hex20
  material: steel

# 2. Materials. "steel" is built in (E = 206 GPa, nu = 0.3); redefine it or add others here.
#    The DEM's softened wall modulus (1e6 Pa) is never used for the structure.
materials:
  - {name: steel, youngs_modulus: 206.0e9, poisson_ratio: 0.3}

# 3. Supports by named set. The generator provides face/node sets top, bottom, x_min, x_max,
#    y_min, y_max and hinge lines <side>.mid (mid-thickness), <side>.bottom, <side>.top.
#    Here: the upper (x_min) and lower (x_max) edges rest on hinged cross-beams, and four
#    bolts hold the corners of the side edges.
supports:
  - {type: simply_supported, set: [x_min.mid, x_max.mid]}
  - {type: bolts, points: [[0.25, 0.05], [1.25, 0.05], [0.25, 0.95], [1.25, 0.95]], radius: 0.0}

# 4. Loads: 2 kPa bulk-material pressure on the running surface, and a 500 N impact load
#    where the stream lands (applied at the nearest node).
loads:
  - {type: pressure, set: top, value: 2000.0}
  - {type: force, point: [0.5, 0.5, 0.010], force: [150.0, 0.0, -500.0]}

solver: cholmod
output:
  vtu: true
