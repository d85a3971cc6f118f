{foot: "rect:0.3x0.2", radius_m: 0.15, cell_size_m: 0.1, fit: {surface: plane, constrain_apex: false}}
