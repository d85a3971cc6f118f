seed_count: [1
