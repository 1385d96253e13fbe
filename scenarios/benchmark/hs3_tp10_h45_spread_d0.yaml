# Sea state C, 0 ms of transport delay (the MRU's own 5 ms only): Hs 3 m, Tp 10 s (sea state 5),
# short-crested (s = 10 over 8 directions), from 45 deg: the largest heave the suite asks the
# winch to follow.
extends: common.yaml
sea:
  hs_m: 3
  tp_s: 10
  heading_deg: 45
  spreading_s: 10
  directions: 8
sensors:
  delay_s: 0
