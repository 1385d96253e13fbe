# a hull mesh with a hole in its deck: no volume to float on
hull:
  mesh: support/open_box.obj
  mass_kg: 1.1e6
