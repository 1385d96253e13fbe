# spreading over a single direction is long-crested
sea:
  model: jonswap
  spreading_s: 10
