# a key with nothing after the colon is null
rope:
  length_m:
  speed_mps: 0
