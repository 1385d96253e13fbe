# a spectrum has no single amplitude to change
sea:
  model: jonswap
  changes:
    - {at_s: 30, amplitude_m: 2}
