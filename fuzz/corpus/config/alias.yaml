up: &b [0, 0, 1]
heading: *b
seed_points_m: [*b, *b]
