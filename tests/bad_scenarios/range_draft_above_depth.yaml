# the box would sink
hull:
  box:
    depth_m: 5
    draft_m: 6
