# the winch ramp is a duration
rope:
  speed_ramp_s: -2
