# a cycle of two files: b -> a -> b
extends: extends_cycle_a.yaml
seed: 2
