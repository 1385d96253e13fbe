# outputs cannot come faster than the physics steps
physics:
  rate_Hz: 1000
  output_rate_Hz: 2000
