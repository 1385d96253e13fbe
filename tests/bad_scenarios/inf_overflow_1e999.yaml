# 1e999 overflows a double: infinite
payload:
  mass_kg: 1e999
