# foothold run's options with their defaults (docs/pipeline.md). Lengths in meters (_m), angles
# in degrees (_deg), curvatures in 1/m (_per_m); vectors are [x, y, z] in the cloud's frame.
# Any key may be left out; `foothold run --config FILE` reads this, and its flags override it.

foot: rect:0.20x0.10          # rect:LxW (a flat sole, m) or sphere:R (m)

# Seeds
seed_points_m: []             # given seeds [[x, y, z], ...], snapped to the cloud; when
                              # empty, seed_count seeds are picked with seed_method
seed_count: 300
seed_method: ground           # ground (up-facing ground, even over its area), dense (every
                              # ground cell), spread (even over the points) or salient
spread_candidates: 5000       # spread: sampled among at most this many valid points
salient_normal_radius_m: 0.11 # salient: the large normal neighborhood's radius
random_seed: 0                # the random choices (deterministic for a fixed value)

# Neighborhoods and fits
radius_m: 0                   # neighborhood radius; 0: 1.1 x the foot's footprint radius
neighborhood_sample: index_order # index_order (keep every k-th point of each neighborhood) or
                              # image_lattice (read a lattice of an image's pixels: faster fits)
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
  plane_boundary: ellipse     # circle, ellipse, rectangle or quad (FitOptions' own: circle)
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
up: auto                      # gravity's opposite [x, y, z], or auto (docs/pipeline.md: +z
                              # for a registered cloud, else the dominant up-facing surfaces)
max_slope_deg: 35             # steepest patch normal from up (ICRA 2014's cos 35 = 0.8195)

# Contact
heading: null                 # preferred direction of the foot's x axis; null: each patch's x
contact_tolerance_m: 1.0e-9
residual_threshold_m: 0.00317 # positive residual risk threshold (the paper's 3.17 mm)
residual_reach_m: 0.10        # the positive residual counts points this close to the sole plane

# The sensor's noise sigma(rho) = noise_floor_m + noise_quadratic_per_m rho^2 at range rho
noise_floor_m: auto           # auto: 0.002 for depth cameras (image-window clouds), else 0.01
noise_quadratic_per_m: auto   # auto: 1.5e-3 for depth cameras, else 0
residual_sigmas: 3            # residual test: rms <= max(fit.max_residual_m, this x sigma)
risk_sigmas: 2                # risky: positive residual > max(residual_threshold_m, this x sigma)
footprint_cell_m: 0.025       # footprint cells (doubled to the stripe spacing 2 sigma / |n.d|):
                              # an unseen one makes a foothold unstable
min_support_share: 0.5        # stable: this share of the cells within support of the sole...
support_sigmas: 3             # ...(max(1 cm, this x sigma)), the centre inside their hull,
bump_sigmas: 4                # and fewer than max_bump_points points higher than max(1 cm,
max_bump_points: 5            # this x sigma) above the sole
stable_residual_sigmas: 1.5   # stable: fit rms <= max(fit.max_residual_m, this x sigma)

# Score (docs/pipeline.md) and map
score:
  positive_residual_scale_m: 0.00317
  margin_scale_m: 0.05
  unstable_factor: 0.1
cell_size_m: 0                # map cell side; 0: the neighborhood radius

# threads: 0                  # worker threads, 0: all cores (the library's default is 1, foothold
                              # run's 0); the output does not depend on it
