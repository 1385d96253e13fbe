# drive changes come in time order
drive:
  changes:
    - {at_s: 30, R_s_ohm: 5}
    - {at_s: 20, R_s_ohm: 6}
