# a hull mesh file that is no mesh at all
hull:
  mesh: support/garbage.obj
  mass_kg: 1.1e6
