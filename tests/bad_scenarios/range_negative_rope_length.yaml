# the STYLE.md example
rope:
  length_m: -5
