seed_count: 3
seed_count: 5
threads: 2
