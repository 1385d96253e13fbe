# the hanging load alone pulls with 1 x its weight
physics:
  max_tension_factor: 1
