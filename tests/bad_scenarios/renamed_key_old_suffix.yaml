# an old spelling of a unit suffix (scenarios/README.md, Unit suffixes)
drive:
  winch:
    viscous_friction_Nm_s_rad: 0.004
