# a gearbox ratio is positive
drive:
  winch:
    gear_ratio: -40
