# a flow map that is never closed
rope: {length_m: 25, speed_mps: 0.2
payload:
  mass_kg: 1000
