# Case 2: L = 25 m, V = 0.2 m/s; the load is lowered at constant speed.
# Paper, CE %: PI 94.3, ADRC 95.3, MPTP 99.0, PSO-MPTP 99.8; load heave up to ~10.5 m.
# Over 60 s the rope pays out about 12 m, to about 37 m.
extends: common.yaml

rope:
  speed_mps: 0.2
