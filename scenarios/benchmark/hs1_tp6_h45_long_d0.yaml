# Sea state A, 0 ms of transport delay (the MRU's own 5 ms only): a moderate sea, Hs 1 m,
# Tp 6 s (sea state 3), long-crested, from 45 deg (the paper's encounter angle): short waves,
# the MRU's smallest phase lead (docs/sensors.md).
extends: common.yaml
sea:
  hs_m: 1
  tp_s: 6
  heading_deg: 45
sensors:
  delay_s: 0
