# a GHz physics step
physics:
  rate_hz: 1.0e9
