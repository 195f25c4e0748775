# chutewear case: "lab-to-chute-wear" — step 2 of the paper's chain (docs/calibration.md, "From
# the lab to the chute"): the wear tester of cases/wear-tester/case.yaml, its grains taken from
# step 1, the disc calibration's material file (material and all four friction coefficients).
#
# 1. build/chutewear calibrate disc cases/disc-tester/case.yaml --out results/lab-to-chute/disc
# 2. build/chutewear calibrate wear cases/lab-to-chute/wear.yaml --measured-rate 4.317e-5mm/h \
#        --out results/lab-to-chute/wear
# 3. build/chutewear run cases/lab-to-chute/chute.yaml
scenario: wear_tester
name: lab-to-chute-wear
material: {file: ../../results/lab-to-chute/disc/material.yaml}   # relative to this file
particle: {radius: 0.002}            # m; the paper's 4 mm bean as one sphere, as on the disc
archard_reference: 5.364e-12         # 1/Pa, W of the run (Table 4's soybean); any W > 0 works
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
