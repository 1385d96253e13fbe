# a GHz physics step
physics:
  rate_Hz: 1.0e9
