# a pressure integration every 3.33 steps
hull:
  hydro_rate_Hz: 300
