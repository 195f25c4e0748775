# chutewear case: "transfer-chute-custom" — the transfer chute with a material of your own.
#
# The same rig as cases/transfer-chute (docs/transfer-chute.md), with an iron-ore-like material
# given value by value: no preset, spheres of 8 mm radius. A material map may instead start from
# a preset and override some values: material: {name: wet_coal, preset: coal, density: 1600}.
#
# Run it:  build/chutewear run cases/transfer-chute-custom/case.yaml
scenario: transfer_chute
name: transfer-chute-custom
material:
  name: ore
  density: 3500            # kg/m³ (lump density)
  shear_modulus: 1.0e6     # Pa: soft contacts, as the paper's materials
  poisson_ratio: 0.3
  restitution: 0.3         # particle–particle and particle–wall
  sliding_friction: 0.5    # particle–particle μs
  rolling_friction: 0.02   # particle–particle μr
  wall_sliding_friction: 0.45
  wall_rolling_friction: 0.02
  archard_coefficient: 4.0e-15   # W [1/Pa] on the chute and belt (docs/materials.md)
particle: {radius: 0.008}
feed: {throughput: 60 t/h}
coarse_graining: {factor: 1}
chute: {triangle_size: 0.05, steady_error: 0.15}
coupling: {mode: one_way}
end_time: 2.5
