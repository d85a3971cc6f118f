# foothold run's options with their defaults (docs/pipeline.md). Lengths in meters (_m), angles
# in degrees (_deg), curvatures in 1/m (_per_m); vectors are [x, y, z] in the cloud's frame.
# Any key may be left out; `foothold run --config FILE` reads this, and its flags override it.

foot: rect:0.20x0.10          # rect:LxW (a flat sole, m) or sphere:R (m)

# Seeds
seed_points_m: []             # given seeds [[x, y, z], ...], snapped to the cloud; when
                              # empty, seed_count seeds are picked with seed_method
seed_count: 100
seed_method: spread           # spread (farthest-point sampling) or salient (ICRA 2014)
spread_candidates: 5000       # spread: sampled among at most this many valid points
salient_normal_radius_m: 0.11 # salient: the large normal neighborhood's radius
random_seed: 0                # the random choices (deterministic for a fixed value)

# Neighborhoods and fits
radius_m: 0                   # neighborhood radius; 0: 1.1 x the foot's footprint radius
viewpoint_m: null             # patch normals point to it; null: the cloud's VIEWPOINT
fit:
  surface: auto               # auto, plane, paraboloid, sphere or cylinder
  curvature_tolerance_per_m: 0.1
  curvature_significance: 3
  constrain_apex: true
  non_paraboloid_factor: 0.9
  robust_loss: none           # none, huber or cauchy
  robust_scale_m: 0           # 0: automatic
  max_points: 256             # neighborhoods subsampled to at most this many points (0: all)
  drop_non_finite: true
  coincident_tolerance_m: 1.0e-6
  collinear_tolerance: 1.0e-3
  max_iterations: 100
  function_tolerance: 1.0e-6
  parameter_tolerance: 1.0e-8
  gradient_tolerance: 1.0e-10
  plane_boundary: circle      # circle, ellipse, rectangle or quad
  boundary_coverage_probability: 0.95
  # validation
  min_points: 10
  min_curvature_per_m: -.inf
  max_curvature_per_m: .inf
  max_curvature_extent: 1.5   # max |k| r (1)
  max_residual_m: 0.01
  min_coverage: 0.75
  coverage:
    cell_size_m: 0            # 0: from target_cells
    target_cells: 50
    inside_threshold: 0.5
    outside_threshold: 0.5

# Gravity and slope
up: [0, 0, 1]                 # gravity's opposite; a level camera-frame cloud: [0, -1, 0]
max_slope_deg: 35             # steepest patch normal from up (ICRA 2014's cos 35 = 0.8195)

# Contact
heading: null                 # preferred direction of the foot's x axis; null: each patch's x
contact_tolerance_m: 1.0e-9
residual_threshold_m: 0.00317 # positive residual risk threshold (the paper's 3.17 mm)
residual_reach_m: 0.10        # the positive residual counts points this close to the sole plane

# Score (docs/pipeline.md) and map
score:
  positive_residual_scale_m: 0.00317
  margin_scale_m: 0.05
  unstable_factor: 0.1
cell_size_m: 0                # map cell side; 0: the neighborhood radius

# threads: 0                  # worker threads, 0: all cores (the library's default is 1, foothold
                              # run's 0); the output does not depend on it
