# millimetre panels on a 40 m barge: 1e9 triangles
hull:
  panel_size_m: 0.001
