# Case 1's sea on a hull loaded from a mesh file: a barge with raked bow and stern
# (assets/hull/raked_barge.obj, made by scripts/make_hull_mesh.py). The pressure
# integration works on any closed mesh; the mass is the displacement at 2 m draft:
# rho * 16 m * (64 + 2.867 * 2) m^2 = 1025 * 1115.7 m^3.
extends: ../paper/case1.yaml

hull:
  mesh: ../../assets/hull/raked_barge.obj
  mass_kg: 1143603
  cog_m: [0, 0, 5]
