# a barge longer than the solar system
hull:
  box:
    length_m: 1.0e300
