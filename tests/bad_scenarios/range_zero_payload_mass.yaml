# a load has mass
payload:
  mass_kg: 0
