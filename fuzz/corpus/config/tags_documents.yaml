%YAML 1.2
---
seed_count: !!int 7
foot: !!str rect:0.2x0.1
...
---
seed_count: 2
