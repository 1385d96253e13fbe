# the second key of rope is indented one space less than the first
rope:
  length_m: 25
 speed_mps: 0.2
