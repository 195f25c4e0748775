# The paper's grid (Ye et al. 2021, Section 5: Figures 13, 15, 17, 19): 3 materials × belt speeds
# 2–4 m/s in 0.5 m/s steps × chute angles 10–45° in 5° steps, 120 cases, each at 80 % of the
# belt's capacity at its speed, until its wear rate is steady (at most 3 s). Each case is sized
# for 8 minutes on 2 cores (coarse_graining.wall_time_budget): 120 × 8 min = 16 core-hours, a
# 16-core workstation finishes it in about two hours; on a cluster:
# `mpirun -np N build/chutewear sweep cases/paper-study/study.yaml` (docs/studies.md).
study: paper-study
base: base.yaml
vary:
  material: [coal, soybean, corn]
  belt.speed: {from: 2.0, to: 4.0, step: 0.5}
  chute.angle: [10, 15, 20, 25, 30, 35, 40, 45]
run:
  threads_per_case: 1
