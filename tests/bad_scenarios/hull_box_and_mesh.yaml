# a box and a mesh at once
hull:
  box: {length_m: 40}
  mesh: ../../assets/hull/raked_barge.obj
  mass_kg: 1143603
