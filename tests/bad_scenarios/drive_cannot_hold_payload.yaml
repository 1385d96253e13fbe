# 10 t on the default drive: its weight needs 262 A of a 50 A inverter
control:
  controller: pi
payload:
  mass_kg: 10000
