# outputs cannot come faster than the physics steps
physics:
  rate_hz: 1000
  output_rate_hz: 2000
