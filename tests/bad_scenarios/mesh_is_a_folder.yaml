# the mesh is a folder
hull:
  mesh: deep_chain
  mass_kg: 1.1e6
