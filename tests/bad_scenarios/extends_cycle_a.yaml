# a cycle of two files: a -> b -> a
extends: extends_cycle_b.yaml
duration_s: 30
