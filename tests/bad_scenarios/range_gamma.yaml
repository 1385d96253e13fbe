# JONSWAP's gamma is 1 to 10
sea:
  model: jonswap
  gamma: 0.5
