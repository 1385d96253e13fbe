# Case 1: L = 25 m, V = 0 m/s; the load hovers.
# Paper, CE %: PI 95.7, ADRC 98.1, MPTP 99.3, PSO-MPTP 99.7; load heave up to ~2.5 m.
extends: common.yaml
