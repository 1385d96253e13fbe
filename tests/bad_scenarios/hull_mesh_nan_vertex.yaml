# a hull mesh with a NaN coordinate
hull:
  mesh: support/nan_vertex.obj
  mass_kg: 1.1e6
