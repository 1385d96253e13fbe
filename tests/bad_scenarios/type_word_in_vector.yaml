# every element of a vector is a number
crane:
  boom_tip_m: [0, 12, high]
