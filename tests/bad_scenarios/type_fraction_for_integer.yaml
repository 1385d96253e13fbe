# a count must be an integer
sea:
  model: jonswap
  components: 64.5
