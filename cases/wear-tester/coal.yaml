# chutewear case: "wear-tester-coal" — the paper's wear tester (Ye et al. 2021, Section 4.2,
# Figure 8) filled with coal: the calibration of the coal preset's Archard coefficient W
# against steel from the tester's measured wear (docs/materials.md "The wear coefficient").
#
# Calibrate:   build/chutewear calibrate wear cases/wear-tester/coal.yaml --measured-rate 4.317e-5mm/h
#
# The rig is case.yaml's (one 150 mm disc at 2000 rpm in its 80 mm share of the tank); only the
# material differs. The paper tested soybean, coal and corn on it and prints one measured rate,
# 0.079 mm in 70 days (4.317e-5 mm/h), without saying for which; the presets take it for coal
# and keep Table 4's ratios for soybean and corn. Grains: the paper's 6 mm coal as one sphere of
# 3 mm radius with coal's Table 3 friction (the 9-sphere clump would cost about 25 times more:
# nine spheres per grain and a time step set by its 0.84 mm sub-spheres).
scenario: wear_tester
name: wear-tester-coal
material: coal
particle: {radius: 0.003}            # m; the paper's 6 mm lump as one sphere
coefficients: {mu_s_pp: 0.42, mu_r_pp: 0.012, mu_s_pg: 0.47, mu_r_pg: 0.018}   # Table 3, coal
archard_reference: 8.658e-12         # 1/Pa, W of the run (Table 4's coal as printed); any W > 0 works
rig:
  disc_diameter: 0.150
  disc_thickness: 0.005              # not in the paper
  spacing: 0.080
  gap: 0.003
  shaft_diameter: 0.030              # not in the paper
  shaft_length: 0.500
  bed_depth: 0.040                   # grains above the tank bottom; not in the paper
  rpm: 2000
  segments: 48
  radial_segments: 15                # rings of the wear map (4 mm wide)
end_time: 0.6                        # s
steady_from: 0.3                     # s: the wear rate is measured over [0.3, 0.6] s
