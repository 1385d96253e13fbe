# no gearbox returns more than it takes
drive:
  winch:
    gear_efficiency: 1.5
