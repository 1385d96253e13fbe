# NaN as people type it
payload:
  mass_kg: NaN
