# The paper's grid reduced: 3 materials × belt speeds 2, 2.5, 3 m/s × chute angles 20° and 40°,
# each at 80 % of the belt's capacity at its speed, with a 0.7 m drop and lumps upscaled for a
# budget of 2 minutes a case on 2 cores (80 minutes for the 18 on a busy 2-core machine, 51
# CPU-minutes, measured 2026-12-17). The trends are compared
# with the paper's in docs/studies.md.
study: paper-study-reduced
base: base.yaml
set:
  coarse_graining.wall_time_budget: 120
  chute.drop_height: 0.7
vary:
  material: [coal, soybean, corn]
  belt.speed: [2.0, 2.5, 3.0]
  chute.angle: [20, 40]
run:
  threads_per_case: 1
