# an infinite winch speed
rope:
  speed_mps: .inf
