customiser: [1, 2]
