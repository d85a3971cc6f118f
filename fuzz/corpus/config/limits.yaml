random_seed: 18446744073709551615
seed_count: 0x10
max_slope_deg: 90
contact_tolerance_m: 4.9e-324
residual_threshold_m: 0
score:
  margin_scale_m: 1e300
  unstable_factor: 1
