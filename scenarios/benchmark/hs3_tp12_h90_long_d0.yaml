# Sea state D, 0 ms of transport delay (the MRU's own 5 ms only): a long-crested swell, Hs 3 m,
# Tp 12 s, beam-on from 90 deg: the longest waves, where the MRU's high-pass leads most
# (15 deg at 12 s, docs/sensors.md).
extends: common.yaml
sea:
  hs_m: 3
  tp_s: 12
  heading_deg: 90
sensors:
  delay_s: 0
