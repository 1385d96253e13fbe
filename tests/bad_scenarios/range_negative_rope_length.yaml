# the example of docs/design.md (Validation at the edge)
rope:
  length_m: -5
