foot: sphere:0.05
seed_points_m: [[0.1, -0.2, 1.5], [0, 0, 0]]
seed_method: salient
viewpoint_m: [0, 0, 2]
heading: [1, 0, 0]
up: [0, -1, 0]
threads: 4
