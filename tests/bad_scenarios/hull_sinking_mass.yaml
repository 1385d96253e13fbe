# this mass floats the box deeper than its depth
hull:
  mass_kg: 5.0e6
