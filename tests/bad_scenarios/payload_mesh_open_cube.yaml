# a payload mesh without its top: an open surface encloses no volume
payload:
  shape: mesh
  mesh: support/open_cube.obj
