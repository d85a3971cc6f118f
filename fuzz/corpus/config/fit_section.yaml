fit:
  surface: paraboloid
  robust_loss: cauchy
  robust_scale_m: 0.002
  plane_boundary: quad
  max_points: 0
  min_curvature_per_m: -5
  max_curvature_per_m: 5
  coverage:
    cell_size_m: 0.01
    target_cells: 20
