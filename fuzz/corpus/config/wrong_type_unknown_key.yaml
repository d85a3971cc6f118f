seed_count: -3
fit:
  max_point: 3
