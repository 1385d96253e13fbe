# infinity inside a vector
crane:
  boom_tip_m: [0, 12, .inf]
