# Sea state B, 0 ms of transport delay (the MRU's own 5 ms only): Hs 2 m, Tp 8 s (sea state 4,
# the paper's wave height and period), short-crested (cos-2s spreading, s = 10 over 8
# directions), beam-on from 90 deg, where the hull's roll moves the boom tip most.
# The tuned fragments (tuned/) are tuned on this sea at 20 ms: the middle of every axis.
extends: common.yaml
sea:
  hs_m: 2
  tp_s: 8
  heading_deg: 90
  spreading_s: 10
  directions: 8
sensors:
  delay_s: 0
