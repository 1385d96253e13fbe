# a scenario is a map, not a list
- duration_s: 60
- seed: 1
