# dropouts is a list of windows
sensors:
  dropouts: {from_s: 20, to_s: 22}
