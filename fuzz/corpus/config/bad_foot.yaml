foot: box:1
up: [0, 0, x]
