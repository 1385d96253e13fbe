# a dropout ends after it starts
sensors:
  dropouts:
    - {from_s: 20, to_s: 10}
