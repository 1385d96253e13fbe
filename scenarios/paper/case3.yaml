# Case 3: L = 25 m, V = -0.2 m/s; the load is hoisted at constant speed.
# Paper, CE %: PI 95.4, ADRC 98.1, MPTP 99.2, PSO-MPTP 99.9; load heave up to ~1.8 m.
# Over 60 s the rope pays in about 12 m, to about 13 m.
extends: common.yaml

rope:
  speed_mps: -0.2
