# a typo of rope.length_m
rope:
  lenght_m: 20
