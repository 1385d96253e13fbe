# the wave ramp is a duration
sea:
  ramp_s: -10
