# chutewear case: "lab-to-chute" — step 3 of the paper's chain (docs/calibration.md, "From the
# lab to the chute"): the default transfer chute (cases/transfer-chute/case.yaml) with the
# material calibrated in steps 1 and 2: soybean with the disc's four friction coefficients and
# the wear tester's W. Steps 1 and 2 are in cases/lab-to-chute/wear.yaml.
#
# 3. build/chutewear run cases/lab-to-chute/chute.yaml      (results/lab-to-chute/)
scenario: transfer_chute
name: lab-to-chute
material: {file: ../../results/lab-to-chute/wear/material.yaml}   # relative to this file
belt: {width: 0.4, speed: 3.0, shape: troughed, trough_angle: 20, surcharge_angle: 20,
       pulley_diameter: 0.25}
feed: {inlet: belt_bed, fill: 0.8, seed: 1}
coarse_graining: {factor: auto, wall_time_budget: 480}
chute: {angle: 30, drop_height: 1.0, length: 1.0, width: 0.6, triangle_size: 0.05,
        plate_thickness: 0.008, liner_thickness: 0.010, supports: clamped_edges,
        steady_error: 0.1}
coupling: {mode: two_way, interval: 0.05, tolerance: 0.05, max_iterations: 4}
duty: {hours_per_year: 6000}
end_time: 3.0
outputs: {every: 0.05}
