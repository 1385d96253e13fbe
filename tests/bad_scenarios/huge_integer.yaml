# a count beyond any integer type
sea:
  model: jonswap
  components: 99999999999999999999
