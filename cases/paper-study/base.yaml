# The base case of the paper-study sweeps (study.yaml, reduced.yaml): the default transfer
# chute (cases/transfer-chute) — 80 % of the belt's capacity at each belt speed through the
# belt-bed inlet, upscaled lumps, stopping at a steady wear rate — with a drop of 1.0 m so that
# every belt speed (2–4 m/s) and chute angle (10–45°) of the paper's grid lands the stream on the
# chute from above (docs/transfer-chute.md). The studies set material, belt.speed and
# chute.angle.
scenario: transfer_chute
name: paper-study
material: coal
belt: {width: 0.4, speed: 3.0, shape: troughed, trough_angle: 20, surcharge_angle: 20,
       pulley_diameter: 0.25}
feed: {inlet: belt_bed, fill: 0.8, seed: 1}
coarse_graining: {factor: auto, wall_time_budget: 480}
chute:
  angle: 30
  drop_height: 1.0
  length: 1.0
  width: 0.6
  triangle_size: 0.05
  plate_thickness: 0.008
  liner_thickness: 0.010
  supports: clamped_edges
  steady_error: 0.1
coupling: {mode: two_way, interval: 0.05, tolerance: 0.05, max_iterations: 4}
duty: {hours_per_year: 6000}
end_time: 3.0
outputs: {every: 0.1}
