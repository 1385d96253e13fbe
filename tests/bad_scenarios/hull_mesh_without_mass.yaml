# a mesh hull has no draft to take its mass from
hull:
  mesh: ../../assets/hull/raked_barge.obj
