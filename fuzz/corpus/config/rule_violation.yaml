max_slope_deg: 120
