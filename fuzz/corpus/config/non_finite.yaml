up: [0, 0, 0]
heading: [.nan, 1, 0]
radius_m: .inf
