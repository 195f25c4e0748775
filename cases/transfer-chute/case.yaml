# chutewear case: "transfer-chute" — the default job (`chutewear run` with no arguments).
#
# The paper's study as a product (Ye et al. 2021, Figure 3) at the belt's real design flow: coal
# on a 400 mm three-roll troughed belt at 3 m/s, fed at 80 % of the belt's ISO 5048 capacity,
# thrown off the head pulley onto a 30° steel chute plate with a 10 mm liner, two-way DEM–FEM
# coupled. Every parameter below is the scenario's default, written out so it can be changed;
# docs/transfer-chute.md says where each comes from.
#
# Run it:      build/chutewear run              (or: build/chutewear run cases/transfer-chute/case.yaml)
# Results:     results/transfer-chute/ — summary.json (wear in mm/year, liner life, loads,
#              deformation), report/index.html (the answer, maps, time series), *.pvd for ParaView.
# The run stops once the chute's wear rate is steady (its batch-means standard error below
# chute.steady_error), or at end_time.
scenario: transfer_chute
name: transfer-chute
material: coal
belt: {width: 0.4, speed: 3.0, shape: troughed, trough_angle: 20, surcharge_angle: 20,
       pulley_diameter: 0.25}
feed: {inlet: belt_bed, fill: 0.8, seed: 1}   # or throughput: 84 t/h
coarse_graining: {factor: auto, wall_time_budget: 480}   # lumps s× larger, s³ fewer
chute:
  angle: 30              # degrees from the horizontal
  drop_height: 1.0       # m from the belt surface at the head pulley to the landing point
  length: 1.0
  width: 0.6
  triangle_size: 0.05    # DEM triangles = FEM elements in the plane
  plate_thickness: 0.008
  liner_thickness: 0.010
  supports: clamped_edges
  steady_error: 0.1      # stop once the wear rate is known to ±10 % (one standard error)
coupling: {mode: two_way, interval: 0.05, tolerance: 0.05, max_iterations: 4}
duty: {hours_per_year: 6000}
end_time: 3.0            # s of simulated time at most
outputs: {every: 0.05}
