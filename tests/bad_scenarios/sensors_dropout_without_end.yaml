# both ends of a dropout are required
sensors:
  dropouts:
    - {from_s: 20}
