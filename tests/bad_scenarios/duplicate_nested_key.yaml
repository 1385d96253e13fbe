# a duplicate inside a section
rope:
  length_m: 20
  speed_mps: 0.2
  length_m: 30
