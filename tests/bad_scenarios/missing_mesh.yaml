# the mesh file does not exist
hull:
  mesh: no_such_hull.obj
  mass_kg: 1.1e6
