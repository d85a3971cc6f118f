base: &b [0, 0, 1]
up: *b
