# chutewear case: "liner-life" — the default chute run to wear-through (docs/liner-life.md).
#
# The default transfer chute (cases/transfer-chute/case.yaml: coal, 400 mm troughed belt at
# 3 m/s, 83.8 t/h = 80 % of the belt's capacity, 30° chute with an 8 mm plate and a 10 mm liner,
# two-way coupled) with coarse graining s = 6 (so that it runs in minutes on one thread) and a
# chute.wear_evolution block. From chute.steady_from on (the bed on the chute has formed), every
# 0.1 s of DEM is an epoch: its Archard depth, times an acceleration factor that moves the
# deepest vertex by a quarter of a sub-sphere radius, wears the chute mesh in and thins the FEM
# liner, until the deepest point has worn through the 10 mm liner. No chute.steady_error: the
# run ends at wear-through, not at a steady wear rate.
#
# Run it:    build/chutewear run cases/liner-life/case.yaml --threads 1
# Results:   results/liner-life/ — summary.json chute.wear_evolution (the life in operating hours
#            and years at the duty, the naive thickness / initial-rate estimate, where it wears
#            through), liner_life.csv (the life curve), liner.pvd (the worn surface per epoch),
#            report/index.html ("Liner life, simulated": the life curve and worn-depth maps).
# The expanded case: build/chutewear check cases/liner-life/case.yaml --expanded
scenario: transfer_chute
name: liner-life
material: coal
belt: {width: 0.4, speed: 3.0, shape: troughed, trough_angle: 20, surcharge_angle: 20,
       pulley_diameter: 0.25}
feed: {inlet: belt_bed, fill: 0.8, seed: 1}
coarse_graining: {factor: 6}
chute:
  angle: 30
  drop_height: 1.0
  length: 1.0
  width: 0.6
  triangle_size: 0.05
  plate_thickness: 0.008
  liner_thickness: 0.010
  supports: clamped_edges
  wear_evolution:          # docs/liner-life.md; start: chute.steady_from
    window: 0.1            # s of DEM per epoch (two coupling intervals)
    max_step_over_radius: 0.25   # deepest vertex moves <= 0.25 sub-sphere radii per update
    allowance: 0.010       # the whole liner
coupling: {mode: two_way, interval: 0.05, tolerance: 0.05, max_iterations: 4}
duty: {hours_per_year: 6000}
end_time: 3.0            # s of simulated time at most; the run stops at wear-through
outputs: {every: 0.1}
