# a limit of no stretch at all
rope:
  axial_stiffness_N: 1.2e7
  max_stretch_fraction: 0
