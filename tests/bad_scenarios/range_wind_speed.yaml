# Formula (1) holds up to 30 m/s
sea:
  wind_speed_mps: 45
