# quotes make a number a string
payload:
  mass_kg: "1000"
