# the start length must lie between the winch limits
rope:
  length_m: 25
  min_length_m: 30
