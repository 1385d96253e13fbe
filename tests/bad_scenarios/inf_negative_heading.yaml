# minus infinity
sea:
  heading_deg: -.inf
