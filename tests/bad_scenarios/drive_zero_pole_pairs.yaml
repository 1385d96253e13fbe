# a motor has pole pairs
drive:
  motor:
    pole_pairs: 0
